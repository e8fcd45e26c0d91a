// The per-block table `kjosim-cli run --protocol` prints on stderr after the run (one line a
// block: its span on the session clock, the verdict, the RMS and max error, the peak current),
// and the session's line under it. Main thread.
#pragma once

#include <string>
#include <vector>

#include "engine/run/metrics.h"

namespace kjosim::cli {

/// The table's lines (without newlines; names and reasons as the files gave them, to be printed
/// through printableText); none for a run without blocks.
std::vector<std::string> blockTable(const RunMetrics& metrics);

}  // namespace kjosim::cli
