#include "ui/run/run_controls_text.h"

#include <QAction>
#include <QFontMetrics>
#include <QLabel>
#include <QToolBar>

namespace kjosim::ui {

QString shortcutHelpText() {
  // A table, not tab stops: in a proportional font tabs after keys of different widths landed
  // in different columns.
  static const char* const kRows[][2] = {
      {"Space", "start / pause / resume (not while the focus is in a field or on a control)"},
      {"Ctrl+→", "single step (paused; from rest it starts paused at t = 0)"},
      {"Esc, F12", "emergency stop (from anywhere)"},
      {"Ctrl+R", "reset"},
      {"F / W", "follow live / whole run"},
      {"Alt+1…7", "setup tabs"},
      {"Ctrl+1 / Ctrl+2", "clinical view / engineering view"},
      {"F1", "getting started (the built-in guide)"},
      {"Shift+F1", "what is this? (then click a panel)"},
      {"Ctrl+O / Ctrl+S", "open / save session"},
      {"Ctrl+Shift+S", "save session as"},
      {"Ctrl+Z / Ctrl+Shift+Z", "undo / redo a setup edit"},
      {"Ctrl+E", "export the run as CSV"},
      {"Ctrl+Shift+E", "export the clinic report (PDF)"},
      {"Enter", "apply an edited gain to the running session"},
  };
  QString html = "<table cellspacing=\"0\" cellpadding=\"3\">";
  for (const auto& row : kRows) {
    html += "<tr><td style=\"white-space:nowrap\"><b>" + QString::fromUtf8(row[0]).toHtmlEscaped() +
            "</b></td><td>" + QString::fromUtf8(row[1]).toHtmlEscaped() + "</td></tr>";
  }
  return html + "</table>";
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
