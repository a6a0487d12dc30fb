#pragma once

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "read_whole.h"

// Runs the repose executable as a user would, capturing exit code, stdout and stderr.
struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// `args` is appended to the executable path as shell words (quote them yourself).
inline CommandResult runRepose(const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("repose-cli-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const auto outFile = dir / "stdout", errFile = dir / "stderr";
  const std::string cmd = std::string("'") + REPOSE_EXE + "' " + args + " >'" + outFile.string() + "' 2>'" +
                          errFile.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readWhole(outFile);
  r.err = readWhole(errFile);
  std::filesystem::remove_all(dir);
  return r;
}
