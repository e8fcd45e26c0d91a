#include <QtGlobal>

#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

const std::vector<const char*>& phraseTemplatesForTranslation() {
  static const std::vector<const char*> texts = {
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 over the whole run after start-up"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 over the whole run after the approach"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "%1: max |error| %2 (limit %3), peak current %4 (limit %5), %6 at the "
                        "current limit, chattering %7 (limit %8); %9."),
      QT_TRANSLATE_N_NOOP("kjosim::verdict", "%n times"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "A slower movement needs less torque to accelerate the leg, so the motor works further "
          "from its limit and the knee follows the reference more closely."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "After start-up (from %1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "After the approach (from %1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Approach (first %1): judged from %2 on."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Current chattering %1 %2, above the %3 limit (first above it in the "
                        "second from %4; worst %5 in the second from %6)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Current chattering burst %1: %2 in the second from %3, above the %4 limit "
                        "(first in the second from %5; %6)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Emergency stop at %1: the motor current was cut to 0 A"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "Emergency stop at %1: the motor current was cut to 0 A before the run's end"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Ended within the approach (%1): not judged."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Ended within the start-up (%1): not judged."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Keep %1 below %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Keep a minimum boundary layer: χ floor %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Knee against the %1 at %2 (%3, %4 at a stop in all)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Knee against the %1 at %2 (%3, %4 at a stop in all, %5 allowed)"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "Motor current above %1 of its %2 limit (%3) %4, first at %5: up to %6 at %7"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Motor current at its %1 limit for %2 %3 (first at %4, %5)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Motor current at its %1 limit for %2 %3 (first at %4, %5; %6 allowed)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Reduce the range to %1–%2"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Run aborted at %1: %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Run for %1, past the %2 start-up"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Slow %1 to %2 of its speed"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Slow the exercise to %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "So far, after start-up (from %1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "So far, after the approach (from %1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Start-up (first %1): judged from %2 on."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The gains were not chosen for this patient's leg: the tuner searches "
                        "gains that pass the verdict (the Tune page, or kjosim-cli tune)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The knee reached a mechanical stop: a range that ends well inside the "
                        "stops (0° and 120°) leaves room for the overshoot of a fast reversal."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The pseudo-sign's boundary layer χ(t) shrinks as the run goes on until "
                        "the current switches like a sign: a floor keeps it smooth in long "
                        "sessions (the patient feels the switching as a buzz)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The run ended at %1, within the %2 approach: the tracking was not judged"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The run ended at %1, within the %2 start-up: the tracking was not judged"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The verdict judges the tracking only after the start-up: a run that ends "
                        "inside it says nothing about the exercise."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Tracking error above the %1 limit %2, first at %3: up to %4 at %5 (%6 "
                        "above the limit in all)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Tune the gains for this patient"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Use a smoother switching function (tanh)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "after start-up (%1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "after the approach (%1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "after the end, t = %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "approach, t = %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "block %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "block %1 (%2)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "block %1 (%2), end of set %3, t = %4"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "block %1 (%2), move into set %3, t = %4"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "block %1 (%2), rest after set %3, t = %4"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "block %1 (%2), set %3, rep %4, t = %5"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "flexion stop (120°)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "full-extension stop (0°)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "no stop contact"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "OK"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Caution"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Not OK"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "stop contact %1"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "tanh(s/φ) changes the current gradually near the sliding surface instead of flipping "
          "it, which removes most of the chattering at a small cost in accuracy."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the simulation diverged (%1 = %2, beyond +-%3)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the simulation diverged (%1 = %2, not a finite number)"),
      // The identification's refusals, warnings and left-out names (engine/identify).
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the recording needs at least 100 rows of time, angle and current"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the base profile's torque constant km must be > 0 N m/A"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "the recording is not sampled uniformly: the rows at t = %1 s and %2 s are %3 ms apart, "
          "the others about %4 ms (the filter needs one sample period: resample the recording, or "
          "fit a window without the gap with --from and --to)"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "the window %1 to %2 s holds no samples (the recording runs from %3 to %4 s)"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "the filter's cutoff %1 Hz must be below %2 Hz for a recording sampled every %3 ms"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "only %1 of %2 samples are left that the model describes (left out: %3): record a longer "
          "stretch of motion away from the stops, moving faster than %4 deg/s"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the recording cannot separate the four parameters: %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the fit is not physically possible: %1. Check that the current's sign "
                        "drives flexion (+ angle), that the angle is the knee's (0 deg extended) "
                        "in the unit given, and that the patient was relaxed"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the inertia J came out %1 kg m^2 (it must be > 0)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the gravity torque tau_g came out %1 N m (it must be > 0)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the viscous friction B came out %1 N m s/rad (it cannot be negative)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the solid friction A came out %1 N m (it cannot be negative)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the recording cannot separate the four parameters (the regressor's "
                        "condition number is %1): record slow and fast motion, both directions, "
                        "over a wide range (the bundled identification exercise does)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "it moves only in flexion (the knee bends in %1 % of the samples it moves "
                        "in): record both directions, so the solid friction A can be told from "
                        "gravity and from the motor's effort"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "it moves only in extension (the knee straightens in %1 % of the samples "
                        "it moves in): record both directions, so the solid friction A can be told "
                        "from gravity and from the motor's effort"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "it never moves fast (90 % of its motion is slower than %1 deg/s): include fast motion, "
          "above %2 deg/s, so the viscous friction B can be told from the solid friction A"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "it covers only %1 deg (%2 to %3 deg): move through a wide range, at least 30 deg and "
          "better 20 to 100 deg, so gravity tau_g can be told from friction"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "it never changes speed quickly (90 % of its accelerations are below %1 deg/s^2): "
          "include quick changes of direction, so the inertia J can be measured"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "%1 is poorly determined: its 95 % interval %2 to %3 %4 is wider than the estimate"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the model explains only %1 % of the current's variation (R² %2): was the "
                        "patient relaxed? spasms, effort or a loose cuff break it"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "the current departs from the model in 1 second of the recording (the worst from t = %1 "
          "s, %2 mA RMS against %3 mA in a typical second): a spasm, the patient's own effort or a "
          "bump on the cuff is a torque the model has no term for; fit a window without it "
          "(--from, --to) or record again with the patient relaxed"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "the current departs from the model in %1 seconds of the recording (the worst from t = "
          "%2 s, %3 mA RMS against %4 mA in a typical second): a spasm, the patient's own effort "
          "or a bump on the cuff is a torque the model has no term for; fit a window without it "
          "(--from, --to) or record again with the patient relaxed"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the damping grows with speed: above %1 deg/s the knee resists %2 N m "
                        "s/rad more than the fit's B = %3 N m s/rad. A stretch reflex (spasticity) "
                        "or the patient resisting fast motion does this; B then holds it, which is "
                        "what the controller meets at these speeds but not the passive knee"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "only %1 s of motion were used: a recording of 40 s or more gives tighter intervals"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 outside the window"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 start-up"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 filter edge"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 at a mechanical stop"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 drive saturated"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 too slow (static friction)"),
      // Why a rehearsal leaves a variation out (engine/study/study_words.h).
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the base profile derives %1 (no value of its own): give a range, or a "
                        "value in the profile"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the nominal value of %1 is 0: a percentage of it is 0; give a range"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 would span %2 to %3, but it %4 (got %5)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "acts only when the patient's own torque is \"%1\" (this profile: \"%2\")"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "needs the base profile's human_torque.mode \"spasm\" (got \"%1\")"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the base profile lists its spasm onsets (human_torque.spasm_onsets_s): "
                        "seeds only vary random onsets"),
      // The Compare tab's two claim checks (engine/paper/paper_claims.cpp).
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1 %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6, ITSMC lower)."),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "%1: %2 on these runs (RMS error %3 vs %4 rad, %5 vs %6, equal within 1 %)."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1: %2 on these runs (chattering index %3 vs %4 A/s)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "%1: %2 on these runs (chattering index %3 vs %4 A/s). It holds only when "
                        "the session is short: χ(t) = 1/(1 + tⁿ) → 0 turns the pseudo-sign into "
                        "sign(s)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "A fractional-order surface chatters less than the integer-order one"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "FFOASMC tracks better than ITSMC"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The pseudo-sign s/(|s| + χ(t)) chatters less than sign(s)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "does not hold"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "holds"),
      // The tuner's words, the Ts bound's note, Fault::message() (engineText).
      QT_TRANSLATE_NOOP("kjosim::verdict", "Cannot tune: %1."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Cancelled after %1 candidates, %2 runs; the best set so far (RMS error "
                        "%3, passing the checks so far) was not checked over a long session."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Cancelled after %1 candidates, %2 runs; the best set so far (RMS error "
                        "%3, not passing every check) was not checked over a long session."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Tuned: RMS error after start-up %1 -> %2 (target %3), every check passed "
                        "(%4 candidates, %5 runs)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Target not met: the best set that passes every check reaches %1 RMS error "
                        "after start-up (target %2; before %3; %4 candidates, %5 runs). Widen the "
                        "box, raise the budget or the target."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "No set found that passes every check (%1 candidates, %2 runs); the best "
                        "found fails: %3; its RMS error is %4. %5"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the long session"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Widen the box or raise the budget."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Most often (%1 of %2 sets tried) %3: %4."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the %1 check failed %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "a set that passed the short checks failed the long session"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "on the nominal patient"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "on a robust plant (±mass or friction, or a longer control period)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "on a member of the variation set"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "over the long session"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1, then tune again"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "lower the box's high bounds"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "set a χ floor (chi_min, e.g. 0.01 rad/s) or the sat switching function"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "choose the sat switching function (boundary layer phi 0.05 to 0.2 rad/s)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "widen the boundary layer phi or lower the box's high bounds"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "make the exercise slower (more time between its points) or lower the box's high bounds"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "widen the box (higher high bounds) or make the exercise slower"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "lower the box's high bounds or shorten the control period"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "its reasons are in the checks; a slower exercise or a wider box may pass"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1: %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1: %2 (worst: %3)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "nominal"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "robust"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "variations"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "long session"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "aborted runs"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "max error after start-up"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "peak current"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "peak current after %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "chattering after start-up"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "verdict"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1x control period"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "mass -%1 %"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "mass +%1 %"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "friction -%1 %"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "friction +%1 %"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "member %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "No long-session check: a protocol runs its whole session in every stage."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "No long-session check: the exercise cannot run %1 (%2)."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The tuned set holds over a %1 session (chattering %2); kept."),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "The tuned set holds over a %1 session with the %2 switching function "
                        "(chattering %3); kept."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Over a %1 session the set gives %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "Over a %1 session the %2 switching function gives %3"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "an aborted run"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "chattering %1, peak current %2, verdict %3"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "%1; switched to %2 with phi = %3, which holds there (chattering %4) and "
                        "passes every check."),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "%1; no sat or tanh boundary layer tried held there: the set fails the long session."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "%1: the set fails the long session."),
      QT_TRANSLATE_NOOP("kjosim::verdict", "worst block %1: %2"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "run aborted at t = %1 s: %2 = %3 is beyond the divergence limit of +-%4"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "run aborted at t = %1 s: %2 = %3 is not a finite number"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "n/a: %1"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the first control step already fails"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the first control step already fails (%1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the run starts on the sliding surface (|s| = %1 rad/s at t = %2 s, within "
                        "the reaching tolerance of %3 rad/s); Lemma 1 then promises only \"reached "
                        "at once\", not that the surface is held: see the measured reaching time"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the scenario cannot run (%1)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "paper Lemma 1 (Eq. 37) from s = %1 rad/s at t = %2 s"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "paper Lemma 1 (Eq. 37) from s = %1 rad/s at t = %2 s%3"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "%1; it holds for a matched model (Mbar = M); here Mbar = %2 and M = %3, "
                        "so the measured reaching time may exceed it"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Lemma 1 holds for the sliding-mode laws; PD + gravity comp. has no "
                        "reaching law (its s = e' + (Kp/Kd) e is a filtered tracking error)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "Lemma 1 holds for the paper's reaching law; STA's finite-time reaching "
                        "has its own bound (not computed)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        ", the surface after the first control step (k I^(1-beta)[g] has already "
                        "risen to nearly k g(0) there; s(0) would understate it)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "n/a (a part of a protocol run)"),
      // The protocol's rules (ruleInWords).
      QT_TRANSLATE_NOOP("kjosim::verdict", "a protocol needs at least one block"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "at most %1 blocks"),
      QT_TRANSLATE_NOOP(
          "kjosim::verdict",
          "a range progression needs an exercise that moves (this one stays at %1 deg)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "must be above the exercise's lowest angle (%1 deg)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "has no length (a cycle of 0 s)"),
      QT_TRANSLATE_NOOP("kjosim::verdict",
                        "the session would last more than %1 h (without its moves)"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "the session lasts more than %1 h"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "a protocol run has the protocol's length"),
      QT_TRANSLATE_NOOP("kjosim::verdict", "must be the approach plus the protocol, %1"),
  };
  return texts;
}

}  // namespace kjosim::ui
