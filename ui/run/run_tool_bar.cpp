#include "ui/run/run_tool_bar.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QStyle>
#include <QToolButton>

#include "ui/run/run_controls_text.h"
#include "ui/widgets/toolbar_fitter.h"

namespace kjosim::ui {

namespace {

// The states' words, by EngineBridge::State; the English word is also the chip's "state"
// property that style.qss colours by, whatever the language.
const char* const kStateWords[] = {
    QT_TRANSLATE_NOOP("RunToolBar", "Ready"),   QT_TRANSLATE_NOOP("RunToolBar", "Running"),
    QT_TRANSLATE_NOOP("RunToolBar", "Paused"),  QT_TRANSLATE_NOOP("RunToolBar", "Finished"),
    QT_TRANSLATE_NOOP("RunToolBar", "Aborted"), QT_TRANSLATE_NOOP("RunToolBar", "Stopped"),
};

const char* stateWord(EngineBridge::State s) {
  switch (s) {
    case EngineBridge::State::Idle:
      return kStateWords[0];
    case EngineBridge::State::Running:
      return kStateWords[1];
    case EngineBridge::State::Paused:
      return kStateWords[2];
    case EngineBridge::State::Finished:
      return kStateWords[3];
    case EngineBridge::State::Faulted:
      return kStateWords[4];
    case EngineBridge::State::Stopped:
      return kStateWords[5];
  }
  return kStateWords[0];
}

}  // namespace

QString RunToolBar::stateText(EngineBridge::State s) {
  return tr(stateWord(s));
}

RunToolBar::RunToolBar(QWidget* parent) : QToolBar(tr("Run"), parent) {
  setObjectName("runToolBar");
  QStyle* st = style();
  start_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), tr("Start"), parent);
  start_->setToolTip(tr("Start the run (Space)"));
  pause_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), tr("Pause"), parent);
  pause_->setToolTip(tr("Pause / resume (Space)"));
  step_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), tr("Step"), parent);
  step_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Right));  // never a single printable key
  step_->setToolTip(tr("Compute a single control step while paused (Ctrl+→)"));
  stop_ = new QAction(st->standardIcon(QStyle::SP_MediaStop), tr("STOP"), parent);
  stop_->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_F12)});
  stop_->setToolTip(tr("Emergency stop: end the run now (Esc)"));
  reset_ = new QAction(st->standardIcon(QStyle::SP_BrowserReload), tr("Reset"), parent);
  reset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reset_->setToolTip(tr("Clear the charts and return to t = 0 (Ctrl+R)"));

  setMovable(false);
  setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  setIconSize(QSize(20, 20));
  addAction(start_);
  addAction(pause_);
  addAction(step_);
  addWidget(new QLabel(" ", this));
  auto* stop_button = new QToolButton(this);
  stop_button->setDefaultAction(stop_);
  stop_button->setObjectName("emergencyStop");
  stop_button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  addWidget(stop_button);
  addAction(reset_);
  addSeparator();

  auto* speed_label = new QLabel(" " + tr("Speed") + " ", this);
  speed_label->setProperty("compactHide", true);  // ToolBarFitter hides it on a narrow window
  speed_ = new QComboBox(this);
  for (const double factor : {0.1, 0.5, 1.0, 2.0, 10.0}) {
    speed_->addItem(QLocale().toString(factor) + QString::fromUtf8("×"), factor);  // "0,5×"
  }
  speed_->addItem(tr("max", "as fast as the computer can"), 0.0);
  speed_->setCurrentIndex(2);
  speed_->setToolTip(
      tr("Simulated seconds per wall-clock second; max = as fast as the computer can"));
  speed_label->setBuddy(speed_);
  addWidget(speed_label);
  addWidget(speed_);
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this] { emit speedChanged(speedFactor()); });

  auto* duration_label = new QLabel("  " + tr("Duration") + " ", this);
  duration_label->setProperty("compactHide", true);
  duration_ = new QDoubleSpinBox(this);
  duration_->setRange(0.1, 86400.0);
  duration_->setDecimals(1);
  duration_->setSuffix(" s");
  duration_->setValue(RunSettings{}.duration_s);
  duration_->setToolTip(tr("Simulated time of a fixed-length run"));
  duration_label->setBuddy(duration_);
  continuous_ = new QCheckBox(tr("Continuous"), this);
  continuous_->setObjectName("continuousRun");
  continuous_->setToolTip(tr("%1: run until stopped").arg(tr("Continuous")));  // names it
  continuous_->setAccessibleName(tr("Continuous"));
  // The most compact form drops the word; the box keeps its name for a screen reader.
  continuous_->setProperty("compactText", true);
  addWidget(duration_label);
  addWidget(duration_);
  addWidget(continuous_);
  addSeparator();
  time_label_ = new QLabel(this);
  time_label_->setObjectName("simTime");
  // Fixed size: a label whose size can change re-lays out the whole window on every setText.
  time_label_->ensurePolished();  // the style sheet's monospace font, before measuring
  time_label_->setFixedSize(
      time_label_->fontMetrics().horizontalAdvance("t = 00000.000 / 00000.0 s") + 24,
      time_label_->fontMetrics().height() + 8);
  time_label_->setToolTip(tr("Simulated time of the run"));
  addWidget(time_label_);
  state_label_ = new QLabel(this);
  state_label_->setObjectName("stateChip");
  // Pause <-> Resume and a new state never shift the bar: fixed widths for the longest words.
  QStringList chip_words;
  for (const char* w : kStateWords) chip_words << tr(w);
  for (int i = 0; i < speed_->count(); ++i)
    chip_words << stateText(EngineBridge::State::Running) + " " + speed_->itemText(i) + "  ";
  fixRunToolBarWidths(this, pause_, {tr("Pause"), tr("Resume")}, state_label_, chip_words);
  addWidget(state_label_);
  clearTime();
  state_label_->setText(stateText(EngineBridge::State::Idle));
  new ToolBarFitter(this);  // icon-only buttons, then the overflow, on a narrow window
}

double RunToolBar::speedFactor() const {
  return speed_->currentData().toDouble();
}

void RunToolBar::showState(EngineBridge::State state) {
  state_label_->setText(stateText(state) + (state == EngineBridge::State::Running
                                                ? " " + speed_->currentText()
                                                : QString()));
  state_label_->setProperty("state", QString::fromLatin1(stateWord(state)));
  state_label_->style()->unpolish(state_label_);
  state_label_->style()->polish(state_label_);
}

void RunToolBar::showTime(double t, const RunSettings& run) {
  time_label_->setText(
      run.continuous ? QString("t = %L1 s").arg(t, 0, 'f', 3)
                     : QString("t = %L1 / %L2 s").arg(t, 0, 'f', 3).arg(run.duration_s, 0, 'f', 1));
}

void RunToolBar::clearTime() {
  time_label_->setText(QString("t = %L1 s").arg(0.0, 0, 'f', 3));
}

void RunToolBar::updateActions(EngineBridge::State s, bool valid, const QString& why_not,
                               bool has_run) {
  const bool active = s == EngineBridge::State::Running || s == EngineBridge::State::Paused;
  // One control per action: Start only starts; Pause/Resume is the one toggle of a running run.
  start_->setEnabled(!active && valid);
  start_->setToolTip(valid || active ? tr("Start a new run (Space)")
                                     : tr("Cannot start: %1").arg(why_not));
  pause_->setEnabled(active);
  pause_->setText(s == EngineBridge::State::Paused ? tr("Resume") : tr("Pause"));
  pause_->setIcon(style()->standardIcon(s == EngineBridge::State::Paused ? QStyle::SP_MediaPlay
                                                                         : QStyle::SP_MediaPause));
  step_->setEnabled(s == EngineBridge::State::Paused || (!active && valid));
  stop_->setEnabled(active);
  reset_->setEnabled(!active && has_run);
  duration_->setEnabled(!active && !continuous_->isChecked());
  continuous_->setEnabled(!active);
}

}  // namespace kjosim::ui
