#include "run_store.h"

#include <fstream>
#include <stdexcept>

#include "atomic_file.h"
#include "json_config.h"

namespace repose::cli {

namespace fs = std::filesystem;

RunStore::RunStore(const fs::path& workdir) : workdir_(fs::absolute(workdir).lexically_normal()) {}

fs::path RunStore::runDir(const std::string& hash) const {
  return workdir_ / "runs" / hash;
}

std::string RunStore::add(const nlohmann::json& pointConfig) const {
  const std::string hash = contentHash(pointConfig);
  const auto file = runDir(hash) / "point.json";
  if (!fs::exists(file)) writeFileAtomically(file, pointConfig.dump(2) + "\n");
  return hash;
}

nlohmann::json RunStore::point(const std::string& hash) const {
  return readJsonFile(runDir(hash) / "point.json");
}

bool RunStore::isDone(const std::string& hash) const {
  // An interrupted run leaves a result.json marked incomplete: that run is not done.
  const auto file = runDir(hash) / "result.json";
  if (!fs::exists(file)) return false;
  const auto r = readJsonFile(file);
  return r.value("complete", false);
}

std::optional<nlohmann::json> RunStore::result(const std::string& hash) const {
  if (!isDone(hash)) return std::nullopt;
  return readJsonFile(runDir(hash) / "result.json");
}

std::optional<std::string> RunStore::failure(const std::string& hash) const {
  const auto file = runDir(hash) / "failed.json";
  if (!fs::exists(file)) return std::nullopt;
  return readJsonFile(file).value("error", std::string("unknown error"));
}

fs::path RunStore::writeManifest(const std::string& stage, const std::vector<std::string>& hashes) const {
  const auto file = workdir_ / "manifests" / (stage + ".json");
  writeFileAtomically(
      file, nlohmann::json{{"workdir", workdir_.string()}, {"stage", stage}, {"runs", hashes}}.dump(2) + "\n");
  return file;
}

// The run ids and the stage name become file names under the workdir: only what writeManifest
// writes is accepted, so that a manifest cannot send a run's files elsewhere.
Manifest readManifest(const fs::path& file) {
  const auto j = readJsonFile(file);
  Manifest m;
  try {
    m = {j.at("workdir").get<std::string>(), j.at("stage").get<std::string>(),
         j.at("runs").get<std::vector<std::string>>()};
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(file.string() + ": not a Repose manifest (needs workdir, stage, runs)");
  }
  if (!m.workdir.is_absolute()) throw std::runtime_error(file.string() + ": /workdir must be an absolute path");
  if (m.stage.empty() || m.stage.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") != std::string::npos)
    throw std::runtime_error(file.string() + ": /stage " + nlohmann::json(m.stage).dump() +
                             " is not a stage name (lower-case letters, digits, -)");
  for (std::size_t i = 0; i < m.hashes.size(); ++i)
    if (!isContentHash(m.hashes[i]))
      throw std::runtime_error(file.string() + ": /runs/" + std::to_string(i) + " " +
                               nlohmann::json(m.hashes[i]).dump() + " is not a run id (16 hex digits)");
  return m;
}

}  // namespace repose::cli
