#include "calibrate_progress.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace repose::cli {

std::optional<double> etaSeconds(std::size_t remaining, std::optional<double> meanWallS, int jobs) {
  if (!meanWallS || !std::isfinite(*meanWallS) || jobs < 1) return std::nullopt;
  if (remaining == 0) return 0.0;
  const auto slots = std::min<std::size_t>(static_cast<std::size_t>(jobs), remaining);
  return *meanWallS * static_cast<double>(remaining) / static_cast<double>(slots);
}

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[48];
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return text;
}

std::optional<double> StageTally::meanWall() const {
  if (timedRuns == 0) return std::nullopt;
  return wallSum / static_cast<double>(timedRuns);
}

std::string progressLine(const StageTally& t, std::optional<double> fallbackMean, int jobs) {
  std::string line = t.stage + ": " + std::to_string(t.done()) + "/" + std::to_string(t.total) + " runs done";
  if (t.failed > 0) line += ", " + std::to_string(t.failed) + " failed";
  if (t.lastWall) line += ", last " + formatDuration(*t.lastWall);
  const auto mean = t.meanWall() ? t.meanWall() : fallbackMean;
  if (t.meanWall()) line += ", mean " + formatDuration(*mean);
  if (t.remaining() == 0) return line;
  if (const auto eta = etaSeconds(t.remaining(), mean, jobs))
    line += ", about " + formatDuration(*eta) + " left" + (t.meanWall() ? "" : " (from the previous stage's runs)");
  return line;
}

CalibrationProgressPrinter::CalibrationProgressPrinter(std::FILE* out, bool live, std::string executor, int jobs)
    : out_(out), live_(live), executor_(std::move(executor)), jobs_(jobs) {}

CalibrationProgressPrinter::~CalibrationProgressPrinter() {
  breakLine();
}

void CalibrationProgressPrinter::stageStarted(const std::string& stage, std::size_t pending, std::size_t total) {
  breakLine();
  if (tally_.meanWall()) previousMean_ = tally_.meanWall();
  tally_ = StageTally{stage, total, pending, 0, 0, 0, 0, std::nullopt};
  if (jobs_ > 0)
    std::fprintf(out_, "%s: %zu of %zu runs to do (%s, %d at a time)\n", stage.c_str(), pending, total,
                 executor_.c_str(), jobs_);
  else
    std::fprintf(out_, "%s: %zu of %zu runs to do (%s)\n", stage.c_str(), pending, total, executor_.c_str());
  if (live_) show(progressLine(tally_, previousMean_, jobs_));
  std::fflush(out_);
}

void CalibrationProgressPrinter::runEnded(const std::string& stage, bool finished, double wallSeconds) {
  if (stage != tally_.stage) return;  // not the stage that started (cannot happen: the workflow runs one at a time)
  (finished ? tally_.finished : tally_.failed) += 1;
  if (finished && std::isfinite(wallSeconds)) {
    tally_.wallSum += wallSeconds;
    ++tally_.timedRuns;
    tally_.lastWall = wallSeconds;
  }
  const std::string line = progressLine(tally_, previousMean_, jobs_);
  if (live_) {
    show(line);
    if (tally_.remaining() == 0) breakLine();
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void CalibrationProgressPrinter::stageDoneEarlier(const std::string& stage, std::size_t total) {
  breakLine();
  std::fprintf(out_, "%s: all %zu runs finished earlier\n", stage.c_str(), total);
  std::fflush(out_);
}

// The padding blanks out what is left of a longer line before it.
void CalibrationProgressPrinter::show(const std::string& line) {
  const std::size_t padding = lineOpen_ && shownLength_ > line.size() ? shownLength_ - line.size() : 0;
  std::fprintf(out_, "\r%s%s", line.c_str(), std::string(padding, ' ').c_str());
  shownLength_ = line.size();
  lineOpen_ = true;
}

void CalibrationProgressPrinter::breakLine() {
  if (!lineOpen_) return;
  std::fputc('\n', out_);
  std::fflush(out_);
  lineOpen_ = false;
  shownLength_ = 0;
}

}  // namespace repose::cli
