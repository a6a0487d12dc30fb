// `repose calibrate` stopped by a signal: its runs are stopped at a checkpoint and waited for,
// the message says how to go on, and a rerun finishes without redoing what was done.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_fixture.h"
#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The file's JSON, or an empty object while it is missing or half-written.
json readJson(const fs::path& file) {
  std::ifstream in(file);
  const json j = json::parse(in, nullptr, false);
  return j.is_object() ? j : json::object();
}

// A run part-way: a stage finished (progress.json) and no complete result yet.
bool someRunPartWay(const fs::path& work) {
  std::error_code ec;
  if (!fs::exists(work / "runs", ec)) return false;
  for (const auto& e : fs::directory_iterator(work / "runs", ec))
    if (fs::exists(e.path() / "progress.json") && !readJson(e.path() / "result.json").value("complete", false))
      return true;
  return false;
}

// Processes whose command line names `part` (the workdir of their manifest).
int processesNaming(const std::string& part) {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::ifstream in(e.path() / "cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmdline.find("run-point") != std::string::npos && cmdline.find(part) != std::string::npos) ++n;
  }
  return n;
}

bool anyNamed(const fs::path& dir, const std::string& prefix) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
  return false;
}

}  // namespace

TEST_CASE(
    "calibrate: SIGINT, even to a start that ignored it, stops the runs at a checkpoint, and a rerun redoes nothing") {
  const auto dir = freshDir("interrupt");
  const auto config = writeConfig(dir, tinyCalibration());
  // A workdir with a quote and a command substitution: no shell or gnuplot script runs it.
  const auto work = dir / "w'$(touch PWNED_by_workdir)'x";
  const auto errFile = dir / "stderr";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    ::signal(SIGINT, SIG_IGN);  // as `repose calibrate … &` from a script: exec keeps it ignored
    const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(err, STDERR_FILENO), ::dup2(null, STDOUT_FILENO), ::dup2(null, STDIN_FILENO);
    ::execl(REPOSE_EXE, REPOSE_EXE, "calibrate", config.c_str(), "--workdir", work.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!someRunPartWay(work) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGINT);  // to calibrate alone, as `kill -INT` from another terminal
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  const std::string err = readWhole(errFile);
  CHECK_MESSAGE(err.find("repose: error: interrupted by SIGINT in stage ") != std::string::npos, err);
  CHECK(err.find("rerun the same command to continue") != std::string::npos);
  CHECK_MESSAGE(err.find("failed") == std::string::npos, err);  // the progress lines count no stopped run as failed
  CHECK(processesNaming(work.string()) == 0);                   // its runs ended with it
  // The run that was part-way saved its state when the signal reached it.
  int interrupted = 0;
  for (const auto& e : fs::directory_iterator(work / "runs")) {
    const json r = readJson(e.path() / "result.json");
    if (!r.value("complete", true) && r.contains("interrupted_in")) ++interrupted;
    CHECK_FALSE(fs::exists(e.path() / "failed.json"));  // an interruption is not a failure
  }
  CHECK(interrupted >= 1);
  const auto before = finishedRuns(work);

  const std::string rerun = "cd " + shellQuote(dir.string()) + " && " + shellQuote(REPOSE_EXE) + " calibrate " +
                            shellQuote(config.string()) + " --workdir " + shellQuote(work.string()) +
                            " --json > out.json 2> err2.txt";
  REQUIRE_MESSAGE(std::system(rerun.c_str()) == 0, readWhole(dir / "err2.txt"));
  const auto after = finishedRuns(work);
  CHECK(after.size() == 5);
  for (const auto& run : before) {
    const auto& hash = run.first;  // not a structured binding: clang 14 cannot capture one
    const auto& mtime = run.second;
    REQUIRE(after.count(hash) == 1);
    CHECK_MESSAGE(after.at(hash) == mtime, "run " << hash << " was recomputed");
  }
  int resumed = 0;
  for (const auto& [hash, mtime] : after)
    resumed += readJson(work / "runs" / hash / "result.json").contains("resumed_after");
  CHECK(resumed >= 1);  // the part-way run went on after its finished stage
  const json report = readJson(work / "report.json");
  CHECK(report.value("plot_errors", json::array()).empty());
  CHECK(fs::exists(work / "plots" / "ascent.png"));
  CHECK_FALSE(anyNamed(dir, "PWNED"));
  fs::remove_all(dir);
}
