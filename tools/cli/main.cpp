#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "build_info.h"
#include "commands.h"
#include "errors.h"

namespace {

int reportError(const std::string& message, int code) {
  std::string line = message;
  for (char& c : line)
    if (c == '\n') c = ' ';
  std::cerr << "repose: error: " << line << '\n';
  return code;
}

// "filesystem error: cannot create directories: No such file or directory [/proc/x]" as
// "/proc/x: cannot create directories: No such file or directory": the file first, as every
// other message of the tool names it.
std::string filesystemMessage(const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  for (const auto* p : {&e.path2(), &e.path1()}) {
    const std::string tail = " [" + p->string() + "]";
    if (!p->empty() && what.size() >= tail.size() && what.compare(what.size() - tail.size(), tail.size(), tail) == 0)
      what.erase(what.size() - tail.size());
  }
  return e.path1().empty() ? what : e.path1().string() + ": " + what;
}

// "[json.exception.type_error.302] type must be number" without the library's tag.
std::string jsonMessage(const nlohmann::json::exception& e) {
  std::string what = e.what();
  if (!what.empty() && what.front() == '[') what.erase(0, what.find(']') + 1);
  while (!what.empty() && what.front() == ' ') what.erase(0, 1);
  return "unexpected JSON content: " + what;
}

}  // namespace

int main(int argc, char** argv) {
  // GSL's default handler aborts the process (exit 134) on a domain error; every GSL call of
  // Repose checks its status or result instead.
  gsl_set_error_handler_off();

  CLI::App app{"Repose: calibrate DEM material parameters from angle-of-repose tests", "repose"};
  app.set_version_flag("--version",
                       "repose " + repose::cli::reposeVersion() + " (commit " + repose::cli::reposeCommit() + ")");
  app.require_subcommand(1);
  app.footer("Run 'repose <command> --help' for the options of one command.");

  repose::cli::addAnalyzeCommand(app);
  repose::cli::addCalibrateCommand(app);
  repose::cli::addDesignCommand(app);
  repose::cli::addDischargeCommand(app);
  repose::cli::addMaterialCommand(app);
  repose::cli::addMeasureCommand(app);
  repose::cli::addOptimizeCommand(app);
  repose::cli::addRenderCommand(app);
  repose::cli::addRunPointCommand(app);
  repose::cli::addShapeCommand(app);
  repose::cli::addSimulateCommand(app);
  repose::cli::addStatsCommand(app);
  repose::cli::addSyntheticHeapCommand(app);
  repose::cli::addTimestepCommand(app);
  repose::cli::addVerifyCommand(app);

  // `repose help` as `repose --help`; a first word that names no command says so (CLI11 would
  // only say that a subcommand is required).
  if (argc > 1 && std::strcmp(argv[1], "help") == 0) {
    std::cout << app.help();
    return 0;
  }
  if (argc > 1 && argv[1][0] != '-') {
    const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
    const bool known =
        std::any_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->check_name(argv[1]); });
    if (!known)
      return reportError(std::string("unknown command '") + argv[1] + "' (run 'repose --help' for the list)", 2);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return reportError(e.what(), 2);
  } catch (const repose::cli::UsageError& e) {
    return reportError(e.what(), 2);
  } catch (const std::bad_alloc&) {
    return reportError("not enough memory for this input (a smaller image, design or fill needs less)", 1);
  } catch (const std::filesystem::filesystem_error& e) {
    return reportError(filesystemMessage(e), 1);
  } catch (const nlohmann::json::exception& e) {
    return reportError(jsonMessage(e), 1);
  } catch (const std::exception& e) {
    return reportError(e.what(), 1);
  }
  return 0;
}
