#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"

TEST_CASE("repose --version prints the version") {
  const auto r = runRepose("--version");
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("repose 0.") == 0);
  // and the commit it was built from: 12 hex digits in a git checkout, "unknown" outside one
  const auto commit = r.out.find("(commit ");
  REQUIRE(commit != std::string::npos);
  const std::string id = r.out.substr(commit + 8, r.out.find(')', commit) - commit - 8);
  CHECK((id == "unknown" || (id.size() == 12 && id.find_first_not_of("0123456789abcdef") == std::string::npos)));
}

TEST_CASE("repose --help lists the subcommands") {
  const auto r = runRepose("--help");
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("timestep") != std::string::npos);
}

TEST_CASE("repose help lists the subcommands, and a word that names no command says so") {
  const auto help = runRepose("help");
  CHECK(help.exitCode == 0);
  CHECK(help.out.find("calibrate") != std::string::npos);
  const auto r = runRepose("nosuchcmd --json");
  CHECK(r.exitCode == 2);
  CHECK(r.err == "repose: error: unknown command 'nosuchcmd' (run 'repose --help' for the list)\n");
}

TEST_CASE("an output path that is a folder is named, with no errno text") {
  const auto dir = std::filesystem::temp_directory_path() / ("repose-outdir-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto r = runRepose("design ccd -k 2 -o '" + dir.string() + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + dir.string() + ": is a directory; give a file name\n");
  CHECK(r.err.find("Success") == std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a file-system error names its path first, without the library's prefix") {
  const auto r = runRepose("simulate '" + std::string(REPOSE_SOURCE_DIR) +
                           "/samples/quick.json' --out /proc/repose-cannot-create --threads 1");
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: /proc/repose-cannot-create: cannot create directories: No such file or directory\n");
}

TEST_CASE("usage errors exit 2 with one line on stderr") {
  const auto none = runRepose("");
  CHECK(none.exitCode == 2);
  CHECK(none.err.rfind("repose: error: ", 0) == 0);

  const auto unknown = runRepose("no-such-command");
  CHECK(unknown.exitCode == 2);
  CHECK(unknown.err.rfind("repose: error: ", 0) == 0);
  CHECK(unknown.err.find('\n') == unknown.err.size() - 1);

  const auto badValue = runRepose("timestep --radius-mm -3");
  CHECK(badValue.exitCode == 2);
  CHECK(badValue.err.find("--radius-mm") != std::string::npos);
}

TEST_CASE("runtime errors exit 1 with one line on stderr") {
  const auto file = std::filesystem::temp_directory_path() / ("repose-badjson-" + std::to_string(::getpid()) + ".json");
  { std::ofstream(file) << "{\"name\": "; }
  const auto r = runRepose("simulate '" + file.string() + "' --threads 1");
  CHECK(r.exitCode == 1);
  CHECK(r.err.rfind("repose: error: " + file.string() + ": not valid JSON", 0) == 0);
  CHECK(r.err.find('\n') == r.err.size() - 1);
  std::filesystem::remove(file);
}

TEST_CASE("timestep refuses material constants outside the heap config's plausible ranges") {
  const auto r = runRepose("timestep --radius-mm 1 --shear-modulus-pa -5");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("--shear-modulus-pa") != std::string::npos);
  CHECK(runRepose("timestep --radius-mm 1 --shear-modulus-pa 1e300").exitCode == 2);
  CHECK(runRepose("timestep --radius-mm 1 --density-kg-m3 1e300").exitCode == 2);
  CHECK(runRepose("timestep --radius-mm 1 --poisson 0.5").exitCode == 2);
}

TEST_CASE("repose timestep --json gives the time step") {
  const auto r = runRepose("timestep --radius-mm 1 --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  // pi r sqrt(rho / G) / (0.1631 nu + 0.8766) at the SH361 defaults, relative to its size
  // (doctest's default scale of 1 would let any value below 1e-4 s pass).
  CHECK(j["rayleigh_time_step_s"].get<double>() == doctest::Approx(2.4939957e-5).epsilon(1e-7).scale(0));
  CHECK(j["smallest_radius_mm"] == 1.0);
  CHECK(j["density_kg_m3"] == 461.5);
  CHECK(j["time_step_s"].get<double>() == doctest::Approx(0.2 * j["rayleigh_time_step_s"].get<double>()));
}
