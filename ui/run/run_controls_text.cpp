#include "ui/run/run_controls_text.h"

#include <QAction>
#include <QCoreApplication>
#include <QFontMetrics>
#include <QLabel>
#include <QToolBar>
#include <algorithm>

namespace kjosim::ui {

QString shortcutHelpText() {
  // A table, not tab stops: in a proportional font tabs after keys of different widths landed
  // in different columns.
  // The keys as the keyboard's caps say them (German "Leertaste", "Strg"), both columns in
  // the language installed.
  static const char* const kRows[][2] = {
      {QT_TRANSLATE_NOOP("RunControlsText", "Space"),
       QT_TRANSLATE_NOOP(
           "RunControlsText",
           "start / pause / resume (not while the focus is in a field or on a control)")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+→"),
       QT_TRANSLATE_NOOP("RunControlsText",
                         "single step (paused; from rest it starts paused at t = 0)")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Esc, F12"),
       QT_TRANSLATE_NOOP("RunControlsText", "emergency stop (from anywhere)")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+R"),
       QT_TRANSLATE_NOOP("RunControlsText", "reset")},
      {"F / W", QT_TRANSLATE_NOOP("RunControlsText", "follow live / whole run")},
      {"Alt+1…7", QT_TRANSLATE_NOOP("RunControlsText", "setup tabs")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+1 / Ctrl+2"),
       QT_TRANSLATE_NOOP("RunControlsText", "clinical view / engineering view")},
      {"F1", QT_TRANSLATE_NOOP("RunControlsText", "getting started (the built-in guide)")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Shift+F1"),
       QT_TRANSLATE_NOOP("RunControlsText", "what is this? (then click a panel)")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+O / Ctrl+S"),
       QT_TRANSLATE_NOOP("RunControlsText", "open / save session")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+Shift+S"),
       QT_TRANSLATE_NOOP("RunControlsText", "save session as")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+Z / Ctrl+Shift+Z"),
       QT_TRANSLATE_NOOP("RunControlsText", "undo / redo a setup edit")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+E"),
       QT_TRANSLATE_NOOP("RunControlsText", "export the run as CSV")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Ctrl+Shift+E"),
       QT_TRANSLATE_NOOP("RunControlsText", "export the clinic report (PDF)")},
      {QT_TRANSLATE_NOOP("RunControlsText", "Enter"),
       QT_TRANSLATE_NOOP("RunControlsText", "apply an edited gain to the running session")},
  };
  auto words = [](const char* text) {
    return QCoreApplication::translate("RunControlsText", text).toHtmlEscaped();
  };
  QString html = "<table cellspacing=\"0\" cellpadding=\"3\">";
  for (const auto& row : kRows) {
    html += "<tr><td style=\"white-space:nowrap\"><b>" + words(row[0]) + "</b></td><td>" +
            words(row[1]) + "</td></tr>";
  }
  return html + "</table>";
}

QString pausedStatusText(double t_s) {
  return QCoreApplication::translate("RunControlsText",
                                     "Paused at t = %L1 s. Resume (Space) continues, Step (Ctrl+→) "
                                     "computes one control step, Esc stops.")
      .arg(t_s, 0, 'f', 3);
}

void fixRunToolBarWidths(QToolBar* bar, QAction* pause_resume, const QStringList& pause_words,
                         QLabel* state_chip, const QStringList& chip_words) {
  state_chip->setAlignment(Qt::AlignCenter);
  state_chip->ensurePolished();
  int chip_w = 0;
  for (const QString& w : chip_words)
    chip_w = std::max(chip_w, state_chip->fontMetrics().horizontalAdvance(w));
  state_chip->setFixedWidth(chip_w + 24);
  QWidget* button = bar->widgetForAction(pause_resume);
  if (!button) return;
  auto fit = [button, pause_resume, pause_words](Qt::ToolButtonStyle style) {
    button->setMinimumWidth(0);
    button->setMaximumWidth(QWIDGETSIZE_MAX);
    if (style == Qt::ToolButtonIconOnly) return;  // the same icon size for both
    button->ensurePolished();
    const QFontMetrics fm = button->fontMetrics();
    int words_w = 0;
    for (const QString& w : pause_words) words_w = std::max(words_w, fm.horizontalAdvance(w));
    button->setFixedWidth(button->sizeHint().width() - fm.horizontalAdvance(pause_resume->text()) +
                          words_w);
  };
  fit(bar->toolButtonStyle());
  QObject::connect(bar, &QToolBar::toolButtonStyleChanged, button, fit);
}

}  // namespace kjosim::ui
