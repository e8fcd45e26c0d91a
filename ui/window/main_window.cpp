#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/identify/identify_entry.h"
#include "ui/leg/leg_panel.h"
#include "ui/protocol/protocol_panel.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/run/long_session_notice.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/previous_run_mark.h"
#include "ui/run/recovery_bar.h"
#include "ui/run/run_controller.h"
#include "ui/run/run_controls_text.h"
#include "ui/run/run_tool_bar.h"
#include "ui/run/suggestion_actions.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/device_preset_box.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/scenario_views.h"
#include "ui/setup/start_angle_default.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/tune/tune_panel.h"
#include "ui/tune/tuning_device_notice.h"
#include "ui/widgets/notice_strip.h"
#include "ui/widgets/typing_guard.h"
#include "ui/window/accessible_names.h"
#include "ui/window/export_report.h"
#include "ui/window/guide_dialog.h"
#include "ui/window/leg_tab.h"
#include "ui/window/session_document.h"
#include "ui/window/setup_files.h"
#include "ui/window/view_mode.h"
#include "ui/window/window_chrome.h"

namespace kjosim::ui {

namespace {

const QStringList kTabNames = {"patient", "exercise", "controller", "leg",
                               "compare", "rehearse", "protocol"};
static_assert(RunController::kMaxComparisons == ChartsPanel::kMaxOverlays);

}  // namespace

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setObjectName("mainWindow");
  if (options_.recordings_dir.isEmpty())
    options_.recordings_dir = QDir::tempPath() + "/kjosim-recordings";
  run_ = new RunController(options_.recordings_dir, this);
  model_ = new ScenarioModel(this);

  // --- central area: setup tabs | charts + metrics
  auto* central = new QWidget(this);
  auto* central_layout = new QVBoxLayout(central);
  central_layout->setContentsMargins(6, 4, 6, 4);
  central_layout->setSpacing(4);
  // One fixed-height strip for every notice: none of them moves what is below (issue 8 item 4).
  // Setup problems and run notices on the left, the run's verdict on the right (above the
  // charts it judges): one row of fixed height, so neither takes a line from the charts.
  auto* notices = new NoticeStrip(central);
  verdict_banner_ = new VerdictBanner(central);
  auto* top_row = new QHBoxLayout();
  top_row->setSpacing(6);
  top_row->addWidget(notices, 2);
  top_row->addWidget(verdict_banner_, 3);
  central_layout->addLayout(top_row);
  const int top_row_px = std::max(notices->height(), verdict_banner_->sizeHint().height());
  notices->setFixedHeight(top_row_px);
  verdict_banner_->setFixedHeight(top_row_px);
  banner_ = new ProblemBanner(central);
  banner_->hide();
  notices->addNotice(banner_);
  // Non-modal notices (their look: resources/style.qss).
  run_notice_ = new QLabel(central);
  run_notice_->setObjectName("runNotice");
  run_notice_->setWordWrap(true);
  run_notice_->hide();
  notices->addNotice(run_notice_);
  recovery_bar_ = new RecoveryBar(run_, options_.dirs, central);
  notices->addNotice(recovery_bar_);
  connect(recovery_bar_, &RecoveryBar::restoreRequested, this, [this](const Scenario& sc) {
    setScenario(sc, tr("Restored from the interrupted session (use Save as to keep the profile)"));
    statusBar()->showMessage(tr("The setup of the interrupted run is restored (Ctrl+Z undoes it)."),
                             10000);
  });
  connect(recovery_bar_, &RecoveryBar::message, this,
          [this](const QString& m, int timeout_ms) { statusBar()->showMessage(m, timeout_ms); });

  splitter_ = new QSplitter(Qt::Horizontal, central);
  splitter_->setChildrenCollapsible(false);
  tabs_ = new QTabWidget(splitter_);
  tabs_->setObjectName("setupTabs");
  profile_panel_ = new ProfilePanel(options_.dirs, tabs_);
  trajectory_panel_ = new TrajectoryPanel(options_.dirs, tabs_);
  controller_panel_ = new ControllerPanel(tabs_);
  notices->addNotice(new LongSessionNotice(model_, run_, controller_panel_, central));
  new DevicePresetBox(model_, profile_panel_, controller_panel_);  // in the Patient tab
  new StartAngleDefault(trajectory_panel_, controller_panel_->runForm());
  compare_panel_ = new ComparePanel(tabs_);
  tabs_->addTab(profile_panel_, tr("1 Patient"));
  tabs_->addTab(trajectory_panel_, tr("2 Exercise"));
  tabs_->addTab(controller_panel_, tr("3 Controller"));
  tabs_->addTab(compare_panel_, tr("Compare"));
  tabs_->setMinimumWidth(390);

  charts_ = new ChartsPanel(splitter_);
  metrics_panel_ = new MetricsPanel(charts_);
  charts_->setSideWidget(metrics_panel_);
  charts_->setMainHistory(&run_->history(), "main");
  splitter_->addWidget(tabs_);
  splitter_->addWidget(charts_);
  splitter_->setStretchFactor(0, 0);
  splitter_->setStretchFactor(1, 1);
  splitter_->setSizes({460, 1200});
  central_layout->addWidget(splitter_, 1);
  setCentralWidget(central);

  new TypingGuard(this);  // Space, F, W go to the focused field, not to the shortcuts
  buildActions();
  edit_history_ = new EditHistory(profile_panel_, trajectory_panel_, controller_panel_, duration_,
                                  continuous_, this);
  document_ = new SessionDocument(this, options_.remember_settings, this);
  document_->setReadOnly(!options_.save_settings);
  views_ = new ScenarioViews(
      model_, {profile_panel_, trajectory_panel_, controller_panel_, duration_, continuous_}, this);
  RehearsePanel* rehearse = addRehearseTab(tabs_, model_, views_, run_);  // after Compare
  addIdentifyButton(profile_panel_, model_, views_, options_.dirs, edit_history_->undoAction());
  leg_panel_ = addLegTab(tabs_, 3, model_, run_, charts_, rehearse, &frame_timer_);  // after 3
  TunePanel* tune = addTunePage(controller_panel_, model_, run_);                    // tune_panel.h
  notices->addNotice(new TuningDeviceNotice(model_, tune, controller_panel_, tabs_, central));
  new PreviousRunMark(model_, run_, verdict_banner_, charts_, metrics_panel_, this);
  connectSuggestions(verdict_banner_, model_, edit_history_,  // suggestion_actions.h
                     {[this] { startRun(); },
                      [this] { showTab("controller"), controller_panel_->showTunePage(true); },
                      [this](const QString& text) { showStatus(text, 10000); }});
  protocol_ = addProtocolTab(
      {this, tabs_, splitter_, model_, views_, edit_history_, run_, charts_, verdict_banner_},
      options_.dirs);
  connect(model_, &ScenarioModel::problemsChanged, this, &MainWindow::onProblemsChanged);
  connect(edit_history_, &EditHistory::restored, views_, &ScenarioViews::pullAll);
  connect(views_, &ScenarioViews::aboutToShow, edit_history_, &EditHistory::flush);
  connect(views_, &ScenarioViews::shown, edit_history_, [this](const QString& step) {
    if (!step.isEmpty()) edit_history_->nameStep(step);
  });
  connect(edit_history_, &EditHistory::modifiedChanged, document_, &SessionDocument::setModified);
  files_ = new SetupFiles(
      {this, model_, views_, edit_history_, document_, profile_panel_, trajectory_panel_, run_},
      options_.dirs, this);
  files_->setConfirm(options_.confirm_close);
  connect(files_, &SetupFiles::message, this, &MainWindow::showStatus);
  view_mode_ = new ViewModeSwitch({menuBar(), tabs_, charts_, metrics_panel_, {compare_panel_}},
                                  options_.remember_settings, options_.save_settings, this);
  describePanels({{profile_panel_, "patient"},
                  {trajectory_panel_, "exercise"},
                  {controller_panel_, "controller"},
                  {compare_panel_, "compare"},
                  {leg_panel_, "leg"},
                  {rehearse, "rehearse"},
                  {protocol_.panel, "protocol"},
                  {charts_, "charts"},
                  {metrics_panel_, "metrics"},
                  {verdict_banner_, "verdict"},
                  {tool_bar_, "run"}});
  nameUnlabelledControls(this);
  buildMenus();
  statusBar()->showMessage(tr("Pick a patient, shape the exercise, press Start (Space)."));

  connectRun();
  connect(profile_panel_, &ProfilePanel::message, this,
          [this](const QString& m) { showStatus(m, 8000); });
  connect(trajectory_panel_, &TrajectoryPanel::message, this,
          [this](const QString& m) { showStatus(m, 8000); });
  connect(compare_panel_, &ComparePanel::compareRequested, this, &MainWindow::requestComparison);
  connect(compare_panel_, &ComparePanel::clearRequested, this, &MainWindow::clearComparisons);
  connect(charts_, &ChartsPanel::exportChartRequested, this, [this](ChartId id) {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save chart as PNG"), "chart.png",
                                                      tr("PNG image (*.png)"));
    if (!path.isEmpty() && !exportChartPng(id, path))
      QMessageBox::warning(this, tr("Not saved"), tr("Could not write %1").arg(path));
  });

  frame_timer_.setInterval(kFrameInterval_ms);
  frame_timer_.setTimerType(Qt::PreciseTimer);  // a coarse timer drifts to ~23 Hz
  connect(&frame_timer_, &QTimer::timeout, this, &MainWindow::processFrame);
  frame_timer_.start();
  frames_.restart();
  metrics_clock_.start();

  if (options_.remember_settings)
    first_start_ = !restoreWindowSettings({this, splitter_, tabs_, charts_, speed_});
  // A speed the user picks, or any later tab, is a choice to keep (an option's is not).
  connect(speed_, &QComboBox::activated, this, [this] { kept_speed_index_ = -1; });
  connect(tabs_, &QTabWidget::currentChanged, this, [this] { kept_tab_ = -1; });
  views_->pullAll();
  updateActions();
  updateCompareTable();
  recovery_bar_->refresh();
  markSetupUnmodified();
}

MainWindow::~MainWindow() {
  run_->bridge().stop();  // before the panels go: the run controller is deleted after them
}

void MainWindow::showStatus(const QString& text, int timeout_ms) {
  statusBar()->showMessage(text, timeout_ms);
}

/// The run controller's news on screen: the state, the notices, the comparisons.
void MainWindow::connectRun() {
  EngineBridge& bridge = run_->bridge();
  connect(run_, &RunController::stateChanged, this, &MainWindow::onStateChanged);
  connect(run_, &RunController::runNoticeChanged, this, [this](const QString& text) {
    run_notice_->setText(text);
    run_notice_->setVisible(!text.isEmpty());
  });
  connect(run_, &RunController::liveChangeNote, controller_panel_, &ControllerPanel::setLiveNote);
  connect(controller_panel_, &ControllerPanel::changesCommitted, &bridge,
          &EngineBridge::requestControllerChanges);
  connect(run_, &RunController::comparingChanged, this, &MainWindow::updateActions);
  connect(run_, &RunController::comparisonFailed, this,
          [this](const QString& e) { showStatus(tr("Comparison not run: %1").arg(e), 10000); });
  connect(run_, &RunController::comparisonsChanged, this, [this] {
    refreshOverlays();
    updateCompareTable();
  });
  connect(leg_panel_, &LegPanel::chartOverlayChanged, this, &MainWindow::refreshOverlays);
  connect(run_, &RunController::comparisonFinished, this,
          [this](const QString& label, const QString& fault) {
            charts_->setView(ChartsPanel::View::Whole);
            charts_->redraw(false);
            showStatus((fault.isEmpty() ? tr("Comparison added: %1").arg(label)
                                        : tr("Comparison added: %1 — %2").arg(label, fault)),
                       10000);
            emit comparisonFinished(label);
          });
}

void MainWindow::buildActions() {
  tool_bar_ = new RunToolBar(this);
  addToolBar(tool_bar_);
  start_ = tool_bar_->startAction();
  pause_ = tool_bar_->pauseAction();
  step_ = tool_bar_->stepAction();
  stop_ = tool_bar_->stopAction();
  reset_ = tool_bar_->resetAction();
  speed_ = tool_bar_->speedBox();
  duration_ = tool_bar_->durationBox();
  continuous_ = tool_bar_->continuousBox();
  connect(tool_bar_, &RunToolBar::speedChanged, run_, &RunController::setSpeed);
  // Space starts, pauses and resumes, unless the focus is on a field or control (TypingGuard).
  auto* space = new QAction(this);
  space->setShortcut(QKeySequence(Qt::Key_Space));
  addAction(space);
  connect(space, &QAction::triggered, this, [this] {
    if (run_->active()) {
      togglePause();
    } else {
      startRun();
    }
  });
  connect(start_, &QAction::triggered, this, &MainWindow::startRun);
  connect(pause_, &QAction::triggered, this, &MainWindow::togglePause);
  connect(step_, &QAction::triggered, this, &MainWindow::singleStep);
  connect(stop_, &QAction::triggered, this, &MainWindow::emergencyStop);
  connect(reset_, &QAction::triggered, this, &MainWindow::resetRun);
  for (QAction* a : {step_, stop_, reset_}) addAction(a);

  export_png_ = new QAction(tr("Export c&harts as PNG…"), this);
  connect(export_png_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export charts"), "charts.png",
                                                      tr("PNG image (*.png)"));
    if (!path.isEmpty() && !exportAllChartsPng(path))
      QMessageBox::warning(this, tr("Not exported"), tr("Could not write %1").arg(path));
  });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(files_->openSessionAction());
  file->addAction(files_->saveSessionAction());
  file->addAction(files_->saveSessionAsAction());
  file->addAction(files_->saveRunSessionAction());
  file->addActions({protocol_.open, protocol_.save});
  file->addMenu(document_->recentMenu());
  file->addSeparator();
  file->addAction(files_->exportCsvAction());
  file->addAction(export_png_);
  file->addAction(makeExportReportAction(this));  // and the verdict banner's button
  file->addSeparator();
  // Ctrl+Q everywhere: QKeySequence::Quit is empty on Windows and on the offscreen platform.
  file->addAction(tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(edit_history_->undoAction());
  edit->addAction(edit_history_->redoAction());
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  for (QAction* a : {start_, pause_, step_, stop_, reset_}) run->addAction(a);
  addViewAndHelpMenus({this, splitter_, tabs_, charts_, speed_, view_mode_});
}

void MainWindow::onProblemsChanged() {
  const QStringList& problems = model_->problems();
  if (problems.isEmpty()) {
    banner_->hide();
  } else {
    banner_->setProblems(problems);  // in words; the keys stay in its tooltip and the CLI
    banner_->show();
  }
  updateActions();
}

QString MainWindow::problemBannerText() const {
  return banner_->isVisible() ? banner_->fullText() : QString();
}

QString MainWindow::runNoticeText() const {
  return run_notice_->isVisible() ? run_notice_->text() : QString();
}

void MainWindow::markSetupUnmodified() {
  edit_history_->reset();
}

void MainWindow::startRun() {
  if (run_->active()) {
    if (run_->state() == EngineBridge::State::Paused) run_->togglePause();
    return;
  }
  beginRun(false);
}

void MainWindow::beginRun(bool paused) {
  views_->pullAll();  // what the panels show now, checked
  if (!model_->valid()) {
    showStatus(tr("Cannot start: %1").arg(model_->problems().front()), 10000);
    return;
  }
  const Scenario& sc = model_->scenario();
  const QString err = run_->start(sc, tool_bar_->speedFactor(), paused);
  if (!err.isEmpty()) {
    showStatus(tr("Cannot start: %1").arg(err), 10000);
    return;
  }
  frames_.restart();  // the redraw rate is reported over the run
  charts_->setMainHistory(&run_->history(), run_->mainLabel());
  charts_->setRegressorSize(run_->bridge().regressorSize());
  charts_->setCurrentLimit_A(sc.profile.drive.i_max_A);
  metrics_panel_->setCurrentLimit_A(sc.profile.drive.i_max_A);
  charts_->setSurfaceMarkers(run_->bridge().tsBound_s(), std::nullopt);
  charts_->setApproach(sc.run.start == StartMode::Approach ? std::optional(sc.run.approach_s)
                                                           : std::nullopt);
  charts_->setView(ChartsPanel::View::Follow);
  metrics_panel_->clear(tr("Running"));
  verdict_banner_->clear(true);
  showStatus(tr("Running. Space pauses, Esc stops."), 5000);
}

void MainWindow::singleStep() {
  if (!run_->active()) {
    // From rest: start a run paused at t = 0 and compute its first step.
    beginRun(true);
    if (!run_->active()) return;
  }
  run_->step();
}

void MainWindow::emergencyStop() {
  if (run_->emergencyStop()) showStatus(run_->stopNotice(), 0);
}

void MainWindow::resetRun() {
  run_->reset();
  charts_->setSurfaceMarkers(std::nullopt, std::nullopt);
  charts_->setApproach(std::nullopt);
  charts_->setView(ChartsPanel::View::Follow);
  charts_->markDirty();
  charts_->redraw(false);
  metrics_panel_->clear(tr("Ready"));
  verdict_banner_->clear(false);
  findChild<PreviousRunMark*>()->update();  // no run now: θd of the setup shown
  tool_bar_->clearTime();
  tool_bar_->showState(EngineBridge::State::Idle);
  updateActions();
  updateCompareTable();
}

void MainWindow::setSpeedFactor(double factor) {
  const int i = speed_->findData(factor);
  if (i >= 0) {
    if (kept_speed_index_ < 0) kept_speed_index_ = speed_->currentIndex();
    speed_->setCurrentIndex(i);
  } else {
    run_->setSpeed(factor);
  }
}

void MainWindow::setContinuous(bool continuous) {
  continuous_->setChecked(continuous);
}

void MainWindow::setDuration_s(double duration_s) {
  duration_->setValue(duration_s);
}

void MainWindow::onStateChanged(EngineBridge::State state) {
  processFrame();  // every row so far: the tool bar, metrics and status bar show one time
  const bool active = state == EngineBridge::State::Running || state == EngineBridge::State::Paused;
  profile_panel_->setEditable(!active);
  trajectory_panel_->setEditable(!active);
  edit_history_->setLocked(active);
  controller_panel_->setRunActive(active);
  tool_bar_->showState(state);
  if (state == EngineBridge::State::Running) {
    if (charts_->view() == ChartsPanel::View::Whole) charts_->setView(ChartsPanel::View::Follow);
  } else if (charts_->view() == ChartsPanel::View::Follow) {
    charts_->setView(ChartsPanel::View::Whole);
  }
  if (state == EngineBridge::State::Paused) {
    showStatus(pausedStatusText(history().empty() ? 0.0 : history().endTime_s()), 0);
  } else if (state == EngineBridge::State::Running) {
    showStatus(tr("Running. Space pauses, Esc stops."), 5000);
  }
  if (!active && state != EngineBridge::State::Idle) {
    if (const auto f = run_->bridge().fault()) {
      showStatus(QString::fromStdString(f->message()), 0);
    } else if (state == EngineBridge::State::Finished) {
      showStatus(tr("Run finished. Export it as CSV (Ctrl+E), or compare controllers."), 10000);
    }
    emit runEnded(state);
  }
  updateMetrics();
  updateActions();
  updateCompareTable();
}

void MainWindow::updateActions() {
  const EngineBridge::State s = run_->state();
  const bool valid = model_->valid();
  const bool has_run = run_->hasRun();
  tool_bar_->updateActions(s, valid, valid ? QString() : model_->problems().front(), has_run);
  files_->saveRunSessionAction()->setEnabled(has_run);
  files_->exportCsvAction()->setEnabled(has_run && s != EngineBridge::State::Running);
  const bool busy = run_->comparing();
  compare_panel_->setBusy(busy || !has_run, busy      ? tr("Computing the comparison run…")
                                            : has_run ? QString()
                                                      : tr("Start the main run first."));
}

void MainWindow::processFrame() {
  const bool new_rows = run_->drain();
  const bool has_run = run_->hasRun();
  if (new_rows) {
    const double t = history().endTime_s();
    tool_bar_->showTime(t, run_->runSettings());
    metrics_panel_->showTime(t);  // one time on screen: the tool bar's
  }
  EngineBridge& bridge = run_->bridge();
  charts_->setRunEvents(has_run ? bridge.appliedChanges() : std::vector<ControllerChange>{},
                        has_run && bridge.emergencyStopped()
                            ? std::optional<double>(bridge.simTime_s())
                            : std::nullopt,
                        has_run ? bridge.pushSpans() : std::vector<PushSpan>{});
  if (charts_->redraw(new_rows)) frames_.tick();
  // Metrics 5 times a second while running, at once otherwise (same time as the tool bar).
  const bool running = bridge.state() == EngineBridge::State::Running;
  if (new_rows && (metrics_clock_.elapsed() >= 200 || !running)) updateMetrics();
}

void MainWindow::refreshOverlays() {
  // The comparisons, then what the Leg tab replays when the charts do not draw it (a worst
  // case, a recording), dashed like a comparison (at most ChartsPanel::kMaxOverlays in all).
  QList<Overlay> overlays;
  for (const RunController::Comparison& c : run_->comparisons())
    overlays.append({c.history, c.label});
  if (const auto replayed = leg_panel_->chartOverlay()) overlays.append(*replayed);
  charts_->setOverlays(overlays);
  charts_->markDirty();
}

void MainWindow::updateMetrics() {
  metrics_clock_.restart();
  if (!run_->hasRun()) return;
  const EngineBridge& bridge = run_->bridge();
  const RunMetrics m = judgedMetrics(bridge);  // with an emergency stop in the verdict
  verdict_banner_->showVerdict(m.verdict, run_->mainLabel());
  QString status = RunToolBar::stateText(bridge.state());
  if (const auto f = bridge.fault())
    status = QString::fromUtf8("⚠ ") + QString::fromStdString(f->message());
  metrics_panel_->showMetrics(m, history().empty() ? 0.0 : history().endTime_s(),
                              status + "  ·  " + run_->mainLabel());
  charts_->setSurfaceMarkers(bridge.tsBound_s(), m.reaching_time_s);
}

bool MainWindow::showTab(const QString& name) {
  const int i = kTabNames.indexOf(name);
  if (i < 0) return false;
  const int kept = kept_tab_ >= 0 ? kept_tab_ : tabs_->currentIndex();
  view_mode_->revealTab(i);
  tabs_->setCurrentIndex(i);
  kept_tab_ = kept;  // after the change, which clears it
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (options_.confirm_close && !files_->confirmClose()) {
    event->ignore();
    return;
  }
  frame_timer_.stop();
  run_->bridge().stop();  // joins the engine thread
  if (options_.remember_settings && options_.save_settings)
    saveWindowSettings({this, splitter_, tabs_, charts_, speed_},
                       kept_speed_index_ >= 0 ? kept_speed_index_ : speed_->currentIndex(),
                       kept_tab_ >= 0 ? kept_tab_ : tabs_->currentIndex());
  closeOwnedWindows(this);  // Quit closes the study results window too
  event->accept();
}

}  // namespace kjosim::ui
