// The engine's phrases (engine/schema/phrase.h: verdict reasons and summaries, suggestions,
// protocol places, abort reasons) in the window's language: each template is looked up in the
// "kjosim::verdict" context, numbers keep the engine's digits and decimals in the locale's
// symbols ("2,410 s" in German), a count takes its plural form (%n), a nested phrase is
// translated on its own. In English the text is the engine's english() byte for byte.
// phrase_texts.cpp lists every template for lupdate; ui.language fails when the engine can make
// one that is not listed.
//
// UI thread (it reads the installed translator and QLocale's default).
#pragma once

#include <QString>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/verdict.h"
#include "engine/schema/phrase.h"

namespace kjosim::ui {

/// The context every template is translated in.
inline constexpr const char* kPhraseContext = "kjosim::verdict";

/// The phrase in the language installed (installLanguage). An empty phrase (a text read back
/// from a file, a hand-made reason) gives `english` as it is.
QString localText(const Phrase& phrase, const std::string& english);
/// One argument in the language installed: a number in the locale's symbols, a count in its
/// plural form, a nested phrase translated, a text as it is.
QString localArg(const PhraseArg& arg);

/// A text the engine wrote from its templates but keeps as a string (the tuner's message, its
/// switching note and constraint names, the Ts bound's note, a protocol's rules, all also read
/// back from files) in the language installed: its phrase found again (phraseFromText over
/// `templates`, the engine lists the text can be made of: runTemplates() in ui/setup,
/// allEngineTemplates() in ui/tune) and written as localText() writes it; the text as it is when
/// no template matches.
QString engineText(const std::string& english, const std::vector<std::string_view>& templates);

/// A verdict level's words (kVerdictWords: "Caution") in the language installed.
QString localVerdictWords(VerdictLevel level);

/// Every template listed for translation (UTF-8, as the engine spells it); the counts' templates
/// ("%n times") among them.
const std::vector<const char*>& phraseTemplatesForTranslation();

}  // namespace kjosim::ui
