#pragma once

namespace overmps {

/// Bytes of memory this process may use: the machine's physical memory, or the cgroup's
/// memory limit (v2 memory.max, v1 memory.limit_in_bytes) when that is lower.
double machineMemoryBytes();

}  // namespace overmps
