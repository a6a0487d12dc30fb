#include <filesystem>
#include <fstream>

#include <doctest/doctest.h>

#include "run_store.h"

namespace fs = std::filesystem;
using nlohmann::json;

TEST_CASE("run store: content hash is stable and sensitive to every setting") {
  const json a{{"seed_seed", {{"static_friction", 0.34}}}, {"fill", {{"random_seed", 1}}}};
  const json sameOtherOrder = json::parse(R"({"fill":{"random_seed":1},"seed_seed":{"static_friction":0.34}})");
  const json other{{"seed_seed", {{"static_friction", 0.35}}}, {"fill", {{"random_seed", 1}}}};
  CHECK(repose::cli::contentHash(a) == repose::cli::contentHash(sameOtherOrder));
  CHECK(repose::cli::contentHash(a) != repose::cli::contentHash(other));
  CHECK(repose::cli::contentHash(a).size() == 16);
  // FNV-1a of the empty object's text "{}", computed by hand from the published constants.
  CHECK(repose::cli::contentHash(json::object()) == "08f44b07b5901a25");
}

TEST_CASE("run store: points, results and manifests live in the workdir") {
  const auto dir = fs::temp_directory_path() / ("repose-runstore-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const repose::cli::RunStore store(dir);
  const json p{{"fill", {{"random_seed", 7}}}};
  const auto h = store.add(p);
  CHECK(store.point(h) == p);
  CHECK_FALSE(store.isDone(h));
  CHECK_FALSE(store.result(h).has_value());
  { std::ofstream(store.runDir(h) / "result.json") << R"({"complete":false})"; }
  CHECK_FALSE(store.isDone(h));
  { std::ofstream(store.runDir(h) / "result.json") << R"({"complete":true,"geometric":{"mean_deg":21.5}})"; }
  CHECK(store.isDone(h));
  CHECK(store.result(h)->at("geometric").at("mean_deg") == 21.5);
  const auto m = store.writeManifest("screening", {h});
  const auto read = repose::cli::readManifest(m);
  CHECK(read.stage == "screening");
  CHECK(read.hashes == std::vector<std::string>{h});
  CHECK(read.workdir == store.workdir());
  fs::remove_all(dir);
}

TEST_CASE("run store: a manifest's run ids and stage are names under the workdir, never paths") {
  const auto dir = fs::temp_directory_path() / ("repose-manifest-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto file = dir / "m.json";
  auto write = [&](const json& m) { std::ofstream(file) << m.dump(); };
  const std::string work = (dir / "w").string();
  write({{"workdir", work}, {"stage", "screening"}, {"runs", {"0123456789abcdef", "../../../../x"}}});
  CHECK_THROWS_WITH(repose::cli::readManifest(file),
                    doctest::Contains("/runs/1 \"../../../../x\" is not a run id (16 hex digits)"));
  write({{"workdir", work}, {"stage", "screening"}, {"runs", {"0123456789ABCDEF"}}});
  CHECK_THROWS_WITH(repose::cli::readManifest(file), doctest::Contains("/runs/0"));
  write({{"workdir", work}, {"stage", "../x"}, {"runs", json::array()}});
  CHECK_THROWS_WITH(repose::cli::readManifest(file), doctest::Contains("/stage \"../x\" is not a stage name"));
  write({{"workdir", "relative/w"}, {"stage", "screening"}, {"runs", json::array()}});
  CHECK_THROWS_WITH(repose::cli::readManifest(file), doctest::Contains("/workdir must be an absolute path"));
  CHECK(repose::cli::isContentHash(repose::cli::contentHash(json::object())));
  fs::remove_all(dir);
}
