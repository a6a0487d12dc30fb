#include "calibration_timing.h"

#include <ctime>
#include <system_error>

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Runs of the store that had finished: result.json with "complete": true.
std::size_t finishedRuns(const RunStore& store) {
  std::error_code ec;
  std::size_t n = 0;
  for (fs::directory_iterator it(store.workdir() / "runs", ec), end; !ec && it != end; it.increment(ec))
    n += store.isDone(it->path().filename().string()) ? 1 : 0;
  return n;
}

double number(const json& result, const char* key) {
  const json& v = result.value(key, json());
  return v.is_number() ? v.get<double>() : 0.0;
}

}  // namespace

double secondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::string utcTimestamp(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  ::gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

CalibrationTiming::CalibrationTiming(const RunStore& store)
    : store_(store),
      start_(std::chrono::steady_clock::now()),
      startedUtc_(utcTimestamp(std::chrono::system_clock::now())),
      finishedBefore_(finishedRuns(store)) {}

void CalibrationTiming::addStage(const std::string& stage, const std::vector<std::string>& hashes,
                                 const std::vector<int>& executed, double wallSeconds) {
  double cpu = 0, runWall = 0;
  std::size_t withoutCpu = 0;
  for (const int i : executed) {
    const auto result = store_.result(hashes.at(static_cast<std::size_t>(i)));
    if (!result) continue;  // a failed run: its time is not known
    if (!result->contains("cpu_s")) ++withoutCpu;
    cpu += number(*result, "cpu_s");
    runWall += number(*result, "wall_s");
  }
  json s = {{"stage", stage},
            {"runs", hashes.size()},
            {"executed", executed.size()},
            {"found_finished", hashes.size() - executed.size()},
            {"wall_s", wallSeconds},
            {"cpu_s", cpu},
            {"run_wall_s", runWall}};
  if (withoutCpu > 0) s["runs_without_cpu_s"] = withoutCpu;
  stages_.push_back(s);
}

json CalibrationTiming::toJson() const {
  double cpu = 0, runWall = 0;
  for (const auto& s : stages_) cpu += s["cpu_s"].get<double>(), runWall += s["run_wall_s"].get<double>();
  return {{"started_utc", startedUtc_},
          {"resumed", finishedBefore_ > 0},
          {"finished_before", finishedBefore_},
          {"wall_s", secondsSince(start_)},
          {"cpu_s", cpu},
          {"run_wall_s", runWall},
          {"stages", stages_}};
}

}  // namespace repose::cli
