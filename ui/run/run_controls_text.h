// Words and fixed sizes of the run controls, shared by the window's tool bar, status bar and
// Help menu so that they always name the same keys. UI thread only.
#pragma once

#include <QString>
#include <QStringList>

class QAction;
class QLabel;
class QToolBar;

namespace kjosim::ui {

/// The Help > Keyboard shortcuts text.
QString shortcutHelpText();
/// The status bar while paused at t_s.
QString pausedStatusText(double t_s);
/// Fixed widths: the Pause/Resume button fits the longer of `pause_words` while it shows text
/// (icon-only, it is as wide as its icon), the state chip the longest of `chip_words`, so
/// neither shifts the tool bar when its text changes. Keeps to it when the bar's button style
/// changes.
void fixRunToolBarWidths(QToolBar* bar, QAction* pause_resume, const QStringList& pause_words,
                         QLabel* state_chip, const QStringList& chip_words);

}  // namespace kjosim::ui
