#include "ui/run/run_tool_bar.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeySequence>
#include <QLabel>
#include <QStyle>
#include <QToolButton>
#include <initializer_list>
#include <utility>

#include "ui/run/run_controls_text.h"
#include "ui/widgets/toolbar_fitter.h"

namespace kjosim::ui {

QString RunToolBar::stateText(EngineBridge::State s) {
  switch (s) {
    case EngineBridge::State::Idle:
      return "Ready";
    case EngineBridge::State::Running:
      return "Running";
    case EngineBridge::State::Paused:
      return "Paused";
    case EngineBridge::State::Finished:
      return "Finished";
    case EngineBridge::State::Faulted:
      return "Aborted";
    case EngineBridge::State::Stopped:
      return "Stopped";
  }
  return {};
}

RunToolBar::RunToolBar(QWidget* parent) : QToolBar("Run", parent) {
  setObjectName("runToolBar");
  QStyle* st = style();
  start_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), "Start", parent);
  start_->setToolTip("Start the run (Space)");
  pause_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), "Pause", parent);
  pause_->setToolTip("Pause / resume (Space)");
  step_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), "Step", parent);
  step_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Right));  // never a single printable key
  step_->setToolTip(QString::fromUtf8("Compute a single control step while paused (Ctrl+→)"));
  stop_ = new QAction(st->standardIcon(QStyle::SP_MediaStop), "STOP", parent);
  stop_->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_F12)});
  stop_->setToolTip("Emergency stop: end the run now (Esc)");
  reset_ = new QAction(st->standardIcon(QStyle::SP_BrowserReload), "Reset", parent);
  reset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reset_->setToolTip("Clear the charts and return to t = 0 (Ctrl+R)");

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

  auto* speed_label = new QLabel(" Speed ", this);
  speed_label->setProperty("compactHide", true);  // ToolBarFitter hides it on a narrow window
  speed_ = new QComboBox(this);
  for (const auto& [text, factor] : std::initializer_list<std::pair<const char*, double>>{
           {"0.1×", 0.1}, {"0.5×", 0.5}, {"1×", 1.0}, {"2×", 2.0}, {"10×", 10.0}, {"max", 0.0}}) {
    speed_->addItem(QString::fromUtf8(text), factor);
  }
  speed_->setCurrentIndex(2);
  speed_->setToolTip("Simulated seconds per wall-clock second; max = as fast as the computer can");
  speed_label->setBuddy(speed_);
  addWidget(speed_label);
  addWidget(speed_);
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this] { emit speedChanged(speedFactor()); });

  auto* duration_label = new QLabel("  Duration ", this);
  duration_label->setProperty("compactHide", true);
  duration_ = new QDoubleSpinBox(this);
  duration_->setRange(0.1, 86400.0);
  duration_->setDecimals(1);
  duration_->setSuffix(" s");
  duration_->setValue(RunSettings{}.duration_s);
  duration_->setToolTip("Simulated time of a fixed-length run");
  duration_label->setBuddy(duration_);
  continuous_ = new QCheckBox("Continuous", this);
  continuous_->setToolTip("Run until stopped");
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
  time_label_->setToolTip("Simulated time of the run");
  addWidget(time_label_);
  state_label_ = new QLabel(this);
  state_label_->setObjectName("stateChip");
  fixRunToolBarWidths(this, pause_, state_label_);  // Pause <-> Resume never shifts the bar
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
  state_label_->setProperty("state", stateText(state));
  state_label_->style()->unpolish(state_label_);
  state_label_->style()->polish(state_label_);
}

void RunToolBar::showTime(double t, const RunSettings& run) {
  time_label_->setText(
      run.continuous ? QString("t = %1 s").arg(t, 0, 'f', 3)
                     : QString("t = %1 / %2 s").arg(t, 0, 'f', 3).arg(run.duration_s, 0, 'f', 1));
}

void RunToolBar::clearTime() {
  time_label_->setText("t = 0.000 s");
}

void RunToolBar::updateActions(EngineBridge::State s, bool valid, const QString& why_not,
                               bool has_run) {
  const bool active = s == EngineBridge::State::Running || s == EngineBridge::State::Paused;
  // One control per action: Start only starts; Pause/Resume is the one toggle of a running run.
  start_->setEnabled(!active && valid);
  start_->setToolTip(valid || active ? "Start a new run (Space)" : "Cannot start: " + why_not);
  pause_->setEnabled(active);
  pause_->setText(s == EngineBridge::State::Paused ? "Resume" : "Pause");
  pause_->setIcon(style()->standardIcon(s == EngineBridge::State::Paused ? QStyle::SP_MediaPlay
                                                                         : QStyle::SP_MediaPause));
  step_->setEnabled(s == EngineBridge::State::Paused || (!active && valid));
  stop_->setEnabled(active);
  reset_->setEnabled(!active && has_run);
  duration_->setEnabled(!active && !continuous_->isChecked());
  continuous_->setEnabled(!active);
}

}  // namespace kjosim::ui
