#include "interrupt.h"

#include <signal.h>

#include <array>
#include <stdexcept>

namespace repose::cli {

namespace {

// Lock-free atomics are what a signal handler may touch.
std::atomic<bool> gInterrupted{false};
std::atomic<int> gSignal{0};
std::array<std::atomic<pid_t>, 1024> gChildren{};
std::atomic<bool> gGuardAlive{false};
struct sigaction gPreviousInt {
}, gPreviousTerm{};

extern "C" void reposeInterruptHandler(int sig) {
  int none = 0;
  gSignal.compare_exchange_strong(none, sig);
  gInterrupted.store(true);
  for (auto& c : gChildren)
    if (const pid_t pid = c.load(); pid > 0) ::kill(pid, sig);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  if (gGuardAlive.exchange(true)) throw std::logic_error("InterruptGuard: one is already installed");
  gInterrupted.store(false);
  gSignal.store(0);
  struct sigaction sa {};
  sa.sa_handler = reposeInterruptHandler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and the waiter looks at the flag
  ::sigaction(SIGINT, &sa, &gPreviousInt);
  ::sigaction(SIGTERM, &sa, &gPreviousTerm);
}

InterruptGuard::~InterruptGuard() {
  ::sigaction(SIGINT, &gPreviousInt, nullptr);
  ::sigaction(SIGTERM, &gPreviousTerm, nullptr);
  for (auto& c : gChildren) c.store(0);
  gGuardAlive.store(false);
}

const std::atomic<bool>& InterruptGuard::flag() {
  return gInterrupted;
}

int InterruptGuard::signal() {
  return gSignal.load();
}

void forwardInterruptsTo(pid_t child) {
  for (auto& c : gChildren) {
    pid_t empty = 0;
    if (c.compare_exchange_strong(empty, child)) {
      // An interrupt that came between the child's start and here was not passed on.
      if (const int sig = gSignal.load(); sig != 0) ::kill(child, sig);
      return;
    }
  }
  throw std::runtime_error("more than 1024 child processes at once");
}

void stopForwardingTo(pid_t child) {
  for (auto& c : gChildren) {
    pid_t expected = child;
    if (c.compare_exchange_strong(expected, 0)) return;
  }
}

}  // namespace repose::cli
