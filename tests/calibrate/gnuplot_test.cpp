// Strings from a config or a path reach gnuplot as string literals, never as code.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "gnuplot.h"

namespace fs = std::filesystem;
using repose::cli::gnuplotQuote;

TEST_CASE("gnuplot: a quoted string doubles its quotes and has no line break") {
  CHECK(gnuplotQuote("A") == "'A'");
  CHECK(gnuplotQuote("O'Brien") == "'O''Brien'");
  CHECK(gnuplotQuote("a\nsystem 'x'") == "'a system ''x'''");
  CHECK(gnuplotQuote("`id` $(id) \"q\"") == "'`id` $(id) \"q\"'");  // nothing expands in single quotes
}

TEST_CASE("gnuplot: a hostile label and output folder make a plot and run nothing") {
  if (repose::cli::gnuplotPngTerminal().empty()) {
    MESSAGE("skipped: gnuplot with a PNG terminal is not installed");
    return;
  }
  const fs::path root = fs::temp_directory_path() / ("repose-gnuplot-" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path dir = root / "w'$(touch PWNED_by_path)'x`touch PWNED_by_tick`";
  fs::create_directories(dir);
  const fs::path before = fs::current_path();
  fs::current_path(root);  // where gnuplot's `system` or a shell would create the files
  const std::string label =
      "B' ; system \"touch PWNED_by_label\" ; set xlabel 'B`touch PWNED_by_label_tick`\n"
      "system 'touch PWNED_by_line'";
  std::string error;
  const bool made =
      repose::cli::renderGnuplot("set xlabel " + gnuplotQuote(label) + "\nplot x\n", dir / "plot.png", error, 200, 150);
  fs::current_path(before);
  CHECK_MESSAGE(made, error);
  CHECK(fs::file_size(dir / "plot.png") > 0);
  for (const auto& e : fs::recursive_directory_iterator(root))
    CHECK_MESSAGE(e.path().filename().string().rfind("PWNED", 0) != 0, e.path());
  fs::remove_all(root);
}

TEST_CASE("gnuplot: a plot that cannot take its name says why and leaves no temporary") {
  if (repose::cli::gnuplotPngTerminal().empty()) {
    MESSAGE("skipped: gnuplot with a PNG terminal is not installed");
    return;
  }
  const fs::path dir = fs::temp_directory_path() / ("repose-gnuplot-rename-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "plot.png" / "inside");  // a folder that is not empty holds the name
  std::string error;
  CHECK_FALSE(repose::cli::renderGnuplot("plot x\n", dir / "plot.png", error, 200, 150));
  CHECK(error.find("cannot rename") != std::string::npos);
  CHECK(error.find("plot.png") != std::string::npos);
  for (const auto& e : fs::directory_iterator(dir))
    CHECK_MESSAGE(e.path().filename().string().find(".tmp") == std::string::npos, e.path());
  fs::remove_all(dir);
}
