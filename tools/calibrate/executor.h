#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace repose::cli {

/// Where the runs of a manifest are executed. Each run is `repose run-point MANIFEST INDEX`,
/// which does nothing for a run that has finished, so executing a manifest again only does
/// what is left.
struct ExecutorOptions {
  std::string kind = "local";                       ///< "local" (child processes here) or "slurm" (a job array)
  int jobs = 1;                                     ///< local: runs at a time
  int threadsPerRun = 1;                            ///< OpenMP threads for each run (Slurm: --cpus-per-task)
  std::string slurmPartition;                       ///< empty = the cluster's default
  std::filesystem::path repose = "/proc/self/exe";  ///< the repose executable the runs call
  /// Called as each run ends: its manifest index, whether it finished (exit 0) and its wall time
  /// in seconds (local: from its start to its end; Slurm: its result.json's wall_s, NaN without
  /// one, all called once the job array has ended).
  std::function<void(int index, bool finished, double wallSeconds)> runEnded;
};

/// Throws, naming `what` (e.g. the config key), unless `partition` is a Slurm partition name
/// or a comma-separated list of them (letters, digits, _ . -), or empty (the cluster's default).
void requireSlurmPartition(const std::string& partition, const std::string& what);

/// Executes the runs of `manifest` at `indices` and waits for all of them. Returns the indices
/// whose run-point exited with an error (their failed.json says why). Under an InterruptGuard,
/// an interrupt stops the runs at their next checkpoint (local: the signal is passed on; Slurm:
/// the job array is cancelled) and they are waited for; the caller looks at the guard's flag.
std::vector<int> executeRuns(const std::filesystem::path& manifest, const std::vector<int>& indices,
                             const ExecutorOptions& options);

}  // namespace repose::cli
