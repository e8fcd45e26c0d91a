#include "ui/widgets/table_texts.h"

#include <QtGlobal>

namespace kjosim::ui {

const std::vector<const char*>& tableTextsForTranslation() {
  static const std::vector<const char*> texts = {
      // Device presets.
      QT_TRANSLATE_NOOP("kjosim::field", "Ideal (the paper)"),
      QT_TRANSLATE_NOOP("kjosim::field",
                        "exact sensing, an instant drive, the paper's start and pseudo-sign: the "
                        "loop of the paper's simulations"),
      QT_TRANSLATE_NOOP("kjosim::field", "Typical device"),
      QT_TRANSLATE_NOOP("kjosim::field",
                        "a typical powered knee orthosis: joint encoder, measurement noise, "
                        "filtered velocity, one period of computation delay, the current loop's "
                        "lag, a start-up approach, a floor on chi(t) and no adaptation while the "
                        "drive clips"),
      // Study presets.
      QT_TRANSLATE_NOOP("kjosim::field", "Typical uncertainty of a table-based profile"),
      QT_TRANSLATE_NOOP("kjosim::field",
                        "Body-segment values as estimated from Winter's tables (body mass ±15 %, "
                        "height ±5 %), joint and orthosis friction ±30 %, orthosis inertia ±10 %, "
                        "torque constant ±5 %."),
      QT_TRANSLATE_NOOP("kjosim::field", "Day-to-day friction and spasticity"),
      QT_TRANSLATE_NOOP("kjosim::field",
                        "The same body on another day: joint and orthosis friction ±30 %, spastic "
                        "resistance ±30 % and its threshold ±20 %, tremor, steady and spasm torque "
                        "±30 %, and other spasm onsets (when the patient has random spasms)."),
      QT_TRANSLATE_NOOP("kjosim::field", "Identified uncertainty (from the device recording)"),
      QT_TRANSLATE_NOOP("kjosim::field",
                        "The plant values fitted to this patient's recording: inertia, viscous "
                        "and solid friction and gravity torque, each within its identified 95 % "
                        "interval (normal, the interval as ±1.96 σ)."),
      QT_TRANSLATE_NOOP("kjosim::field", "Custom"),
      QT_TRANSLATE_NOOP("kjosim::field", "The fields you tick, each by its own ± %."),
  };
  return texts;
}

}  // namespace kjosim::ui
