#include "machine.h"

#include <sched.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <sstream>

namespace repose::cli {

std::string cpuModelOf(const std::string& cpuinfo) {
  std::istringstream lines(cpuinfo);
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    if (key != "model name" && key != "Model") continue;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    if (start != std::string::npos) return line.substr(start);
  }
  return "unknown";
}

MachineInfo thisMachine() {
  MachineInfo m;
  const long online = ::sysconf(_SC_NPROCESSORS_ONLN);
  m.logicalCpus = online > 0 ? static_cast<unsigned>(online) : 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  m.usableCpus = ::sched_getaffinity(0, sizeof set, &set) == 0 ? static_cast<unsigned>(CPU_COUNT(&set)) : 0;
  std::ifstream in("/proc/cpuinfo");
  m.cpuModel = cpuModelOf(std::string(std::istreambuf_iterator<char>(in), {}));
  return m;
}

}  // namespace repose::cli
