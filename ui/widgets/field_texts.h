// The engine's texts the forms show (every field's and section's help in visitFields, the
// table of laws' field and choice labels), listed for translation: the engine has no Qt, so
// lupdate finds them here, in the "kjosim::field" context that fieldText() (labels.h) looks
// them up in. ui.language fails when a text of the schema or the law table is not listed, and
// prints the line to add. Any thread (a constant list).
#pragma once

#include <vector>

namespace kjosim::ui {

/// Every listed text (UTF-8, as the engine spells it).
const std::vector<const char*>& fieldTextsForTranslation();

}  // namespace kjosim::ui
