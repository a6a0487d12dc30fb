#pragma once

#include <sys/types.h>

#include <atomic>

namespace repose::cli {

/// While one lives, SIGINT and SIGTERM do not end the process: they set a flag that long work
/// polls so that it can stop at a checkpoint, and they are passed on to the child processes
/// registered with forwardInterruptsTo. The handlers are installed even where the signal was
/// ignored on entry (a background start from a script ignores SIGINT), and the earlier
/// dispositions come back when the guard ends. Only one guard may live at a time.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Set once SIGINT or SIGTERM arrived; what HeapRunControl::interrupted points to.
  static const std::atomic<bool>& flag();
  /// The signal that arrived first, 0 if none.
  static int signal();
};

/// From now on a SIGINT or SIGTERM that reaches this process is sent to `child` too (an
/// interrupt that arrived before is sent at once). At most 1,024 children at a time.
void forwardInterruptsTo(pid_t child);
/// Ends forwarding to a child that has been reaped.
void stopForwardingTo(pid_t child);

}  // namespace repose::cli
