#pragma once

#include <string>

// The machine a command runs on, for reports.
namespace repose::cli {

struct MachineInfo {
  unsigned logicalCpus = 0;  ///< online logical CPUs (0 when unknown)
  unsigned usableCpus = 0;   ///< of them, those this process may run on (its affinity mask)
  std::string cpuModel;      ///< /proc/cpuinfo's "model name", "unknown" where it has none
};

MachineInfo thisMachine();

/// The CPU model named by the text of a /proc/cpuinfo: its first "model name" (x86) or "Model"
/// (ARM) line's value, "unknown" when there is none.
std::string cpuModelOf(const std::string& cpuinfo);

}  // namespace repose::cli
