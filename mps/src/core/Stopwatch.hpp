#pragma once
#include <chrono>

namespace overmps {

/// The clock of the named phases (run.json phase_times_s).
using Clock = std::chrono::steady_clock;

/// Wall-clock seconds from t0 to now.
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace overmps
