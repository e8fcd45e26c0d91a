// Words and fixed sizes of the run controls, shared by the window's tool bar, status bar and
// Help menu so that they always name the same keys. UI thread only.
#pragma once

#include <QString>

class QAction;
class QLabel;
class QToolBar;

namespace kjosim::ui {

/// The Help > Keyboard shortcuts text.
QString shortcutHelpText();
/// The status bar while paused at t_s.
QString pausedStatusText(double t_s);
/// Fixed widths: the Pause/Resume button fits "Resume", the state chip its longest words, so
/// neither shifts the tool bar when its text changes.
void fixRunToolBarWidths(QToolBar* bar, QAction* pause_resume, QLabel* state_chip);

}  // namespace kjosim::ui
