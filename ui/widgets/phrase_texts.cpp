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
  };
  return texts;
}

}  // namespace kjosim::ui
