// Plain words for the engine's problem messages (issue 8 item 9). The engine, the files and the
// CLI name a field by its key ("profile.patient.body_mass_kg: must be >= 10 and <= 250 kg
// (got 5)"), which a rehabilitation engineer can grep for; the window shows the field's label
// and the rule as a sentence ("Body mass must be between 10 and 250 kg (got 5 kg)"). This is the
// one place that maps the key form to words: when problems become structs (kind, key, limits,
// value), only these two functions change.
//
// Pure functions; any thread (rangeInWords reads the default QLocale: the UI thread sets it).
#pragma once

#include <QString>

#include "engine/schema/schema.h"

namespace kjosim::ui {

/// "section.path: rule" -> "<field label> <rule in words>". Messages that do not have the key
/// form are returned with degree units prettified (prettyMessage).
QString problemInWords(const QString& problem);
/// The rule alone: "must be >= 10 and <= 250 kg (got 5)" -> "must be between 10 and 250 kg
/// (got 5 kg)"; "must be > 0 s (got 0)" -> "must be more than 0 s (got 0 s)"; a rule the engine
/// filled from a template ("at most 12 blocks (got 13)") in the language installed
/// (engineText).
QString ruleInWords(const QString& rule);
/// A field's allowed range in words and the locale's digits: "10 to 250 kg" ("10 bis 250 kg"),
/// "more than 0 and at most 10 rad/s". What a field's tooltip says after "Allowed:".
QString rangeInWords(const NumberSpec& spec);

}  // namespace kjosim::ui
