#pragma once

#include <string>
#include <string_view>

namespace repose::cli {

/// Standard base64 (RFC 4648, with padding), for images embedded in a self-contained HTML page.
std::string base64Encode(std::string_view bytes);

}  // namespace repose::cli
