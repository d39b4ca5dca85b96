#include "core/MachineMemory.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>

namespace overmps {
namespace {

/// The number in `file`, or 0 when it is missing or not a number ("max": no limit).
double limitIn(const char* file) {
  std::ifstream in(file);
  std::string s;
  if (!(in >> s) || s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::stod(s);
}

}  // namespace

double machineMemoryBytes() {
  double bytes = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
  for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"})
    if (const double l = limitIn(f); l > 0) bytes = std::min(bytes, l);
  return bytes;
}

}  // namespace overmps
