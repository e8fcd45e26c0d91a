#include "ui/leg/leg_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ui/setup/run_reference.h"

namespace kjosim::ui {

namespace {

constexpr double kDegToRad = 0.017453292519943295769;
constexpr int kSliderSteps_per_s = 1000;  // the slider moves in 1 ms steps

QLabel* hintLabel(QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName("hint");
  label->setWordWrap(true);
  return label;
}

QString seconds(double t_s) {
  return QLocale().toString(t_s, 'f', 2) + " s";  // the language's decimal mark
}

}  // namespace

LegPanel::LegPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("legPanel");
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(8, 8, 8, 8);
  view_ = new LegView(this);
  view_->setObjectName("legView");
  v->addWidget(view_, 1);

  // Touch: what a hand or the patient does to the knee while the run goes on.
  auto* touch = new QGridLayout();
  touch->setHorizontalSpacing(6);
  spasm_ = new QPushButton(tr("Spasm now"), this);
  spasm_->setObjectName("legSpasm");
  spasm_->setToolTip(tr("A spasm of this patient's shape now (Patient tab, human torque)"));
  spasm_kind_ = new QComboBox(this);
  spasm_kind_->setObjectName("legSpasmKind");
  spasm_kind_->addItems({tr("flexor"), tr("extensor")});
  spasm_kind_->setToolTip(
      tr("Flexor: the spasm bends the knee (θ grows); extensor: it straightens it"));
  resist_ = new QPushButton(tr("Patient resists"), this);
  resist_->setObjectName("legResist");
  resist_->setToolTip(
      tr("Hold: the patient pushes against the way the exercise moves, with the torque set on "
         "the right"));
  help_ = new QPushButton(tr("Patient helps"), this);
  help_->setObjectName("legHelp");
  help_->setToolTip(tr("Hold: the patient pushes the way the exercise moves"));
  effort_size_ = new QDoubleSpinBox(this);
  effort_size_->setObjectName("legEffortSize");
  effort_size_->setRange(0.5, 30.0);
  effort_size_->setSingleStep(0.5);
  effort_size_->setDecimals(1);
  effort_size_->setValue(5.0);
  effort_size_->setSuffix(QString::fromUtf8(" N·m"));
  effort_size_->setToolTip(tr("The size of the patient's push while Resists or Helps is held"));
  touch->addWidget(spasm_, 0, 0);
  touch->addWidget(spasm_kind_, 0, 1);
  touch->addWidget(resist_, 1, 0);
  touch->addWidget(help_, 1, 1);
  touch->addWidget(effort_size_, 1, 2);
  touch->setColumnStretch(3, 1);
  v->addLayout(touch);

  // Replay.
  auto* sources = new QHBoxLayout();
  source_box_ = new QComboBox(this);
  source_box_->setObjectName("legReplaySource");
  source_box_->setToolTip(tr("What the slider plays back"));
  source_box_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  source_box_->setMinimumContentsLength(12);
  open_csv_ = new QPushButton(tr("Open recording…"), this);
  open_csv_->setObjectName("legOpenRecording");
  open_csv_->setToolTip(tr("Plays back a run recording (CSV) with the patient of the setup shown"));
  sources->addWidget(new QLabel(tr("Replay"), this));
  sources->addWidget(source_box_, 1);
  sources->addWidget(open_csv_);
  v->addLayout(sources);
  auto* bar = new QHBoxLayout();
  play_ = new QPushButton(tr("Play"), this);
  play_->setObjectName("legPlay");
  play_->setToolTip(tr("Replay the run chosen above in the leg view, at the speed beside"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("legReplaySlider");
  slider_->setToolTip(tr("The replayed time; the charts' cursor follows"));
  speed_box_ = new QComboBox(this);
  speed_box_->setObjectName("legReplaySpeed");
  for (double s : kSpeeds) speed_box_->addItem(QLocale().toString(s) + QString::fromUtf8("×"), s);
  speed_box_->setCurrentIndex(3);  // 1×
  speed_box_->setToolTip(tr("Replay speed: simulated seconds per second"));
  time_label_ = new QLabel(this);
  time_label_->setObjectName("legReplayTime");
  time_label_->setMinimumWidth(time_label_->fontMetrics().horizontalAdvance("000.00 s / 000.00 s"));
  bar->addWidget(play_);
  bar->addWidget(slider_, 1);
  bar->addWidget(speed_box_);
  bar->addWidget(time_label_);
  v->addLayout(bar);
  status_ = hintLabel(this);
  status_->setObjectName("legStatus");
  v->addWidget(status_);

  connect(view_, &LegView::dragMoved, this, &LegPanel::dragMoved);
  connect(view_, &LegView::dragReleased, this, &LegPanel::dragReleased);
  connect(spasm_, &QPushButton::clicked, this,
          [this] { emit spasmRequested(spasm_kind_->currentIndex() == 0); });
  connect(resist_, &QPushButton::pressed, this, [this] { effortButton(Effort::Resists, true); });
  connect(resist_, &QPushButton::released, this, [this] { effortButton(Effort::Resists, false); });
  connect(help_, &QPushButton::pressed, this, [this] { effortButton(Effort::Helps, true); });
  connect(help_, &QPushButton::released, this, [this] { effortButton(Effort::Helps, false); });
  connect(effort_size_, &QDoubleSpinBox::valueChanged, this, [this](double size_Nm) {
    if (effort_ != Effort::None) emit effortChanged(effort_, size_Nm);
  });
  connect(open_csv_, &QPushButton::clicked, this, &LegPanel::openRecordingRequested);
  connect(source_box_, &QComboBox::activated, this, &LegPanel::chooseSource);
  connect(play_, &QPushButton::clicked, this, [this] {
    if (clock_.playing()) {
      clock_.pause();
    } else {
      clock_.play();
      wall_.restart();
      showReplayTime(clock_.time_s());
    }
    refreshReplayBar();
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (mode_ != Mode::Replay || !slider_->isSliderDown()) return;
    clock_.seek(clock_.start_s() + static_cast<double>(value) / kSliderSteps_per_s);
    showReplayTime(clock_.time_s());
  });
  connect(slider_, &QSlider::actionTriggered, this, [this] {
    // A click on the groove or a key: the slider's new position, once it has moved there.
    QMetaObject::invokeMethod(
        this,
        [this] {
          if (mode_ != Mode::Replay || slider_->isSliderDown()) return;
          clock_.seek(clock_.start_s() +
                      static_cast<double>(slider_->value()) / kSliderSteps_per_s);
          showReplayTime(clock_.time_s());
        },
        Qt::QueuedConnection);
  });
  connect(speed_box_, &QComboBox::currentIndexChanged, this,
          [this] { clock_.setSpeed(speed_box_->currentData().toDouble()); });
  setMode(Mode::Setup);
}

LegPanel::~LegPanel() = default;  // job_ abandons a load: cancels and joins

const ReplaySource* LegPanel::replaySource() const {
  const int i = source_box_->currentIndex();
  return mode_ == Mode::Replay && i >= 0 && i < sources_.size() ? &sources_[i] : nullptr;
}

std::optional<Overlay> LegPanel::chartOverlay() const {
  const ReplaySource* s = replaySource();
  if (!s || s->onCharts()) return std::nullopt;
  return Overlay{s->history, s->label};
}

void LegPanel::setMode(Mode mode) {
  const bool was_replay = mode_ == Mode::Replay;
  mode_ = mode;
  if (was_replay != (mode == Mode::Replay)) emit chartOverlayChanged();
  setTouch(mode == Mode::Live);
  if (mode != Mode::Replay) clock_.pause();
  refreshReplayBar();
}

void LegPanel::setTouch(bool on) {
  view_->setTouchEnabled(on);
  for (QWidget* w : {static_cast<QWidget*>(spasm_), static_cast<QWidget*>(spasm_kind_),
                     static_cast<QWidget*>(resist_), static_cast<QWidget*>(help_)}) {
    w->setEnabled(on);
  }
  if (!on && effort_ != Effort::None) {
    effort_ = Effort::None;
    emit effortChanged(Effort::None, effort_size_->value());
  }
}

void LegPanel::effortButton(Effort effort, bool down) {
  if (mode_ != Mode::Live) return;
  const Effort next = down ? effort : (effort_ == effort ? Effort::None : effort_);
  if (next == effort_) return;
  effort_ = next;
  emit effortChanged(effort_, effort_size_->value());
}

void LegPanel::refreshReplayBar() {
  const bool replaying = mode_ == Mode::Replay;
  play_->setEnabled(replaying && clock_.end_s() > clock_.start_s());
  play_->setText(clock_.playing() ? tr("Pause", "replay") : tr("Play"));
  slider_->setEnabled(replaying);
  speed_box_->setEnabled(replaying);
  source_box_->setEnabled(mode_ != Mode::Live && !sources_.isEmpty());
  open_csv_->setEnabled(mode_ != Mode::Live && !(job_ && job_->busy()));
  if (replaying) {
    time_label_->setText(seconds(clock_.time_s()) + " / " + seconds(clock_.end_s()));
  } else {
    time_label_->clear();
  }
  if (mode_ == Mode::Live) {
    status_->setText(
        tr("Drag the shank to push it; Spasm now, or hold Resists / Helps. Every push is "
           "recorded with its time: Save run as session replays it."));
  } else if (mode_ == Mode::Setup && sources_.isEmpty()) {
    status_->setText(tr("Press Start to see the knee follow the exercise; push it while it runs."));
  }
}

void LegPanel::showSetup(const Scenario& scenario) {
  if (mode_ != Mode::Setup) return;
  scene_ = legScene(scenario);
  view_->setScene(scene_);
  LegPose pose;
  pose.theta_rad =
      (scenario.run.start == StartMode::Approach ? scenario.profile.patient.rest_angle_deg
                                                 : scenario.run.theta0_deg) *
      kDegToRad;
  if (const auto reference = runReference(scenario)) {
    pose.theta_d_rad = reference->sample(0.0).angle_rad;
  }
  view_->setPose(pose);
}

void LegPanel::dropSources(std::initializer_list<ReplaySource::Kind> kinds) {
  const QString current = source_box_->currentText();
  for (int i = static_cast<int>(sources_.size()) - 1; i >= 0; --i) {
    if (std::find(kinds.begin(), kinds.end(), sources_[i].kind) != kinds.end())
      sources_.removeAt(i);
  }
  refillSourceBox(std::max(0, source_box_->findText(current)));
}

void LegPanel::refillSourceBox(int select) {
  const QSignalBlocker block(source_box_);
  source_box_->clear();
  for (const ReplaySource& s : sources_) source_box_->addItem(s.label);
  source_box_->setCurrentIndex(std::min(select, static_cast<int>(sources_.size()) - 1));
}

void LegPanel::forgetRun() {
  dropSources({ReplaySource::Kind::ThisRun, ReplaySource::Kind::Comparison});
  if (mode_ == Mode::Replay && !replaySource()) setMode(Mode::Setup);
  if (mode_ == Mode::Replay) chooseSource(source_box_->currentIndex());
  if (mode_ == Mode::Live) setMode(Mode::Setup);
  emit cursorTimeChanged(std::nullopt);
}

void LegPanel::startLive(const Scenario& scenario, const RunHistory* history) {
  if (job_) job_->abandon();
  forgetRun();  // "This run" and its comparisons: the history is the new run's now
  live_scenario_ = scenario;
  live_history_ = history;
  live_row_.reset();
  hovering_chart_ = false;
  scene_ = legScene(scenario);
  view_->setScene(scene_);
  const HumanTorqueData& shape = scenario.profile.human_torque;
  spasm_kind_->setCurrentIndex(shape.spasm_amplitude_Nm < 0.0 ? 1 : 0);
  spasm_->setToolTip(tr("A spasm of this patient's shape now: %L1 N·m at its peak, "
                        "%L2 s long (Patient tab, human torque)")
                         .arg(std::abs(shape.spasm_amplitude_Nm))
                         .arg(shape.spasm_duration_s));
  clock_.setSpan(0.0, 0.0);
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(0);  // no replay while live: the slider waits at its start
  }
  setMode(Mode::Live);
  emit cursorTimeChanged(std::nullopt);
}

void LegPanel::showLiveRows(const std::vector<Sample>& rows) {
  if (mode_ != Mode::Live || rows.empty()) return;
  live_row_ = rows.back();
  if (!hovering_chart_) view_->setPose(legPose(*live_row_));
}

void LegPanel::endLive(const RunHistory* history, std::optional<double> stop_s) {
  if (mode_ != Mode::Live) return;
  if (view_->dragging()) emit dragReleased();
  setMode(Mode::Setup);  // touch off (an effort held is released)
  if (!history || history->empty()) return;
  ReplaySource source;
  source.kind = ReplaySource::Kind::ThisRun;
  source.label = tr("This run");
  // Borrowed: the run controller keeps the history until the next run, which ends this
  // replay first (startLive()).
  source.history = std::shared_ptr<const RunHistory>(history, [](const RunHistory*) {});
  source.scenario = live_scenario_;
  source.stop_s = stop_s;
  sources_.prepend(source);
  refillSourceBox(0);
  chooseSource(0);
  // The pose where the run ended, not its start.
  clock_.seek(clock_.end_s());
  showReplayTime(clock_.time_s());
}

void LegPanel::setComparisons(
    const QList<QPair<QString, std::shared_ptr<const RunHistory>>>& runs) {
  // Offered with "This run" (their patient and exercise), right after it.
  if (sources_.isEmpty() || sources_.front().kind != ReplaySource::Kind::ThisRun) return;
  const Scenario scenario = sources_.front().scenario;
  const QString current = source_box_->currentText();
  dropSources({ReplaySource::Kind::Comparison});
  int at = 1;
  for (const auto& run : runs) {
    if (!run.second) continue;
    ReplaySource s;
    s.kind = ReplaySource::Kind::Comparison;
    s.label = tr("Comparison: %1").arg(run.first);
    s.history = run.second;
    s.scenario = scenario;
    sources_.insert(at++, s);
  }
  refillSourceBox(0);
  const QSignalBlocker block(source_box_);
  source_box_->setCurrentIndex(std::max(0, source_box_->findText(current)));
}

void LegPanel::addSource(ReplaySource source, bool select) {
  // A second load of the same kind replaces the first (one worst case, one recording).
  dropSources({source.kind});
  sources_.append(std::move(source));
  refillSourceBox(select ? static_cast<int>(sources_.size()) - 1 : source_box_->currentIndex());
  if (select) chooseSource(source_box_->currentIndex());
}

void LegPanel::replay(ReplaySource source) {
  addSource(std::move(source), true);
}

void LegPanel::chooseSource(int index) {
  if (mode_ == Mode::Live || index < 0 || index >= sources_.size()) return;
  const ReplaySource& s = sources_[index];
  mode_ = Mode::Replay;
  setTouch(false);
  scene_ = legScene(s.scenario);
  view_->setScene(scene_);
  clock_.setSpan(s.history->startTime_s(), s.history->endTime_s());
  const int steps =
      static_cast<int>(std::lround((clock_.end_s() - clock_.start_s()) * kSliderSteps_per_s));
  slider_->setRange(0, steps);
  slider_->setPageStep(kSliderSteps_per_s);
  status_->setText(tr("Replaying %1. The charts' cursor follows the slider; hover a chart to see "
                      "the knee at that time.")
                       .arg(s.label));
  emit chartOverlayChanged();
  showReplayTime(clock_.time_s());
}

void LegPanel::showReplayTime(double t_s, bool from_charts) {
  const ReplaySource* s = replaySource();
  if (!s) return;
  if (const auto v = s->history->valueAt(t_s)) view_->setPose(legPose(*v, scene_, s->stop_s));
  if (!slider_->isSliderDown()) {
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(std::lround((t_s - clock_.start_s()) * kSliderSteps_per_s)));
  }
  refreshReplayBar();
  if (!from_charts) emit cursorTimeChanged(t_s);
}

void LegPanel::showChartTime(std::optional<double> t_s) {
  if (mode_ == Mode::Live) {
    hovering_chart_ = t_s.has_value() && live_history_ && !live_history_->empty();
    if (hovering_chart_) {
      if (const auto v = live_history_->valueAt(*t_s))
        view_->setPose(legPose(*v, scene_, std::nullopt));
    } else if (live_row_) {
      view_->setPose(legPose(*live_row_));
    }
    return;
  }
  if (mode_ != Mode::Replay || !t_s) return;
  clock_.pause();
  clock_.seek(*t_s);
  showReplayTime(clock_.time_s(), true);
}

void LegPanel::frame() {
  if (mode_ != Mode::Replay || !clock_.playing()) return;
  const double wall_s = static_cast<double>(wall_.restart()) * 1e-3;
  clock_.advance(wall_s);
  showReplayTime(clock_.time_s());
}

void LegPanel::loadInBackground(const QString& what, ReplaySource pending, Job::Work work) {
  if (mode_ == Mode::Live) return;
  if (!job_) {
    job_ = std::make_unique<Job>(Job::Handlers{{}, [this](Loaded loaded) {
                                                 if (!loaded.error.empty()) {
                                                   status_->setText(
                                                       QString::fromStdString(loaded.error));
                                                 } else {
                                                   ReplaySource s = pending_;
                                                   s.history = std::move(loaded.history);
                                                   s.stop_s = loaded.stop_s;
                                                   replay(std::move(s));
                                                 }
                                                 refreshReplayBar();
                                               }});
  }
  job_->abandon();
  pending_ = std::move(pending);
  status_->setText(what);
  job_->start(std::move(work));
  refreshReplayBar();
}

void LegPanel::replayScenario(const Scenario& scenario, const QString& label) {
  ReplaySource pending;
  pending.kind = ReplaySource::Kind::WorstCase;
  pending.label = label;
  pending.scenario = scenario;
  loadInBackground(tr("Running %1 for the replay…").arg(label), pending,
                   [scenario](Job::Context& job) {
                     Loaded out;
                     try {
                       out.history = runIntoHistory(scenario, [&job] { return job.cancelled(); });
                       if (!out.history) out.error = "The replay was cancelled.";
                     } catch (const std::invalid_argument& e) {
                       out.error = std::string("This case cannot run: ") + e.what();
                     }
                     return out;
                   });
}

void LegPanel::replayRecording(const QString& path, const Scenario& setup) {
  ReplaySource pending;
  pending.kind = ReplaySource::Kind::Recording;
  pending.label = tr("Recording: %1").arg(QFileInfo(path).fileName());
  pending.scenario = setup;
  loadInBackground(tr("Reading %1…").arg(QFileInfo(path).fileName()), pending,
                   [file = path.toStdString()](Job::Context& job) {
                     Loaded out;
                     out.history = readRunRecording(file, &out.stop_s, &out.error,
                                                    [&job] { return job.cancelled(); });
                     if (!out.history && out.error.empty())
                       out.error = "The reading was cancelled.";
                     return out;
                   });
}

}  // namespace kjosim::ui
