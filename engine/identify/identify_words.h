// The identification's sentences as templates (engine/schema/phrase.h): a refusal and a fit's
// warnings are each template filled with its values (fillTemplate), English byte for byte as
// the CLI prints them, so the GUI finds the template again (phraseFromText) and writes the text
// in the window's language. identifyTemplates() (identify.h) lists them all; ui.language fails
// when one is not listed for translation. Constants; any thread.
#pragma once

namespace kjosim::identify_words {

// IdentifyOutcome::refusal.
inline constexpr const char* kTooFewRows =
    "the recording needs at least 100 rows of time, angle and current";
inline constexpr const char* kNoTorqueConstant =
    "the base profile's torque constant km must be > 0 N m/A";
inline constexpr const char* kNotUniform =
    "the recording is not sampled uniformly: the rows at t = %1 s and %2 s are %3 ms apart, the "
    "others about %4 ms (the filter needs one sample period: resample the recording, or fit a "
    "window without the gap with --from and --to)";
inline constexpr const char* kEmptyWindow =
    "the window %1 to %2 s holds no samples (the recording runs from %3 to %4 s)";
inline constexpr const char* kCutoffTooHigh =
    "the filter's cutoff %1 Hz must be below %2 Hz for a recording sampled every %3 ms";
inline constexpr const char* kTooFewUsed =
    "only %1 of %2 samples are left that the model describes (left out: %3): record a longer "
    "stretch of motion away from the stops, moving faster than %4 deg/s";
inline constexpr const char* kCannotSeparate =
    "the recording cannot separate the four parameters: %1";
inline constexpr const char* kNotPhysical =
    "the fit is not physically possible: %1. Check that the current's sign drives flexion (+ "
    "angle), that the angle is the knee's (0 deg extended) in the unit given, and that the "
    "patient was relaxed";
inline constexpr const char* kInertiaNotPositive =
    "the inertia J came out %1 kg m^2 (it must be > 0)";
inline constexpr const char* kGravityNotPositive =
    "the gravity torque tau_g came out %1 N m (it must be > 0)";
inline constexpr const char* kViscousNegative =
    "the viscous friction B came out %1 N m s/rad (it cannot be negative)";
inline constexpr const char* kSolidNegative =
    "the solid friction A came out %1 N m (it cannot be negative)";
inline constexpr const char* kIllConditioned =
    "the recording cannot separate the four parameters (the regressor's condition number is %1): "
    "record slow and fast motion, both directions, over a wide range (the bundled identification "
    "exercise does)";

// What motion the used samples lack (missingMotion, the %1 of kCannotSeparate).
inline constexpr const char* kOnlyFlexion =
    "it moves only in flexion (the knee bends in %1 % of the samples it moves in): record both "
    "directions, so the solid friction A can be told from gravity and from the motor's effort";
inline constexpr const char* kOnlyExtension =
    "it moves only in extension (the knee straightens in %1 % of the samples it moves in): record "
    "both directions, so the solid friction A can be told from gravity and from the motor's effort";
inline constexpr const char* kNeverFast =
    "it never moves fast (90 % of its motion is slower than %1 deg/s): include fast motion, above "
    "%2 deg/s, so the viscous friction B can be told from the solid friction A";
inline constexpr const char* kNarrowRange =
    "it covers only %1 deg (%2 to %3 deg): move through a wide range, at least 30 deg and better "
    "20 to 100 deg, so gravity tau_g can be told from friction";
inline constexpr const char* kNeverQuick =
    "it never changes speed quickly (90 % of its accelerations are below %1 deg/s^2): include "
    "quick changes of direction, so the inertia J can be measured";

// PlantFit::warnings.
inline constexpr const char* kPoorlyDetermined =
    "%1 is poorly determined: its 95 % interval %2 to %3 %4 is wider than the estimate";
inline constexpr const char* kLowRSquared =
    "the model explains only %1 % of the current's variation (R\xC2\xB2 %2): was the patient "
    "relaxed? spasms, effort or a loose cuff break it";
inline constexpr const char* kBurstOne =
    "the current departs from the model in 1 second of the recording (the worst from t = %1 s, %2 "
    "mA RMS against %3 mA in a typical second): a spasm, the patient's own effort or a bump on the "
    "cuff is a torque the model has no term for; fit a window without it (--from, --to) or record "
    "again with the patient relaxed";
inline constexpr const char* kBursts =
    "the current departs from the model in %1 seconds of the recording (the worst from t = %2 s, "
    "%3 mA RMS against %4 mA in a typical second): a spasm, the patient's own effort or a bump on "
    "the cuff is a torque the model has no term for; fit a window without it (--from, --to) or "
    "record again with the patient relaxed";
inline constexpr const char* kDampingGrows =
    "the damping grows with speed: above %1 deg/s the knee resists %2 N m s/rad more than the "
    "fit's B = %3 N m s/rad. A stretch reflex (spasticity) or the patient resisting fast motion "
    "does this; B then holds it, which is what the controller meets at these speeds but not the "
    "passive knee";
inline constexpr const char* kShortMotion =
    "only %1 s of motion were used: a recording of 40 s or more gives tighter intervals";

// LeftOut's names (leftOutName: the keys of the JSON record, not templates), and with their
// counts the %3 of kTooFewUsed and the dialog's figures ("12 start-up"; a template each: a bare
// "%1 %2" would match any text with a space).
inline constexpr const char* kOutsideWindow = "outside the window";
inline constexpr const char* kStartup = "start-up";
inline constexpr const char* kFilterEdge = "filter edge";
inline constexpr const char* kAtStop = "at a mechanical stop";
inline constexpr const char* kSaturated = "drive saturated";
inline constexpr const char* kTooSlow = "too slow (static friction)";
inline constexpr const char* kOutsideWindowCount = "%1 outside the window";
inline constexpr const char* kStartupCount = "%1 start-up";
inline constexpr const char* kFilterEdgeCount = "%1 filter edge";
inline constexpr const char* kAtStopCount = "%1 at a mechanical stop";
inline constexpr const char* kSaturatedCount = "%1 drive saturated";
inline constexpr const char* kTooSlowCount = "%1 too slow (static friction)";

}  // namespace kjosim::identify_words
