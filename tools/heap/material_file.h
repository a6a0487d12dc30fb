#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

// A heap config's /material_file: the file `repose material` writes (docs/MATERIAL.md,
// "repose-material/1") read as heap-config keys (docs/CONFIG.md "material_file").
namespace repose::cli {

/// The heap-config keys a material file sets, as a partial heap config: density, shear modulus
/// and Poisson ratio of the seed, restitution and static friction per pair, the volume
/// distribution's mean and SD, the seed's size. Throws std::runtime_error naming the file and the
/// key (a missing file, another format, a key that file format does not have, a value that is not
/// a number).
nlohmann::json heapKeysOfMaterialFile(const std::filesystem::path& file);

/// `user` (a heap config as written) with the keys of the material file its /material_file names
/// (relative to `baseDir`) filled in where `user` does not set them itself, and /material_file
/// removed: the result needs no file to be read again (a calibration's runs copy it). `origin`
/// names the config in errors. Without /material_file (or with null) `user` is returned as it is.
nlohmann::json withMaterialFile(const nlohmann::json& user, const std::string& origin,
                                const std::filesystem::path& baseDir);

}  // namespace repose::cli
