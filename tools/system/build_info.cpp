#include "build_info.h"

#ifndef REPOSE_VERSION
#error "REPOSE_VERSION is set by tools/CMakeLists.txt"
#endif
#ifndef REPOSE_COMMIT
#error "REPOSE_COMMIT is set by tools/CMakeLists.txt"
#endif

namespace repose::cli {

std::string reposeVersion() {
  return REPOSE_VERSION;
}

std::string reposeCommit() {
  return REPOSE_COMMIT;
}

}  // namespace repose::cli
