// The names a screen reader says for the window's controls that show no text of their own and
// have no label (a spin box beside its unit, a slider, a list, a drop-down: on Linux a drop-down
// without a buddy label is announced by its current value alone): one table, by object name, so the
// accessibility test's walk (tests/ui/accessibility_test.cpp) and this list are the whole story.
// Controls with text (buttons, check boxes) or a buddy label are named by Qt from those.
//
// UI thread only.
#pragma once

class QWidget;

namespace kjosim::ui {

/// Sets the accessible name and description of every control under `root` that the table
/// names (by objectName) and that has no accessible name yet.
void nameUnlabelledControls(QWidget* root);

}  // namespace kjosim::ui
