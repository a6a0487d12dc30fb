#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

// A whole file's bytes, or "" when it cannot be read.
inline std::string readWhole(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
