#pragma once

#include "repose/dem/atomic_file.h"

namespace repose::cli {

/// Every file the tools write goes through libdem's one atomic writer (repose/dem/atomic_file.h):
/// a temporary per process and write, a rename, parent directories created, and errors that name
/// the file and the reason.
using dem::writeFileAtomically;

}  // namespace repose::cli
