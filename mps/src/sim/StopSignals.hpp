#pragma once

namespace overmps {

/// SIGINT and SIGTERM ask a run to stop at the end of its current step (it then writes a
/// checkpoint and run.json, and overmps exits 128 + the signal: 130, 143). The handler only
/// records the signal; a second signal of the same kind kills the process at once (the
/// default action is restored), which still leaves no truncated file behind.
void installStopSignals();
/// 0, or the signal that asked the run to stop.
int stopSignal();

}  // namespace overmps
