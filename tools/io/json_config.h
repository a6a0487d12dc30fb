#pragma once

#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose::cli {

/// Reads a JSON file; a missing file, a folder, a syntax error or a number out of range is one
/// line naming the file (and the byte where the text went wrong).
nlohmann::json readJsonFile(const std::filesystem::path& file);

/// Lays `user` over `defaults`: every key of `user` must exist in `defaults` with a value of the
/// same kind (number, string, boolean, array, object); a null default accepts anything, null
/// included, and null is accepted nowhere else. Objects merge recursively, other values replace.
/// An unknown key or a wrong kind is an error naming the key by JSON pointer (e.g.
/// "/seed_seed/static_friction") and `origin` (the file).
nlohmann::json overlayConfig(const nlohmann::json& defaults, const nlohmann::json& user, const std::string& origin);

/// A `key=value` assignment that is malformed, names no key of the defaults or gives a value of
/// the wrong kind. Where the assignments come from decides what it is: a command line's `--set`
/// makes it a usage error, a config file's own list a config error.
struct OverrideError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Applies "key=value" assignments to `config` (key as a JSON pointer "/a/b" or dotted "a.b";
/// value parsed as JSON, else taken as a string), each checked against `defaults` as
/// overlayConfig checks a file. Throws OverrideError.
nlohmann::json applyOverrides(const nlohmann::json& defaults, const nlohmann::json& config,
                              const std::vector<std::string>& assignments);

/// Throws std::runtime_error "FILE: unknown key /a/b (allowed: ...)" for the first key of the
/// object at `where` that is not in `allowed`, and "FILE: /a must be an object" if it is not one.
void requireKnownKeys(const nlohmann::json& object, const nlohmann::json::json_pointer& where,
                      std::initializer_list<const char*> allowed, const std::filesystem::path& file);

}  // namespace repose::cli
