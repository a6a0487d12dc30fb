#include "content_hash.h"

#include <cstdint>
#include <cstdio>

namespace repose::cli {

std::string contentHash(const nlohmann::json& value) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : value.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

bool isContentHash(const std::string& text) {
  return text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

}  // namespace repose::cli
