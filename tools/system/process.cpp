#include "process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "interrupt.h"

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX declares it in no header

namespace repose::cli {

namespace {

// Both ends of a pipe, closed on every path out.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() {
    if (::pipe2(fd, O_CLOEXEC) != 0) throw std::runtime_error("cannot create a pipe for a child process");
  }
  ~Pipe() { closeBoth(); }
  void close(int end) {
    if (fd[end] >= 0) ::close(fd[end]);
    fd[end] = -1;
  }
  void closeBoth() { close(0), close(1); }
};

}  // namespace

ProcessOutput runProcess(const std::vector<std::string>& argv, const ProcessOptions& options) {
  ProcessOutput result;
  Pipe in, out;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.fd[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.fd[1], STDERR_FILENO);
  std::vector<std::string> args = argv;
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, cargs[0], &actions, nullptr, cargs.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return result;
  result.started = true;
  in.close(0);
  out.close(1);
  in.close(1);
  bool toldInterrupted = false;
  char buf[4096];
  for (;;) {
    // Woken by output, by a signal (EINTR) or every half second, so that an interrupt that
    // arrives just before the wait is seen too.
    pollfd wait{out.fd[0], POLLIN, 0};
    const int ready = ::poll(&wait, 1, 500);
    if (ready == 0) errno = EINTR;
    const ssize_t n = ready > 0 ? ::read(out.fd[0], buf, sizeof buf) : -1;
    if (n > 0) result.output.append(buf, static_cast<std::size_t>(n));
    if (options.onOutput && InterruptGuard::flag().load() && !toldInterrupted) {
      toldInterrupted = true;
      options.onOutput(result.output, true);
    }
    if (n > 0 && options.onOutput) options.onOutput(result.output, false);
    if (n == 0 || (n < 0 && errno != EINTR)) break;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace repose::cli
