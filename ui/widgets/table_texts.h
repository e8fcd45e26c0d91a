// The texts of the engine's fixed tables that the window shows as they are: the device presets'
// and the study presets' names and descriptions (engine/run/device_presets.h,
// engine/study/study_presets.h). The engine has no Qt, so lupdate finds them here, in the
// "kjosim::field" context that fieldText() (labels.h) looks them up in; ui.language walks both
// tables and fails on a text not listed, printing the line to add. Any thread (a constant list).
#pragma once

#include <vector>

namespace kjosim::ui {

/// Every listed text (UTF-8, as the engine spells it).
const std::vector<const char*>& tableTextsForTranslation();

}  // namespace kjosim::ui
