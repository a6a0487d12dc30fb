#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "commands.h"
#include "errors.h"
#include "heap_config.h"
#include "heap_run.h"
#include "interrupt.h"
#include "run_store.h"

namespace repose::cli {

namespace fs = std::filesystem;

namespace {

struct RunPointOptions {
  std::string manifest;
  int index = 0;
  int threads = 1;
};

// An exclusive flock on RUN/lock for the life of the process: two executors never run the same
// point at once (the second waits, then finds the run done), and a killed process (even kill -9)
// releases it, so a rerun takes the run over.
class RunLock {
 public:
  explicit RunLock(const fs::path& file) : fd_(::open(file.c_str(), O_RDWR | O_CREAT, 0644)) {
    if (fd_ < 0) throw std::runtime_error("cannot open " + file.string());
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno == EINTR && !InterruptGuard::flag().load()) continue;
      ::close(fd_);
      if (errno == EINTR) throw HeapInterrupted("interrupted while waiting for the lock " + file.string());
      throw std::runtime_error("cannot lock " + file.string());
    }
  }
  ~RunLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_;
};

void runPoint(const RunPointOptions& o) {
  const InterruptGuard interrupts;  // SIGINT/SIGTERM end the stage at a checkpoint, not the process
  const Manifest m = readManifest(o.manifest);
  if (o.index < 0 || o.index >= static_cast<int>(m.hashes.size()))
    throw UsageError("index " + std::to_string(o.index) + " is outside " + o.manifest + " (" +
                     std::to_string(m.hashes.size()) + " runs)");
  const RunStore store(m.workdir);
  const std::string& hash = m.hashes[static_cast<std::size_t>(o.index)];
  const fs::path dir = store.runDir(hash);
  if (store.isDone(hash)) {
    std::cout << "run " << hash << " is done already\n";
    return;
  }
  fs::create_directories(dir);
  const RunLock lock(dir / "lock");
  if (store.isDone(hash)) {  // another process finished it while this one waited for the lock
    std::cout << "run " << hash << " was finished by another process\n";
    return;
  }
  std::error_code ec;
  fs::remove(dir / "failed.json", ec);
  try {
    const auto point = store.point(hash);
    const HeapConfig config = parseHeapConfig(point, (dir / "point.json").string(), dir);
    HeapRunControl control;
    control.outDir = dir;
    control.threads = o.threads;
    control.interrupted = &InterruptGuard::flag();
    // A run killed part-way left its finished stages behind: go on from there.
    control.resume = fs::exists(dir / "progress.json");
    runHeapTest(config, control);
  } catch (const HeapInterrupted&) {
    throw;  // not a failure: the next run-point of this run goes on after its last finished stage
  } catch (const std::exception& e) {
    writeFileAtomically(dir / "failed.json", nlohmann::json{{"error", e.what()}}.dump(2) + "\n");
    throw;
  }
  std::cout << "run " << hash << " finished\n";
}

}  // namespace

void addRunPointCommand(CLI::App& app) {
  auto o = std::make_shared<RunPointOptions>();
  auto* sub = app.add_subcommand("run-point", "Run one simulation of a calibration manifest (used by the executors)");
  sub->add_option("manifest", o->manifest, "stage manifest (WORKDIR/manifests/<stage>.json)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("index", o->index, "run index in the manifest, from 0")->required();
  sub->add_option("--threads", o->threads, "OpenMP threads")->check(CLI::Range(0, 1024));
  sub->callback([o] { runPoint(*o); });
}

}  // namespace repose::cli
