// Every template of the engine's lists (runTemplates() and the tuner's, engine/tune/tune_words.h)
// for engineText() (ui/widgets/phrase_text.h): the tuner's words nest the verdict's and the abort
// reasons'. Any thread (a constant list).
#pragma once

#include <QString>
#include <string>
#include <string_view>
#include <vector>

namespace kjosim::ui {

const std::vector<std::string_view>& allEngineTemplates();
/// engineText(english, allEngineTemplates()): the tuner's words in the language installed (UI
/// thread).
QString tuneText(const std::string& english);

}  // namespace kjosim::ui
