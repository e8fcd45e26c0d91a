// The engine's template lists a text of a run can be made of, in one list for engineText()
// (ui/widgets/phrase_text.h): the verdict's, the suggestions', the protocol places', the abort
// reasons', the Ts bound's note and the protocol's rules. Any thread (a constant list).
#pragma once

#include <QString>
#include <string>
#include <string_view>
#include <vector>

namespace kjosim::ui {

/// Every template of the lists above, each list in its engine order.
const std::vector<std::string_view>& runTemplates();
/// engineText(english, runTemplates()): a run's text in the language installed (UI thread).
QString runText(const std::string& english);

}  // namespace kjosim::ui
