#include "executor.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <limits>
#include <map>
#include <regex>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "interrupt.h"
#include "process.h"
#include "run_store.h"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX declares it in no header

namespace repose::cli {

namespace fs = std::filesystem;

namespace {

fs::path reposeExecutable(const ExecutorOptions& o) {
  std::error_code ec;
  const auto p = fs::canonical(o.repose, ec);
  if (ec) throw std::runtime_error("cannot find the repose executable " + o.repose.string());
  return p;
}

// The run starts with SIGINT and SIGTERM at their defaults and unblocked, whatever this process
// inherited, so that its own handlers (a checkpoint, then exit) are what an interrupt meets.
pid_t spawnRunPoint(const fs::path& exe, const fs::path& manifest, int index, const fs::path& log, int threads) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  const std::string indexText = std::to_string(index), threadsText = std::to_string(threads);
  std::vector<std::string> args{exe.string(), "run-point", manifest.string(), indexText, "--threads", threadsText};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + exe.string() + " run-point: error " + std::to_string(rc));
  return pid;
}

// Once an interrupt arrives no run is started; those running were sent the signal (they save
// their stage and exit) and are waited for, so that nothing is left running or half-written.
std::vector<int> executeLocal(const fs::path& manifest, const std::vector<int>& indices, const ExecutorOptions& o) {
  const auto exe = reposeExecutable(o);
  const auto m = readManifest(manifest);
  const RunStore store(m.workdir);
  using Clock = std::chrono::steady_clock;
  struct Running {
    int index;
    Clock::time_point started;
  };
  std::map<pid_t, Running> running;
  std::vector<int> failed;
  auto reapOne = [&] {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0 && errno == EINTR) return;
    if (pid <= 0) throw std::runtime_error("waiting for run-point processes failed");
    const auto it = running.find(pid);
    if (it == running.end()) return;
    stopForwardingTo(pid);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok) failed.push_back(it->second.index);
    const double wall = std::chrono::duration<double>(Clock::now() - it->second.started).count();
    const int index = it->second.index;
    running.erase(it);
    // A run an interrupt stopped saved its stage: it is neither finished nor failed.
    if (o.runEnded && (ok || !InterruptGuard::flag().load())) o.runEnded(index, ok, wall);
  };
  for (const int i : indices) {
    while (static_cast<int>(running.size()) >= std::max(1, o.jobs)) reapOne();
    if (InterruptGuard::flag().load()) break;
    const auto dir = store.runDir(m.hashes.at(static_cast<std::size_t>(i)));
    fs::create_directories(dir);
    const pid_t pid = spawnRunPoint(exe, manifest, i, dir / "log.txt", o.threadsPerRun);
    running.emplace(pid, Running{i, Clock::now()});
    forwardInterruptsTo(pid);
  }
  while (!running.empty()) reapOne();
  return failed;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The options go on sbatch's command line, not into #SBATCH lines of the script, so that no
// value (a path with a line break, a partition) can add a line to what the node runs; the
// script holds one exec line whose paths are shell-quoted.
std::vector<int> executeSlurm(const fs::path& manifest, const std::vector<int>& indices, const ExecutorOptions& o) {
  requireSlurmPartition(o.slurmPartition, "slurm partition");
  const auto exe = reposeExecutable(o);
  const auto m = readManifest(manifest);
  const RunStore store(m.workdir);
  std::string array;
  for (const int i : indices) {
    if (!array.empty()) array += ',';
    array += std::to_string(i);
  }
  const auto script = m.workdir / "slurm" / (m.stage + ".sbatch");
  const std::string threads = std::to_string(o.threadsPerRun);
  writeFileAtomically(script,
                      "#!/bin/bash\n# submitted by repose calibrate; the sbatch options are on its command line\n"
                      "exec " +
                          shellQuote(exe.string()) + " run-point " + shellQuote(manifest.string()) +
                          " \"$SLURM_ARRAY_TASK_ID\" --threads " + threads + "\n");
  std::vector<std::string> argv{"sbatch",
                                "--parsable",
                                "--wait",  // blocks until every task has ended; the result files say which finished
                                "--job-name=repose-" + m.stage,
                                "--array=" + array,
                                "--cpus-per-task=" + threads,
                                "--output=" + (m.workdir / "slurm" / (m.stage + "_%a.log")).string()};
  if (!o.slurmPartition.empty()) argv.push_back("--partition=" + o.slurmPartition);
  argv.push_back(script.string());
  ProcessOptions watch;
  // An interrupt cancels the job array: Slurm sends its tasks SIGTERM, they save their stage.
  watch.onOutput = [](const std::string& output, bool interrupted) {
    const auto id = output.substr(0, output.find_first_of(";\n"));
    if (interrupted && !id.empty() && id.find_first_not_of("0123456789") == std::string::npos)
      runProcess({"scancel", id});
  };
  auto run = runProcess(argv, watch);
  if (!run.started || run.exitCode == 127)
    throw std::runtime_error("sbatch is not available (install Slurm or use --executor local)");
  std::vector<int> failed;
  for (const int i : indices) {
    const auto& hash = m.hashes.at(static_cast<std::size_t>(i));
    const bool done = store.isDone(hash);
    if (!done) failed.push_back(i);
    if (!o.runEnded || (!done && InterruptGuard::flag().load())) continue;
    const auto result = done ? store.result(hash) : std::nullopt;
    const double wall = result && (*result)["wall_s"].is_number() ? (*result)["wall_s"].get<double>()
                                                                  : std::numeric_limits<double>::quiet_NaN();
    o.runEnded(i, done, wall);
  }
  if (failed.size() == indices.size() && run.exitCode != 0 && !InterruptGuard::flag().load()) {
    while (!run.output.empty() && (run.output.back() == '\n' || run.output.back() == '\r')) run.output.pop_back();
    throw std::runtime_error("Slurm job array for stage " + m.stage + " failed: " + run.output);
  }
  return failed;
}

}  // namespace

void requireSlurmPartition(const std::string& partition, const std::string& what) {
  static const std::regex allowed("[A-Za-z0-9_.,-]*");
  if (!std::regex_match(partition, allowed))
    throw std::runtime_error(what + " " + nlohmann::json(partition).dump() +
                             ": only letters, digits and _ . , - are allowed (a comma separates partitions)");
}

std::vector<int> executeRuns(const fs::path& manifest, const std::vector<int>& indices, const ExecutorOptions& o) {
  if (indices.empty()) return {};
  if (o.kind == "local") return executeLocal(manifest, indices, o);
  if (o.kind == "slurm") return executeSlurm(manifest, indices, o);
  throw std::runtime_error("unknown executor '" + o.kind + "' (valid: local, slurm)");
}

}  // namespace repose::cli
