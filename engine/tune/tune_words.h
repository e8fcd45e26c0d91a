// The tuner's sentences as templates (engine/schema/phrase.h): the English the tuner writes into
// TuneResult (message, switching_note, constraint names) is each template filled with its values
// (fillTemplate), so the GUI can find the template again in a text read back from a report file
// (phraseFromText) and write it in the window's language. tuneTemplates() (tune.h) lists them
// all; ui.language fails when one is not listed for translation. Constants; any thread.
#pragma once

namespace kjosim::tune_words {

// TuneResult::message.
inline constexpr const char* kCannotTune = "Cannot tune: %1.";
inline constexpr const char* kCancelledPassing =
    "Cancelled after %1 candidates, %2 runs; the best set so far (RMS error %3, passing the checks "
    "so far) was not checked over a long session.";
inline constexpr const char* kCancelledFailing =
    "Cancelled after %1 candidates, %2 runs; the best set so far (RMS error %3, not passing every "
    "check) was not checked over a long session.";
inline constexpr const char* kTuned =
    "Tuned: RMS error after start-up %1 -> %2 (target %3), every check passed (%4 candidates, %5 "
    "runs).";
inline constexpr const char* kTargetNotMet =
    "Target not met: the best set that passes every check reaches %1 RMS error after start-up "
    "(target %2; before %3; %4 candidates, %5 runs). Widen the box, raise the budget or the "
    "target.";
inline constexpr const char* kNoSet =
    "No set found that passes every check (%1 candidates, %2 runs); the best found fails: %3; its "
    "RMS error is %4. %5";
inline constexpr const char* kTheLongSession = "the long session";

// The next step after a search without a passing set.
inline constexpr const char* kWidenOrBudget = "Widen the box or raise the budget.";
inline constexpr const char* kMostOften = "Most often (%1 of %2 sets tried) %3: %4.";
inline constexpr const char* kCheckFailed = "the %1 check failed %2";
inline constexpr const char* kLongFailedShort =
    "a set that passed the short checks failed the long session";
inline constexpr const char* kOnNominal = "on the nominal patient";
inline constexpr const char* kOnRobust =
    "on a robust plant (\xC2\xB1mass or friction, or a longer control period)";
inline constexpr const char* kOnVariation = "on a member of the variation set";
inline constexpr const char* kOverLong = "over the long session";
inline constexpr const char* kThenTuneAgain = "%1, then tune again";
inline constexpr const char* kLowerHighBounds = "lower the box's high bounds";
inline constexpr const char* kSetChiFloor =
    "set a \xCF\x87 floor (chi_min, e.g. 0.01 rad/s) or the sat switching function";
inline constexpr const char* kChooseSat =
    "choose the sat switching function (boundary layer phi 0.05 to 0.2 rad/s)";
inline constexpr const char* kWidenPhi =
    "widen the boundary layer phi or lower the box's high bounds";
inline constexpr const char* kSlowerOrLowerBounds =
    "make the exercise slower (more time between its points) or lower the box's high bounds";
inline constexpr const char* kWidenOrSlower =
    "widen the box (higher high bounds) or make the exercise slower";
inline constexpr const char* kLowerOrShorten =
    "lower the box's high bounds or shorten the control period";
inline constexpr const char* kReasonsInChecks =
    "its reasons are in the checks; a slower exercise or a wider box may pass";

// Stages, checks and the runs a constraint names (TuneConstraint::name: "%1: %2 (worst: %3)").
inline constexpr const char* kConstraint = "%1: %2";
inline constexpr const char* kConstraintWorst = "%1: %2 (worst: %3)";
inline constexpr const char* kNominal = "nominal";
inline constexpr const char* kRobust = "robust";
inline constexpr const char* kVariations = "variations";
inline constexpr const char* kLongSession = "long session";
inline constexpr const char* kAbortedRuns = "aborted runs";
inline constexpr const char* kMaxError = "max error after start-up";
inline constexpr const char* kPeakCurrent = "peak current";
inline constexpr const char* kPeakCurrentAfter = "peak current after %1";
inline constexpr const char* kChattering = "chattering after start-up";
inline constexpr const char* kVerdict = "verdict";
inline constexpr const char* kControlPeriod = "%1x control period";
inline constexpr const char* kMassMinus = "mass -%1 %";
inline constexpr const char* kMassPlus = "mass +%1 %";
inline constexpr const char* kFrictionMinus = "friction -%1 %";
inline constexpr const char* kFrictionPlus = "friction +%1 %";
inline constexpr const char* kMember = "member %1";

// TuneResult::switching_note.
inline constexpr const char* kNoLongProtocol =
    "No long-session check: a protocol runs its whole session in every stage.";
inline constexpr const char* kNoLongCannotRun =
    "No long-session check: the exercise cannot run %1 (%2).";
inline constexpr const char* kHolds =
    "The tuned set holds over a %1 session (chattering %2); kept.";
inline constexpr const char* kHoldsWith =
    "The tuned set holds over a %1 session with the %2 switching function (chattering %3); kept.";
inline constexpr const char* kOverSessionSet = "Over a %1 session the set gives %2";
inline constexpr const char* kOverSessionWith =
    "Over a %1 session the %2 switching function gives %3";
inline constexpr const char* kAnAbortedRun = "an aborted run";
inline constexpr const char* kGives = "chattering %1, peak current %2, verdict %3";
inline constexpr const char* kSwitched =
    "%1; switched to %2 with phi = %3, which holds there (chattering %4) and passes every check.";
inline constexpr const char* kFailsNoLayer =
    "%1; no sat or tanh boundary layer tried held there: the set fails the long session.";
inline constexpr const char* kFails = "%1: the set fails the long session.";

// TuneRunFigures::verdict_summary of a protocol run.
inline constexpr const char* kWorstBlock = "worst block %1: %2";

}  // namespace kjosim::tune_words
