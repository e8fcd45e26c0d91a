#include "kjosim/ui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFrame>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QLockFile>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "kjosim/ui/controller_panel.h"
#include "kjosim/ui/edit_history.h"
#include "kjosim/ui/field_form.h"
#include "kjosim/ui/metrics_panel.h"
#include "kjosim/ui/notice_strip.h"
#include "kjosim/ui/profile_panel.h"
#include "kjosim/ui/profile_store.h"
#include "kjosim/ui/run_controls_text.h"
#include "kjosim/ui/session_document.h"
#include "kjosim/ui/start_angle_default.h"
#include "kjosim/ui/toolbar_fitter.h"
#include "kjosim/ui/trajectory_panel.h"
#include "kjosim/ui/typing_guard.h"
#include "kjosim/ui/verdict_banner.h"

static void initKjosimResources() {
  Q_INIT_RESOURCE(kjosim);
}

namespace kjosim::ui {

namespace {

const QStringList kTabNames = {"patient", "exercise", "controller", "compare"};

QString stateText(EngineBridge::State s) {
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

}  // namespace

void installStyle() {
  initKjosimResources();
  QFile qss(":/kjosim/style.qss");
  if (qss.open(QIODevice::ReadOnly)) qApp->setStyleSheet(QString::fromUtf8(qss.readAll()));
  qApp->setWindowIcon(QIcon(":/kjosim/icons/kjosim.png"));
}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setObjectName("mainWindow");
  if (options_.recordings_dir.isEmpty())
    options_.recordings_dir = QDir::tempPath() + "/kjosim-recordings";
  // Both buffers at their full size up front (about 20 MB): growing them during a fast run
  // costs page faults of tens of milliseconds in the UI thread.
  history_.reserve(RunHistory::kDefaultRecentRows);
  drained_.reserve(bridge_.samples().capacity());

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
  recovery_bar_ = new QFrame(central);
  recovery_bar_->setObjectName("recoveryBanner");
  auto* recovery_layout = new QHBoxLayout(recovery_bar_);
  recovery_layout->setContentsMargins(10, 4, 6, 4);
  recovery_label_ = new QLabel(recovery_bar_);
  recovery_label_->setWordWrap(true);
  recovery_keep_ = new QPushButton("Keep as CSV", recovery_bar_);
  recovery_keep_->setObjectName("recoveryKeep");
  auto* recovery_discard = new QPushButton("Discard", recovery_bar_);
  recovery_discard->setObjectName("recoveryDiscard");
  auto* recovery_save_as = new QPushButton(QString::fromUtf8("Save as…"), recovery_bar_);
  recovery_save_as->setObjectName("recoverySaveAs");
  auto* recovery_show = new QPushButton("Show in folder", recovery_bar_);
  recovery_show->setObjectName("recoveryShow");
  recovery_restore_ = new QPushButton("Restore setup", recovery_bar_);
  recovery_restore_->setObjectName("recoveryRestore");
  recovery_restore_->setToolTip("Load the patient, exercise and controller of the crashed run");
  recovery_layout->addWidget(recovery_label_, 1);
  for (QPushButton* b : {recovery_save_as, recovery_keep_, recovery_show, recovery_restore_})
    recovery_layout->addWidget(b);
  recovery_layout->addWidget(recovery_discard);
  connect(recovery_save_as, &QPushButton::clicked, this, [this] {
    if (interrupted_.isEmpty()) return;
    const PartialRecording& r = interrupted_.front();
    QString name = QStringList{r.patient, r.exercise, r.modified.toString("yyyy-MM-dd HHmm")}
                       .filter(QRegularExpression("\\S"))
                       .join(" - ");
    name.replace(QRegularExpression("[^\\w ().,-]"), "_");
    const QString path = QFileDialog::getSaveFileName(this, "Save the recovered recording",
                                                      name + ".csv", "CSV (*.csv)");
    QString error;
    if (path.isEmpty()) return;
    if (!saveInterruptedRecordingAs(r, path, &error)) {
      QMessageBox::warning(this, "Not saved", error);
      return;
    }
    statusBar()->showMessage("Recovered recording saved as " + path, 15000);
    interrupted_.removeFirst();
    showNextRecovery();
  });
  connect(recovery_show, &QPushButton::clicked, this, [this] {
    if (!interrupted_.isEmpty())
      QDesktopServices::openUrl(
          QUrl::fromLocalFile(QFileInfo(interrupted_.front().path).absolutePath()));
  });
  connect(recovery_restore_, &QPushButton::clicked, this, [this] {
    if (interrupted_.isEmpty() || bridge_.runActive()) return;
    Problems problems;
    const auto sc =
        loadSession(interrupted_.front().session_path.toStdString(), options_.dirs, problems);
    if (!sc) {
      QMessageBox::warning(this, "Setup not restored",
                           problems.empty() ? QString("unreadable")
                                            : QString::fromStdString(problems.front().str()));
      return;
    }
    setScenario(*sc, "Restored from the interrupted session (use Save as to keep the profile)");
    statusBar()->showMessage("The setup of the interrupted run is restored (Ctrl+Z undoes it).",
                             10000);
  });
  recovery_bar_->hide();
  notices->addNotice(recovery_bar_);
  connect(recovery_keep_, &QPushButton::clicked, this, [this] {
    QString kept, error;
    if (keepInterruptedRecording(&kept, &error)) {
      statusBar()->showMessage("Recovered recording kept as " + kept, 15000);
    } else {
      statusBar()->showMessage("Not kept: " + error, 15000);
    }
  });
  connect(recovery_discard, &QPushButton::clicked, this, [this] {
    QString error;
    if (!discardInterruptedRecording(&error)) statusBar()->showMessage("Not deleted: " + error);
  });

  splitter_ = new QSplitter(Qt::Horizontal, central);
  splitter_->setChildrenCollapsible(false);
  tabs_ = new QTabWidget(splitter_);
  tabs_->setObjectName("setupTabs");
  profile_panel_ = new ProfilePanel(options_.dirs, tabs_);
  trajectory_panel_ = new TrajectoryPanel(options_.dirs, tabs_);
  controller_panel_ = new ControllerPanel(tabs_);
  new StartAngleDefault(trajectory_panel_, controller_panel_->runForm());
  compare_panel_ = new ComparePanel(tabs_);
  tabs_->addTab(profile_panel_, "1  Patient");
  tabs_->addTab(trajectory_panel_, "2  Exercise");
  tabs_->addTab(controller_panel_, "3  Controller");
  tabs_->addTab(compare_panel_, "Compare");
  tabs_->setMinimumWidth(390);

  charts_ = new ChartsPanel(splitter_);
  metrics_panel_ = new MetricsPanel(charts_);
  charts_->setSideWidget(metrics_panel_);
  charts_->setMainHistory(&history_, "main");
  splitter_->addWidget(tabs_);
  splitter_->addWidget(charts_);
  splitter_->setStretchFactor(0, 0);
  splitter_->setStretchFactor(1, 1);
  splitter_->setSizes({460, 1200});
  central_layout->addWidget(splitter_, 1);
  setCentralWidget(central);

  new TypingGuard(this);  // Space, F, W go to the focused field, not to the shortcuts
  buildActions();
  buildToolBar();
  edit_history_ = new EditHistory(profile_panel_, trajectory_panel_, controller_panel_, duration_,
                                  continuous_, this);
  document_ = new SessionDocument(this, options_.remember_settings, this);
  connect(edit_history_, &EditHistory::restored, this, &MainWindow::validate);
  connect(edit_history_, &EditHistory::modifiedChanged, document_, &SessionDocument::setModified);
  connect(
      document_, &SessionDocument::openRecent, this,
      [this](SessionDocument::Kind k, const QString& p) { openRecent(static_cast<int>(k), p); });
  connect(profile_panel_, &ProfilePanel::profileChosen, this,
          [this](const QString& p) { document_->addRecent(SessionDocument::Kind::Profile, p); });
  connect(trajectory_panel_, &TrajectoryPanel::fileLoaded, this,
          [this](const QString& p) { document_->addRecent(SessionDocument::Kind::Exercise, p); });
  buildMenus();
  state_label_->setText(stateText(EngineBridge::State::Idle));
  statusBar()->showMessage("Pick a patient, shape the exercise, press Start (Space).");

  connect(&bridge_, &EngineBridge::stateChanged, this, &MainWindow::onStateChanged);
  connect(&bridge_, &EngineBridge::controllerParamsApplied, this,
          [this](const QString& reason, double t_s) {
            if (reason.isEmpty()) {
              controller_panel_->setLiveNote(
                  QString("Applied to the running session at t = %1 s.").arg(t_s, 0, 'f', 3),
                  false);
            } else {
              controller_panel_->setLiveNote("Not applied to the running session: " + reason +
                                                 ". It will be used at the next Start.",
                                             true);
            }
          });
  connect(controller_panel_, &ControllerPanel::changesCommitted, &bridge_,
          &EngineBridge::requestControllerChanges);
  connect(&compare_runner_, &CompareRunner::finished, this, &MainWindow::onComparisonFinished);
  connect(profile_panel_, &ProfilePanel::changed, this, &MainWindow::validate);
  connect(profile_panel_, &ProfilePanel::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(trajectory_panel_, &TrajectoryPanel::changed, this, &MainWindow::validate);
  connect(trajectory_panel_, &TrajectoryPanel::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(controller_panel_, &ControllerPanel::controllerEdited, this,
          &MainWindow::onControllerEdited);
  connect(controller_panel_, &ControllerPanel::runSettingsEdited, this, &MainWindow::validate);
  connect(compare_panel_, &ComparePanel::compareRequested, this, &MainWindow::requestComparison);
  connect(compare_panel_, &ComparePanel::clearRequested, this, &MainWindow::clearComparisons);
  connect(charts_, &ChartsPanel::exportChartRequested, this, [this](ChartId id) {
    const QString path =
        QFileDialog::getSaveFileName(this, "Save chart as PNG", "chart.png", "PNG image (*.png)");
    if (!path.isEmpty() && !exportChartPng(id, path))
      QMessageBox::warning(this, "Not saved", "Could not write " + path);
  });

  frame_timer_.setInterval(kFrameInterval_ms);
  frame_timer_.setTimerType(Qt::PreciseTimer);  // a coarse timer drifts to ~23 Hz
  connect(&frame_timer_, &QTimer::timeout, this, &MainWindow::processFrame);
  frame_timer_.start();
  frame_clock_.start();
  metrics_clock_.start();

  if (options_.remember_settings) restoreSettings();
  validate();
  updateActions();
  updateCompareTable();
  interrupted_ = findInterruptedRecordings(options_.recordings_dir);
  showNextRecovery();
  markSetupUnmodified();
}

MainWindow::~MainWindow() {
  bridge_.stop();
  removeRecording();
}

// ---------------------------------------------------------------------------------------------
void MainWindow::buildActions() {
  QStyle* st = style();
  start_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), "Start", this);
  start_->setToolTip("Start the run (Space)");
  pause_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), "Pause", this);
  pause_->setToolTip("Pause / resume (Space)");
  step_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), "Step", this);
  step_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Right));  // never a single printable key
  step_->setToolTip(QString::fromUtf8("Compute a single control step while paused (Ctrl+→)"));
  stop_ = new QAction(st->standardIcon(QStyle::SP_MediaStop), "STOP", this);
  stop_->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_F12)});
  stop_->setToolTip("Emergency stop: end the run now (Esc)");
  reset_ = new QAction(st->standardIcon(QStyle::SP_BrowserReload), "Reset", this);
  reset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reset_->setToolTip("Clear the charts and return to t = 0 (Ctrl+R)");
  // Space starts, pauses and resumes, unless the focus is on a field or control (TypingGuard).
  auto* space = new QAction(this);
  space->setShortcut(QKeySequence(Qt::Key_Space));
  addAction(space);
  connect(space, &QAction::triggered, this, [this] {
    if (bridge_.runActive()) {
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

  open_session_ = new QAction(QString::fromUtf8("Open session…"), this);
  open_session_->setShortcut(QKeySequence::Open);
  save_session_ = new QAction(QString::fromUtf8("Save session…"), this);
  save_session_->setShortcut(QKeySequence::Save);
  export_csv_ = new QAction(QString::fromUtf8("Export run as CSV…"), this);
  export_csv_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  export_png_ = new QAction(QString::fromUtf8("Export charts as PNG…"), this);
  save_run_session_ = new QAction(QString::fromUtf8("Save run as session…"), this);
  connect(save_run_session_, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, "Save run as session", "run.json", "Session (*.json)");
    QString error;
    if (!path.isEmpty() && !saveRunAsSession(path, &error))
      QMessageBox::warning(this, "Session not saved", error);
  });
  connect(open_session_, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, "Open session", QString(), "Session (*.json)");
    QString error;
    if (!path.isEmpty() && !loadSessionFile(path, &error))
      QMessageBox::warning(this, "Session not loaded", error);
  });
  // Save writes the session's own file when there is one; Save as always asks for a name.
  save_session_as_ = new QAction(QString::fromUtf8("Save session as…"), this);
  save_session_as_->setShortcut(QKeySequence::SaveAs);
  for (QAction* a : {save_session_, save_session_as_}) {
    connect(a, &QAction::triggered, this, [this, as = a == save_session_as_] {
      const QString path = !as && !document_->file().isEmpty()
                               ? document_->file()
                               : QFileDialog::getSaveFileName(this, "Save session", "session.json",
                                                              "Session (*.json)");
      QString error;
      if (!path.isEmpty() && !saveSessionFile(path, &error))
        QMessageBox::warning(this, "Session not saved", error);
    });
  }
  connect(export_csv_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(  // the GUI shows degrees, the CSV is SI
        this, "Export run (SI units: angles in rad, velocities in rad/s)", "run.csv",
        "CSV, SI units: angles in rad (*.csv)");
    QString error;
    if (!path.isEmpty() && !exportCsv(path, &error))
      QMessageBox::warning(this, "Not exported", error);
  });
  connect(export_png_, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, "Export charts", "charts.png", "PNG image (*.png)");
    if (!path.isEmpty() && !exportAllChartsPng(path))
      QMessageBox::warning(this, "Not exported", "Could not write " + path);
  });
}

void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar("Run");
  bar->setObjectName("runToolBar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->setIconSize(QSize(20, 20));
  bar->addAction(start_);
  bar->addAction(pause_);
  bar->addAction(step_);
  bar->addWidget(new QLabel(" ", bar));
  stop_button_ = new QToolButton(bar);
  stop_button_->setDefaultAction(stop_);
  stop_button_->setObjectName("emergencyStop");
  stop_button_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addWidget(stop_button_);
  bar->addAction(reset_);
  bar->addSeparator();

  auto* speed_label = new QLabel(" Speed ", bar);
  speed_label->setProperty("compactHide", true);  // ToolBarFitter hides it on a narrow window
  speed_ = new QComboBox(bar);
  for (const auto& [text, factor] : std::initializer_list<std::pair<const char*, double>>{
           {"0.1×", 0.1}, {"0.5×", 0.5}, {"1×", 1.0}, {"2×", 2.0}, {"10×", 10.0}, {"max", 0.0}}) {
    speed_->addItem(QString::fromUtf8(text), factor);
  }
  speed_->setCurrentIndex(2);
  speed_->setToolTip("Simulated seconds per wall-clock second; max = as fast as the computer can");
  speed_label->setBuddy(speed_);
  bar->addWidget(speed_label);
  bar->addWidget(speed_);
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this] { bridge_.setSpeed(speed_->currentData().toDouble()); });

  auto* duration_label = new QLabel("  Duration ", bar);
  duration_label->setProperty("compactHide", true);
  duration_ = new QDoubleSpinBox(bar);
  duration_->setRange(0.1, 86400.0);
  duration_->setDecimals(1);
  duration_->setSuffix(" s");
  duration_->setValue(RunSettings{}.duration_s);
  duration_->setToolTip("Simulated time of a fixed-length run");
  duration_label->setBuddy(duration_);
  continuous_ = new QCheckBox("Continuous", bar);
  continuous_->setToolTip("Run until stopped");
  bar->addWidget(duration_label);
  bar->addWidget(duration_);
  bar->addWidget(continuous_);
  connect(duration_, &QDoubleSpinBox::valueChanged, this, &MainWindow::validate);
  connect(continuous_, &QCheckBox::toggled, this, [this](bool on) {
    duration_->setEnabled(!on);
    validate();
  });
  bar->addSeparator();
  time_label_ = new QLabel(bar);
  time_label_->setObjectName("simTime");
  // Fixed size: a label whose size can change re-lays out the whole window on every setText.
  time_label_->ensurePolished();  // the style sheet's monospace font, before measuring
  time_label_->setFixedSize(
      time_label_->fontMetrics().horizontalAdvance("t = 00000.000 / 00000.0 s") + 24,
      time_label_->fontMetrics().height() + 8);
  time_label_->setToolTip("Simulated time of the run");
  bar->addWidget(time_label_);
  state_label_ = new QLabel(bar);
  state_label_->setObjectName("stateChip");
  fixRunToolBarWidths(bar, pause_, state_label_);  // Pause <-> Resume never shifts the bar
  bar->addWidget(state_label_);
  time_label_->setText("t = 0.000 s");
  new ToolBarFitter(bar);  // icon-only buttons, then the overflow, on a narrow window
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction(open_session_);
  file->addAction(save_session_);
  file->addAction(save_session_as_);
  file->addAction(save_run_session_);
  file->addMenu(document_->recentMenu());
  file->addSeparator();
  file->addAction(export_csv_);
  file->addAction(export_png_);
  file->addSeparator();
  file->addAction("Quit", QKeySequence::Quit, this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu("&Edit");
  edit->addAction(edit_history_->undoAction());
  edit->addAction(edit_history_->redoAction());
  QMenu* run = menuBar()->addMenu("&Run");
  for (QAction* a : {start_, pause_, step_, stop_, reset_}) run->addAction(a);
  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("Follow live", QKeySequence(Qt::Key_F), this,
                  [this] { charts_->setView(ChartsPanel::View::Follow); });
  view->addAction("Whole run", QKeySequence(Qt::Key_W), this,
                  [this] { charts_->setView(ChartsPanel::View::Whole); });
  view->addSeparator();
  for (int i = 0; i < kTabNames.size(); ++i) {
    view->addAction(tabs_->tabText(i).trimmed(), QKeySequence(Qt::ALT | (Qt::Key_1 + i)), this,
                    [this, i] { tabs_->setCurrentIndex(i); });
  }
  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("Keyboard shortcuts", this, [this] {
    QMessageBox::information(this, "Keyboard shortcuts", shortcutHelpText());
  });
  help->addAction("About KJO Sim", this, [this] {
    QMessageBox::about(this, "About KJO Sim",
                       "KJO Sim 0.1 — a simulator of a powered knee-joint orthosis with the "
                       "fast finite-time fractional-order adaptive sliding-mode controller "
                       "(Azizi et al., Mathematics 2023, 11(21), 4511).\n\nFor training and "
                       "research; not a medical device.");
  });
}

// ---------------------------------------------------------------------------------------------
Scenario MainWindow::scenario() const {
  Scenario sc;
  sc.profile = profile_panel_->profile();
  sc.trajectory = trajectory_panel_->spec();
  sc.controller = controller_panel_->params();
  RunSettings run;
  run.duration_s = duration_->value();
  run.continuous = continuous_->isChecked();
  sc.run = controller_panel_->runSettings(run);
  sc.controller_changes = schedule_;  // a loaded session's changes replay with every Start
  return sc;
}

void MainWindow::validate() {
  if (validating_) return;
  validating_ = true;
  const Scenario sc = scenario();
  trajectory_panel_->setCheckContext(sc.profile.limits, sc.run.duration_s, sc.run.continuous);

  QStringList field_problems;
  for (const QString& p : profile_panel_->problems()) field_problems << "profile." + p;
  for (const QString& p : trajectory_panel_->problems()) field_problems << "trajectory." + p;
  field_problems << controller_panel_->problems();
  const FieldProblems engine_problems = checkScenario(sc);
  QStringList all = field_problems;
  for (const FieldProblem& problem : engine_problems) {
    const QString p = QString::fromStdString(problem.str());
    const QString section = QString::fromStdString(problem.section());
    const bool section_has_field_problem =
        std::any_of(field_problems.begin(), field_problems.end(),
                    [&](const QString& f) { return f.startsWith(section + "."); });
    if (!all.contains(p) && !section_has_field_problem) all << p;
  }
  problems_ = all;

  profile_panel_->setExternalProblems(problemsUnder(engine_problems, "profile"));
  controller_panel_->setExternalProblems(problemsUnder(engine_problems, "controller"),
                                         problemsUnder(engine_problems, "run"));
  trajectory_panel_->setExternalProblems(problemsUnder(engine_problems, "trajectory"));

  if (problems_.isEmpty()) {
    banner_->hide();
    controller_panel_->setTsBound(reachingTimeBound(sc));  // runs the first control steps
  } else {
    banner_->setProblems(problems_);  // in words; the keys stay in its tooltip and the CLI
    banner_->show();
    controller_panel_->setTsBound({{}, 0.0, 0.0, "n/a: shown once the scenario is valid"});
  }
  validating_ = false;
  updateActions();
}

QString MainWindow::problemBannerText() const {
  return banner_->isVisible() ? banner_->fullText() : QString();
}

QString MainWindow::runNoticeText() const {
  return run_notice_->isVisible() ? run_notice_->text() : QString();
}

void MainWindow::updateRunNotice() {
  QStringList parts;
  for (const QString& p : {stop_notice_, lag_notice_}) {
    if (!p.isEmpty()) parts << p;
  }
  const QString text = parts.join("\n");
  if (text == run_notice_->text() && run_notice_->isVisible() == !text.isEmpty()) return;
  run_notice_->setText(text);
  run_notice_->setVisible(!text.isEmpty());
}

// --- recordings of an interrupted session --------------------------------------------------
QString MainWindow::recoveryBannerText() const {
  return interrupted_.isEmpty() ? QString() : recovery_label_->text();
}

void MainWindow::showNextRecovery() {
  if (interrupted_.isEmpty()) {
    recovery_bar_->hide();
    return;
  }
  const PartialRecording& r = interrupted_.front();
  QString text = QString("A recording from an interrupted session was found (%1, %2 rows): %3")
                     .arg(r.modified.toString("yyyy-MM-dd HH:mm"))
                     .arg(r.rows)
                     .arg(QFileInfo(r.path).fileName());
  if (!r.patient.isEmpty() || !r.exercise.isEmpty())
    text += QString::fromUtf8(" — patient “%1”, exercise “%2”").arg(r.patient, r.exercise);
  recovery_restore_->setVisible(!r.session_path.isEmpty());
  if (!r.has_header) text += QString::fromUtf8(" — not a readable recording (no CSV header)");
  recovery_label_->setText(text);
  recovery_keep_->setEnabled(r.has_header);
  recovery_bar_->show();
}

bool MainWindow::keepInterruptedRecording(QString* kept_path, QString* error) {
  if (interrupted_.isEmpty()) {
    if (error) *error = "No interrupted recording is pending.";
    return false;
  }
  const QString kept = kjosim::ui::keepInterruptedRecording(interrupted_.front(), error);
  if (kept.isEmpty()) return false;
  if (kept_path) *kept_path = kept;
  interrupted_.removeFirst();
  showNextRecovery();
  return true;
}

bool MainWindow::discardInterruptedRecording(QString* error) {
  if (interrupted_.isEmpty()) {
    if (error) *error = "No interrupted recording is pending.";
    return false;
  }
  if (!kjosim::ui::discardInterruptedRecording(interrupted_.front(), error)) return false;
  interrupted_.removeFirst();
  showNextRecovery();
  return true;
}

void MainWindow::setScenario(const Scenario& sc, const QString& origin) {
  validating_ = true;  // one validation at the end, not one per panel
  profile_panel_->setProfile(sc.profile, {}, origin);
  trajectory_panel_->setSpec(sc.trajectory);
  controller_panel_->setParams(sc.controller);
  controller_panel_->setRunSettings(sc.run);
  duration_->setValue(sc.run.duration_s);
  continuous_->setChecked(sc.run.continuous);
  schedule_ = sc.controller_changes;
  validating_ = false;
  validate();
}

void MainWindow::markSetupUnmodified() {
  edit_history_->reset();
}

void MainWindow::openRecent(int kind, const QString& path) {
  QString error;
  bool ok = false;
  if (static_cast<SessionDocument::Kind>(kind) == SessionDocument::Kind::Session) {
    ok = loadSessionFile(path, &error);
  } else if (bridge_.runActive()) {
    error = "A run is active: stop it to change the patient or the exercise.";
  } else if (static_cast<SessionDocument::Kind>(kind) == SessionDocument::Kind::Profile) {
    ok = selectProfile(path, &error);
  } else {
    ok = loadTrajectoryFile(path, &error);
  }
  if (!ok) QMessageBox::warning(this, "Not opened", error);
}

bool MainWindow::selectProfile(const QString& name_or_path, QString* error) {
  if (profile_panel_->selectProfile(name_or_path)) {
    document_->addRecent(SessionDocument::Kind::Profile, profile_panel_->currentPath());
    return true;
  }
  Problems problems;
  std::string resolved;
  const auto p = resolveProfile(name_or_path.toStdString(), options_.dirs, problems, &resolved);
  if (!p) {
    if (error)
      *error = problems.empty() ? "unknown profile " + name_or_path
                                : QString::fromStdString(problems.front().str());
    return false;
  }
  profile_panel_->setProfile(*p, QString::fromStdString(resolved),
                             "Profile file: " + QString::fromStdString(resolved));
  document_->addRecent(SessionDocument::Kind::Profile, QString::fromStdString(resolved));
  return true;
}

bool MainWindow::loadTrajectoryFile(const QString& path, QString* error) {
  const QString err = trajectory_panel_->loadFile(path);
  if (error) *error = err;
  return err.isEmpty();
}

bool MainWindow::loadSessionFile(const QString& path, QString* error) {
  Problems problems;
  const auto sc = loadSession(path.toStdString(), options_.dirs, problems);
  if (!sc) {
    QStringList lines;
    for (const auto& p : problems) lines << QString::fromStdString(p.str());
    if (error) *error = lines.join("\n");
    return false;
  }
  setScenario(*sc, "From session " + path + " (use Save as to keep the profile)");
  markSetupUnmodified();
  document_->setFile(path);
  document_->addRecent(SessionDocument::Kind::Session, path);
  statusBar()->showMessage("Session loaded: " + path, 8000);
  return true;
}

bool MainWindow::saveSessionFile(const QString& path, QString* error) {
  if (!problems_.isEmpty()) {
    if (error) *error = "Not saved: the scenario is not valid (" + problems_.front() + ")";
    return false;
  }
  if (!writeFileMakingDirs(path, QByteArray::fromStdString(sessionToJson(scenario())), error))
    return false;
  edit_history_->markSaved();
  document_->setFile(path);
  document_->addRecent(SessionDocument::Kind::Session, path);
  statusBar()->showMessage("Session saved: " + path + "  (kjosim-cli run --session accepts it)",
                           8000);
  return true;
}

bool MainWindow::saveRunAsSession(const QString& path, QString* error) {
  if (!has_run_ && error) *error = "There is no run to save yet.";
  const Scenario sc = bridge_.runAsScenario();  // its start + every change applied in it
  return has_run_ && writeFileMakingDirs(path, QByteArray::fromStdString(sessionToJson(sc)), error);
}

// ---------------------------------------------------------------------------------------------
QString MainWindow::newRecordingPath() {
  QDir().mkpath(options_.recordings_dir);
  return options_.recordings_dir + "/run-" +
         QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz") + ".csv";
}

void MainWindow::removeRecording() {
  if (recording_.isEmpty()) return;
  for (const QString& f : {recording_, recording_ + ".partial", recording_ + ".aborted",
                           recordingSessionPath(recording_)})
    QFile::remove(f);
  recording_lock_.reset();  // unlocks and removes the lock file
  recording_.clear();
}

void MainWindow::startRun() {
  if (bridge_.runActive()) {
    if (bridge_.state() == EngineBridge::State::Paused) bridge_.resume();
    return;
  }
  beginRun(false);
}

void MainWindow::beginRun(bool paused) {
  validate();
  if (!problems_.isEmpty()) {
    statusBar()->showMessage("Cannot start: " + problems_.front(), 10000);
    return;
  }
  const Scenario sc = scenario();
  bridge_.stop();  // joins a previous, finished run
  removeRecording();
  history_.clear();
  drained_.clear();
  clearComparisons();
  recording_ = newRecordingPath();
  // Marks the recording as owned by a live process, so another instance's startup does not
  // offer it for recovery. Best effort: without the lock the run still records.
  recording_lock_ = std::make_unique<QLockFile>(recordingLockPath(recording_));
  recording_lock_->setStaleLockTime(0);  // stale only when its process is gone
  if (!recording_lock_->tryLock(0)) recording_lock_.reset();
  stop_notice_.clear();
  lag_notice_.clear();
  updateRunNotice();
  bridge_.setSpeed(speed_->currentData().toDouble());
  // The setup beside the recording: a crash leaves both, and the recovery names and restores it.
  writeFileMakingDirs(recordingSessionPath(recording_),
                      QByteArray::fromStdString(sessionToJson(sc)), nullptr);
  const QString err = bridge_.start(sc, recording_, paused);
  if (!err.isEmpty()) {
    recording_lock_.reset();
    recording_.clear();
    statusBar()->showMessage("Cannot start: " + err, 10000);
    return;
  }
  has_run_ = true;
  run_settings_ = sc.run;
  frames_drawn_ = 0;  // the redraw rate is reported over the run
  frame_clock_.restart();
  main_label_ = controllerLabel(sc.controller);
  charts_->setMainHistory(&history_, main_label_);
  charts_->setRegressorSize(bridge_.regressorSize());
  charts_->setCurrentLimit_A(sc.profile.drive.i_max_A);
  charts_->setSurfaceMarkers(bridge_.tsBound_s(), std::nullopt);
  charts_->setView(ChartsPanel::View::Follow);
  metrics_panel_->clear("Running");
  verdict_banner_->clear(true);
  statusBar()->showMessage("Running. Space pauses, Esc stops.", 5000);
}

void MainWindow::togglePause() {
  switch (bridge_.state()) {
    case EngineBridge::State::Running:
      bridge_.pause();
      break;
    case EngineBridge::State::Paused:
      bridge_.resume();
      break;
    default:
      break;
  }
}

void MainWindow::singleStep() {
  if (!bridge_.runActive()) {
    // From rest: start a run paused at t = 0 and compute its first step.
    beginRun(true);
    if (!bridge_.runActive()) return;
  }
  bridge_.step(1);
}

void MainWindow::emergencyStop() {
  if (!bridge_.runActive()) return;
  bridge_.stop();  // joined: the last row (current 0 A at the stop time) is in the ring
  stop_notice_ = QString("Emergency stop at t = %1 s: motor current set to 0 A")
                     .arg(bridge_.simTime_s(), 0, 'f', 3);
  lag_notice_.clear();
  updateRunNotice();
  onStateChanged(bridge_.state());  // draws the last rows, the drop to 0 A included
  statusBar()->showMessage(stop_notice_, 0);
}

void MainWindow::resetRun() {
  bridge_.stop();
  removeRecording();
  history_.clear();
  drained_.clear();
  clearComparisons();
  bridge_.samples().clear();
  has_run_ = false;
  shown_state_ = EngineBridge::State::Idle;
  stop_notice_.clear();
  lag_notice_.clear();
  updateRunNotice();
  charts_->setSurfaceMarkers(std::nullopt, std::nullopt);
  charts_->setView(ChartsPanel::View::Follow);
  charts_->markDirty();
  charts_->redraw(false);
  metrics_panel_->clear("Ready");
  verdict_banner_->clear(false);
  time_label_->setText("t = 0.000 s");
  state_label_->setText(stateText(EngineBridge::State::Idle));
  updateActions();
  updateCompareTable();
}

void MainWindow::setSpeedFactor(double factor) {
  const int i = speed_->findData(factor);
  if (i >= 0) {
    speed_->setCurrentIndex(i);
  } else {
    bridge_.setSpeed(factor);
  }
}

void MainWindow::setContinuous(bool continuous) {
  continuous_->setChecked(continuous);
}
void MainWindow::setDuration_s(double duration_s) {
  duration_->setValue(duration_s);
}

void MainWindow::onControllerEdited() {
  validate();  // live changes wait for Enter / focus-out / Apply (ControllerPanel)
}

void MainWindow::onStateChanged(EngineBridge::State) {
  // The bridge's state now, not the one queued with the signal: a stop handled directly makes
  // older queued notifications no-ops.
  const EngineBridge::State state = bridge_.state();
  if (state == shown_state_) return;
  shown_state_ = state;
  processFrame();  // every row so far: the tool bar, metrics and status bar show one time
  const bool active = state == EngineBridge::State::Running || state == EngineBridge::State::Paused;
  profile_panel_->setEditable(!active);
  trajectory_panel_->setEditable(!active);
  edit_history_->setLocked(active);
  controller_panel_->setRunActive(active);
  state_label_->setText(stateText(state) + (state == EngineBridge::State::Running
                                                ? " " + speed_->currentText()
                                                : QString()));
  state_label_->setProperty("state", stateText(state));
  state_label_->style()->unpolish(state_label_);
  state_label_->style()->polish(state_label_);
  if (state == EngineBridge::State::Running) {
    if (charts_->view() == ChartsPanel::View::Whole) charts_->setView(ChartsPanel::View::Follow);
  } else if (charts_->view() == ChartsPanel::View::Follow) {
    charts_->setView(ChartsPanel::View::Whole);
  }
  if (state == EngineBridge::State::Paused) {
    statusBar()->showMessage(pausedStatusText(history_.empty() ? 0.0 : history_.endTime_s()));
  } else if (state == EngineBridge::State::Running) {
    statusBar()->showMessage("Running. Space pauses, Esc stops.", 5000);
  }
  if (!active && state != EngineBridge::State::Idle) {
    if (const auto f = bridge_.fault()) {
      statusBar()->showMessage(QString::fromStdString(f->message()), 0);
    } else if (state == EngineBridge::State::Finished) {
      statusBar()->showMessage("Run finished. Export it as CSV (Ctrl+E), or compare controllers.",
                               10000);
    }
    emit runEnded(state);
  }
  updateMetrics();
  updateActions();
  updateCompareTable();
}

void MainWindow::updateActions() {
  const EngineBridge::State s = bridge_.state();
  const bool active = s == EngineBridge::State::Running || s == EngineBridge::State::Paused;
  const bool valid = problems_.isEmpty();
  // One control per action: Start only starts; Pause/Resume is the one toggle of a running run.
  start_->setEnabled(!active && valid);
  start_->setToolTip(valid || active ? "Start a new run (Space)"
                                     : "Cannot start: " +
                                           (problems_.isEmpty() ? QString() : problems_.front()));
  pause_->setEnabled(active);
  pause_->setText(s == EngineBridge::State::Paused ? "Resume" : "Pause");
  pause_->setIcon(style()->standardIcon(s == EngineBridge::State::Paused ? QStyle::SP_MediaPlay
                                                                         : QStyle::SP_MediaPause));
  step_->setEnabled(s == EngineBridge::State::Paused || (!active && valid));
  save_run_session_->setEnabled(has_run_);
  stop_->setEnabled(active);
  reset_->setEnabled(!active && has_run_);
  export_csv_->setEnabled(has_run_ && s != EngineBridge::State::Running);
  duration_->setEnabled(!active && !continuous_->isChecked());
  continuous_->setEnabled(!active);
  const bool can_compare = has_run_ && !compare_runner_.busy();
  compare_panel_->setBusy(
      !can_compare, compare_runner_.busy() ? "Computing the comparison run…"
                    : has_run_
                        ? QString()
                        : "Run the main scenario first (Start): comparisons are drawn against it.");
}

double MainWindow::recentRedrawRate_Hz() const {
  // Frames drawn in the last ~5 s (at most the ring's length), over the time they spanned.
  const qint64 now = frame_clock_.elapsed();
  const long long n_max =
      std::min<long long>(frames_drawn_, static_cast<long long>(frame_times_ms_.size()));
  long long n = 0;
  qint64 oldest = now;
  for (long long k = 0; k < n_max; ++k) {
    const qint64 t =
        frame_times_ms_[static_cast<std::size_t>(frames_drawn_ - k) % frame_times_ms_.size()];
    if (now - t > 5000) break;
    oldest = t;
    ++n;
  }
  return n >= 5 && now > oldest
             ? (n - 1) * 1000.0 /
                   static_cast<double>(frame_times_ms_[static_cast<std::size_t>(frames_drawn_) %
                                                       frame_times_ms_.size()] -
                                       oldest)
             : 0.0;
}

void MainWindow::processFrame() {
  drained_.clear();
  bridge_.samples().popInto(drained_);
  for (const Sample& s : drained_) history_.append(s);
  const bool new_rows = !drained_.empty();
  if (new_rows) {
    const double t = history_.endTime_s();
    time_label_->setText(
        run_settings_.continuous
            ? QString("t = %1 s").arg(t, 0, 'f', 3)
            : QString("t = %1 / %2 s").arg(t, 0, 'f', 3).arg(run_settings_.duration_s, 0, 'f', 1));
    metrics_panel_->showTime(t);  // one time on screen: the tool bar's
  }
  charts_->setRunEvents(has_run_ ? bridge_.appliedChanges() : std::vector<ControllerChange>{},
                        has_run_ && bridge_.emergencyStopped()
                            ? std::optional<double>(bridge_.simTime_s())
                            : std::nullopt);
  if (charts_->redraw(new_rows)) {
    ++frames_drawn_;
    frame_times_ms_[static_cast<std::size_t>(frames_drawn_) % frame_times_ms_.size()] =
        frame_clock_.elapsed();
  }
  // Metrics 5 times a second while running, at once otherwise (same time as the tool bar).
  const bool running = bridge_.state() == EngineBridge::State::Running;
  if (new_rows && (metrics_clock_.elapsed() >= 200 || !running)) updateMetrics();

  // Falling behind wall-clock x speed: said while it lasts, with the speed achieved.
  QString lag;
  if (bridge_.state() == EngineBridge::State::Running && bridge_.fallingBehind()) {
    const double wanted = bridge_.speed();
    const QString achieved = QString::number(bridge_.achievedSpeed(), 'f', wanted < 1.0 ? 2 : 1);
    lag = wanted == 1.0 ? QString::fromUtf8("The simulation is running slower than real time (%1×)")
                              .arg(achieved)
                        : QString::fromUtf8("The simulation is running slower than %1× (%2×)")
                              .arg(wanted)
                              .arg(achieved);
  }
  if (lag != lag_notice_) {
    lag_notice_ = lag;
    updateRunNotice();
  }
}

void MainWindow::updateMetrics() {
  metrics_clock_.restart();
  if (!has_run_) return;
  const RunMetrics m = judgedMetrics(bridge_);  // with an emergency stop in the verdict
  verdict_banner_->showVerdict(m.verdict, main_label_);
  QString status = stateText(bridge_.state());
  if (const auto f = bridge_.fault())
    status = QString::fromUtf8("⚠ ") + QString::fromStdString(f->message());
  metrics_panel_->showMetrics(m, history_.empty() ? 0.0 : history_.endTime_s(),
                              status + "  ·  " + main_label_);
  charts_->setSurfaceMarkers(bridge_.tsBound_s(), m.reaching_time_s);
}

// ---------------------------------------------------------------------------------------------
void MainWindow::requestComparison(ControllerType type, SwitchingFunction switching) {
  if (!has_run_ || compare_runner_.busy()) return;
  Scenario sc = bridge_.scenario();  // what ran, with the gains in force
  sc.controller.type = type;
  sc.controller.switching = switching;
  if (sc.run.continuous || bridge_.state() == EngineBridge::State::Stopped ||
      bridge_.state() == EngineBridge::State::Faulted) {
    sc.run.duration_s = std::max(history_.endTime_s(), 1.0);  // as far as the main run got
  }
  sc.run.continuous = false;
  const QString label = controllerLabel(sc.controller);
  compare_runner_.run(sc, label);
  updateActions();
}

void MainWindow::onComparisonFinished() {
  auto result = compare_runner_.take();
  updateActions();
  if (!result) return;
  if (!result->error.isEmpty()) {
    statusBar()->showMessage("Comparison not run: " + result->error, 10000);
    return;
  }
  if (overlays_.size() >= ChartsPanel::kMaxOverlays) {
    overlays_.removeFirst();
    overlay_metrics_.removeFirst();
  }
  overlays_.append({result->history, result->label});
  overlay_metrics_.append(result->metrics);
  charts_->setOverlays(overlays_);
  charts_->setView(ChartsPanel::View::Whole);
  charts_->redraw(false);
  updateCompareTable();
  statusBar()->showMessage(
      "Comparison added: " + result->label +
          (result->fault ? " — " + QString::fromStdString(result->fault->message()) : QString()),
      10000);
  emit comparisonFinished(result->label);
}

void MainWindow::clearComparisons() {
  overlays_.clear();
  overlay_metrics_.clear();
  charts_->setOverlays(overlays_);
  updateCompareTable();
}

void MainWindow::updateCompareTable() {
  QList<QPair<QString, RunMetrics>> columns;
  if (has_run_) columns.append({main_label_ + " (main)", judgedMetrics(bridge_)});
  for (int i = 0; i < overlays_.size(); ++i)
    columns.append({overlays_[i].label, overlay_metrics_[i]});
  compare_panel_->setColumns(columns);
}

// ---------------------------------------------------------------------------------------------
bool MainWindow::exportCsv(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!has_run_) return fail("There is no run to export yet.");
  if (bridge_.state() == EngineBridge::State::Running) return fail("Pause or stop the run first.");
  const QString source = bridge_.recordingFile();
  if (source.isEmpty()) return fail("The recording is not available: " + bridge_.recordingError());
  QFile in(source);
  if (!in.open(QIODevice::ReadOnly)) return fail(source + ": " + in.errorString());
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly)) return fail(path + ": " + out.errorString());
  while (!in.atEnd()) {
    const QByteArray block = in.read(1 << 20);
    if (out.write(block) != block.size()) {
      out.cancelWriting();
      return fail(path + ": " + out.errorString());
    }
  }
  if (!out.commit()) return fail(path + ": " + out.errorString());
  statusBar()->showMessage("Exported the full-rate run (SI units, rad) to " + path, 8000);
  return true;
}

bool MainWindow::exportChartPng(ChartId id, const QString& path) {
  return saveWithVerdict(charts_->chartFrame(id)->grab(), has_run_ ? &bridge_ : nullptr,
                         main_label_, path);  // with its legend and the verdict band
}

bool MainWindow::exportAllChartsPng(const QString& path) {
  return saveWithVerdict(charts_->chartGrid()->grab(), has_run_ ? &bridge_ : nullptr, main_label_,
                         path);
}

bool MainWindow::showTab(const QString& name) {
  const int i = kTabNames.indexOf(name);
  if (i < 0) return false;
  tabs_->setCurrentIndex(i);
  return true;
}

// ---------------------------------------------------------------------------------------------
bool MainWindow::confirmClose() {
  edit_history_->flush();
  const bool paused = bridge_.state() == EngineBridge::State::Paused;
  switch (document_->askBeforeClose(paused, bridge_.simTime_s())) {
    case SessionDocument::CloseAnswer::Cancel:
      return false;
    case SessionDocument::CloseAnswer::Close:
      return true;
    case SessionDocument::CloseAnswer::Save:
      break;
  }
  QString path = document_->file();
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, "Save session", "session.json", "Session (*.json)");
  QString error;
  if (path.isEmpty()) return false;
  if (saveSessionFile(path, &error)) return true;
  QMessageBox::warning(this, "Session not saved", error);
  return false;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (options_.confirm_close && !confirmClose()) {
    event->ignore();
    return;
  }
  frame_timer_.stop();
  bridge_.stop();  // joins the engine thread
  if (options_.remember_settings) saveSettings();
  event->accept();
}

void MainWindow::saveSettings() {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("window/splitter", splitter_->saveState());
  s.setValue("window/tab", tabs_->currentIndex());
  s.setValue("charts/window_s", charts_->window_s());
  s.setValue("run/speed_index", speed_->currentIndex());
}

void MainWindow::restoreSettings() {
  QSettings s;
  if (s.contains("window/geometry")) {
    restoreGeometry(s.value("window/geometry").toByteArray());
  } else if (QScreen* screen = QApplication::primaryScreen()) {
    setGeometry(screen->availableGeometry());  // first start: the screen (also without a WM)
    first_start_ = true;
  }
  restoreState(s.value("window/state").toByteArray());
  if (s.contains("window/splitter"))
    splitter_->restoreState(s.value("window/splitter").toByteArray());
  tabs_->setCurrentIndex(s.value("window/tab", 0).toInt());
  charts_->setWindow_s(s.value("charts/window_s", 10.0).toDouble());
  speed_->setCurrentIndex(
      std::clamp(s.value("run/speed_index", 2).toInt(), 0, speed_->count() - 1));
}

}  // namespace kjosim::ui
