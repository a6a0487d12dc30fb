#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "content_hash.h"  // a run's folder is named by its point's contentHash

namespace repose::cli {

/// The runs of a calibration, one folder each: WORKDIR/runs/<content-hash>/ holding point.json
/// (the simulation config), result.json (written atomically; "complete": true once the run has
/// finished), failed.json if it failed, and log.txt. A finished run is never redone.
class RunStore {
 public:
  explicit RunStore(const std::filesystem::path& workdir);

  const std::filesystem::path& workdir() const { return workdir_; }
  std::filesystem::path runDir(const std::string& hash) const;

  /// Registers a point (writes point.json unless it is there) and returns its hash.
  std::string add(const nlohmann::json& pointConfig) const;
  nlohmann::json point(const std::string& hash) const;

  bool isDone(const std::string& hash) const;
  std::optional<nlohmann::json> result(const std::string& hash) const;
  /// The error message of a failed run, if it failed.
  std::optional<std::string> failure(const std::string& hash) const;

  /// A manifest lists the runs of one stage: WORKDIR/manifests/<stage>.json. Returns its path.
  std::filesystem::path writeManifest(const std::string& stage, const std::vector<std::string>& hashes) const;

 private:
  std::filesystem::path workdir_;
};

/// Reads a manifest: its workdir and the run hashes in order. Errors name the file; a run id
/// that is not a content hash, or a stage that is not a plain name, is refused.
struct Manifest {
  std::filesystem::path workdir;
  std::string stage;
  std::vector<std::string> hashes;
};
Manifest readManifest(const std::filesystem::path& file);

}  // namespace repose::cli
