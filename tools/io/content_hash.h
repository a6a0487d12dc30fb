#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace repose::cli {

/// Stable 64-bit FNV-1a hash of a JSON value's canonical text (keys sorted), as 16 hex digits:
/// the same simulation settings always map to the same run folder.
std::string contentHash(const nlohmann::json& value);

/// True for what contentHash returns: 16 lower-case hex digits.
bool isContentHash(const std::string& text);

}  // namespace repose::cli
