// The tuner's judgement of one run: the run's figures held to the profile's limits, pass or
// fail, the headroom, the graded violation the search minimises, and the checks a run broke.
// Internal to kjosim_engine, declared here so that tests/engine/tune_test.cpp can hold it on
// hand-built figures. Pure functions: any thread.
#pragma once

#include <string>
#include <vector>

#include "engine/tune/tune.h"

namespace kjosim::tune_detail {

/// The limits a run is held to (the profile's clinical limits).
struct Limits {
  double max_error_deg, max_current_A, max_chattering_A_per_s;
};

/// The profile's limits: max error, max_current_percent of i_max, chattering.
Limits limitsOf(const Scenario& scenario);

/// Relative violation of the run's limits (0 when all hold), and whether each holds with
/// `margin` headroom.
struct Judgement {
  bool pass = false;         // ran, not aborted, every limit held and the verdict OK
  bool with_margin = false;  // passes, each figure at most (1 - margin) x its limit
  double violation = 0.0;    // sum over the limits of how far each is broken, plus the verdict's
};

/// One run judged: max error, peak current and chattering against `limits`, and the verdict.
Judgement judge(const TuneRunFigures& figures, const Limits& limits, double margin);

/// Adds to `out` the checks the run breaks, in TuneFailureCount's words, each once; "verdict"
/// only when no limit broke (a broken limit makes the verdict not OK too: the limit is the cause
/// to name).
void addBrokenChecks(const TuneRunFigures& figures, const Limits& limits,
                     std::vector<std::string>& out);

}  // namespace kjosim::tune_detail
