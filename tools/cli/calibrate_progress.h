#pragma once

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>

namespace repose::cli {

/// Seconds left for `remaining` runs that take `meanWallS` each, `jobs` at a time: the runs are
/// shared over min(jobs, remaining) slots. Nothing without a mean (no run has ended yet) or
/// with `jobs` < 1 (how many run at once is not known: a Slurm job array).
std::optional<double> etaSeconds(std::size_t remaining, std::optional<double> meanWallS, int jobs);

/// A duration as a person reads it: "8 s", "3 min 05 s", "1 h 02 min".
std::string formatDuration(double seconds);

/// One stage's runs as `repose calibrate` counts them while they run.
struct StageTally {
  std::string stage;
  std::size_t total = 0;    ///< the stage's runs, finished earlier ones included
  std::size_t pending = 0;  ///< of those, the runs this call executes
  std::size_t finished = 0, failed = 0;
  double wallSum = 0;         ///< over the finished runs whose wall time is known
  std::size_t timedRuns = 0;  ///< how many those are
  std::optional<double> lastWall;

  std::size_t done() const { return total - pending + finished; }
  std::size_t remaining() const { return pending - finished - failed; }
  std::optional<double> meanWall() const;
};

/// "ascent: 3/5 runs done, last 4.1 s, mean 4.0 s, about 8 s left": a stage's progress line;
/// `fallbackMean` (the previous stage's mean run time) stands in before a run of this stage ends.
std::string progressLine(const StageTally& t, std::optional<double> fallbackMean, int jobs);

/// Prints a calibration's progress to `out`: on a terminal one line rewritten with '\r' as each
/// run ends, otherwise (a log) one line per ended run.
class CalibrationProgressPrinter {
 public:
  /// `jobs`: runs at a time, or 0 where that is not known (then no time left is shown).
  CalibrationProgressPrinter(std::FILE* out, bool live, std::string executor, int jobs);
  ~CalibrationProgressPrinter();
  CalibrationProgressPrinter(const CalibrationProgressPrinter&) = delete;
  CalibrationProgressPrinter& operator=(const CalibrationProgressPrinter&) = delete;

  void stageStarted(const std::string& stage, std::size_t pending, std::size_t total);
  void runEnded(const std::string& stage, bool finished, double wallSeconds);
  void stageDoneEarlier(const std::string& stage, std::size_t total);
  /// Ends the live line, so that what is printed next starts on a line of its own.
  void breakLine();

 private:
  void show(const std::string& line);

  std::FILE* out_;
  bool live_, lineOpen_ = false;
  std::size_t shownLength_ = 0;
  std::string executor_;
  int jobs_;
  StageTally tally_;
  std::optional<double> previousMean_;
};

}  // namespace repose::cli
