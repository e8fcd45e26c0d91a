#include "kjosim/ui/run_controls_text.h"

#include <QAction>
#include <QFontMetrics>
#include <QLabel>
#include <QToolBar>

namespace kjosim::ui {

QString shortcutHelpText() {
  return QString::fromUtf8(
      "Space\tstart / pause / resume (not while the focus is in a field or on a control)\n"
      "Ctrl+→\tsingle step (paused; from rest it starts paused at t = 0)\n"
      "Esc, F12\temergency stop (from anywhere)\nCtrl+R\treset\n"
      "F / W\tfollow live / whole run\nAlt+1…4\tsetup tabs\n"
      "Ctrl+O / Ctrl+S\topen / save session\nCtrl+Shift+S\tsave session as\n"
      "Ctrl+Z / Ctrl+Shift+Z\tundo / redo a setup edit\nCtrl+E\texport the run as CSV\n"
      "Ctrl+Shift+E\texport the clinic report (PDF)\n"
      "Enter\tapply an edited gain to the running session");
}

QString pausedStatusText(double t_s) {
  return QString::fromUtf8(
             "Paused at t = %1 s. Resume (Space) continues, Step (Ctrl+→) computes one control "
             "step, Esc stops.")
      .arg(t_s, 0, 'f', 3);
}

void fixRunToolBarWidths(QToolBar* bar, QAction* pause_resume, QLabel* state_chip) {
  state_chip->setAlignment(Qt::AlignCenter);
  state_chip->ensurePolished();
  state_chip->setFixedWidth(state_chip->fontMetrics().horizontalAdvance("Running 0.5×  ") + 24);
  if (QWidget* button = bar->widgetForAction(pause_resume)) {
    button->ensurePolished();
    const QFontMetrics fm = button->fontMetrics();
    const QString text = pause_resume->text();
    button->setFixedWidth(button->sizeHint().width() - fm.horizontalAdvance(text) +
                          std::max(fm.horizontalAdvance("Pause"), fm.horizontalAdvance("Resume")));
  }
}

}  // namespace kjosim::ui
