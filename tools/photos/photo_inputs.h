#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace repose::cli {

/// One photo to measure, or an input that already failed (`error` set).
struct PhotoInput {
  std::filesystem::path path;
  std::string error;
};

/// The photos named on the command line: a file stays as given (even if it does not exist or is
/// no image: reading it reports that); a directory gives its image files (by extension, not
/// recursive), sorted by name; a directory without any, or that cannot be listed, is one failed
/// input naming it.
std::vector<PhotoInput> expandPhotoInputs(const std::vector<std::string>& inputs);

}  // namespace repose::cli
