#include "ui/identify/identify_dialog.h"

#include <QDate>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/identify/identify_results.h"
#include "ui/identify/identify_runner.h"
#include "ui/identify/recording_picker.h"
#include "ui/identify/trace_points.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/profile_store.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/scenario_views.h"
#include "ui/widgets/live_chart.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

QDoubleSpinBox* timeSpin(QWidget* parent, const QString& name) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setDecimals(2);
  s->setSingleStep(0.5);
  s->setSuffix(" s");
  s->setKeyboardTracking(false);  // the window moves once the value is typed, not per digit
  s->setEnabled(false);
  return s;
}

/// The fitted profile's name: the base's, marked as identified once.
std::string identifiedName(const std::string& base) {
  const std::string mark = " (identified)";
  if (base.size() >= mark.size() && base.compare(base.size() - mark.size(), mark.size(), mark) == 0)
    return base;
  return base + mark;
}

}  // namespace

IdentifyDialog::IdentifyDialog(ScenarioModel* model, ScenarioViews* views, ProfilePanel* profile,
                               const ProfileDirs& dirs, QWidget* parent)
    : QDialog(parent), model_(model), views_(views), profile_(profile), dirs_(dirs) {
  setObjectName("identifyDialog");
  setWindowTitle(tr("Identify the patient's plant from a recording"));
  runner_ = new IdentifyRunner(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 8, 8, 8);
  layout->setSpacing(6);
  auto* intro = new QLabel(
      tr("From the device's log of the knee angle and the motor current while the relaxed "
         "patient's knee moves, the fit measures J, B, A and τg (docs/identification.md). Open "
         "a recording, pick the time window, press Fit."),
      this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  picker_ = new RecordingPicker(this);
  layout->addWidget(picker_);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->setChildrenCollapsible(false);
  // Left: the recording and the window to fit.
  auto* left = new QWidget(split);
  auto* left_layout = new QVBoxLayout(left);
  left_layout->setContentsMargins(0, 0, 4, 0);
  angle_chart_ = new LiveChart(tr("Knee angle"), QString::fromUtf8("θ [°]"), left);
  angle_chart_->setObjectName("recordingAngleChart");
  angle_trace_ =
      angle_chart_->addTrace(QString::fromUtf8("θ"), palette::kBlue, Qt::SolidLine, 1.2, false);
  current_chart_ = new LiveChart(tr("Motor current"), "i [A]", left);
  current_chart_->setObjectName("recordingCurrentChart");
  current_trace_ = current_chart_->addTrace("i", palette::kOrange, Qt::SolidLine, 1.2, false);
  for (LiveChart* c : {angle_chart_, current_chart_}) {
    c->setMinimumHeight(150);
    c->setToolTip(
        tr("Drag across the chart to pick the window to fit; double-click for all of it"));
    left_layout->addWidget(c, 1);
    connect(c, &LiveChart::zoomRequested, this, [this, c](double t0_s, double t1_s) {
      // A right-drag pans: it asks for the whole shown span moved, which is no window.
      const double shown_s = c->xMax() - c->xMin();
      if (std::fabs((t1_s - t0_s) - shown_s) <= 1e-9 * shown_s) return;
      setWindow(t0_s, t1_s);
    });
    connect(c, &LiveChart::resetViewRequested, this, [this] {
      if (recording_) setWindow(recording_->t_s.front(), recording_->t_s.back());
    });
  }
  auto* window_row = new QHBoxLayout();
  from_ = timeSpin(left, "fitFrom");
  to_ = timeSpin(left, "fitTo");
  auto* from_label = new QLabel(tr("Fit from"), left);
  auto* to_label = new QLabel(tr("to"), left);
  from_label->setBuddy(from_);
  to_label->setBuddy(to_);
  window_row->addWidget(from_label);
  window_row->addWidget(from_);
  window_row->addWidget(to_label);
  window_row->addWidget(to_);
  auto* drag_hint = new QLabel(tr("(or drag across a chart)"), left);
  drag_hint->setObjectName("hint");
  window_row->addWidget(drag_hint);
  window_row->addStretch(1);
  left_layout->addLayout(window_row);
  auto* fit_row = new QHBoxLayout();
  fit_ = new QPushButton(tr("&Fit"), left);
  fit_->setObjectName("fitButton");
  fit_->setMinimumWidth(110);
  fit_->setEnabled(false);
  cancel_ = new QPushButton(tr("Cancel"), left);
  cancel_->setObjectName("fitCancel");
  cancel_->hide();
  busy_bar_ = new QProgressBar(left);
  busy_bar_->setObjectName("fitProgress");
  busy_bar_->setRange(0, 0);  // the fit reports no steps: a busy bar
  busy_bar_->setTextVisible(false);
  busy_bar_->hide();
  busy_text_ = new QLabel(left);
  busy_text_->setObjectName("fitProgressText");
  fit_row->addWidget(fit_);
  fit_row->addWidget(cancel_);
  fit_row->addWidget(busy_bar_, 1);
  fit_row->addWidget(busy_text_);
  fit_row->addStretch(0);
  left_layout->addLayout(fit_row);

  // Right: the result (scrolls on a small screen).
  auto* scroll = new QScrollArea(split);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  results_ = new IdentifyResults(scroll);
  results_->setContentsMargins(4, 0, 0, 0);
  scroll->setWidget(results_);
  split->addWidget(left);
  split->addWidget(scroll);
  split->setStretchFactor(0, 4);
  split->setStretchFactor(1, 5);
  layout->addWidget(split, 1);

  // What the result offers, always in sight beside Close.
  auto* actions = new QHBoxLayout();
  save_ = new QPushButton(tr("&Save as profile…"), this);
  save_->setObjectName("identifySave");
  save_->setToolTip(tr("Write the session's profile with the estimates as its direct values"));
  use_ = new QPushButton(tr("&Use for this patient"), this);
  use_->setObjectName("identifyUse");
  use_->setToolTip("Put the estimates into the Patient tab (Edit > Undo takes them back)");
  action_note_ = new QLabel(this);
  action_note_->setObjectName("identifyNote");
  action_note_->setWordWrap(true);
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
  actions->addWidget(save_);
  actions->addWidget(use_);
  actions->addWidget(action_note_, 1);
  actions->addWidget(close);
  layout->addLayout(actions);

  connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(picker_, &RecordingPicker::recordingRead, this, &IdentifyDialog::showRecording);
  connect(from_, &QDoubleSpinBox::valueChanged, this, &IdentifyDialog::showWindow);
  connect(to_, &QDoubleSpinBox::valueChanged, this, &IdentifyDialog::showWindow);
  connect(fit_, &QPushButton::clicked, this, &IdentifyDialog::startFit);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    runner_->cancel();
    busy_text_->setText(tr("Cancelling…"));
  });
  connect(runner_, &IdentifyRunner::finished, this, &IdentifyDialog::onFinished);
  connect(save_, &QPushButton::clicked, this, &IdentifyDialog::saveAs);
  connect(use_, &QPushButton::clicked, this, &IdentifyDialog::useForPatient);
  connect(profile_, &ProfilePanel::editableChanged, this, &IdentifyDialog::updateButtons);
  // Enter in the recording's path opens it, never a button of the dialog (each would be the
  // dialog's default: Enter typed into the path would also have clicked Browse…).
  for (QPushButton* b : findChildren<QPushButton*>()) {
    b->setAutoDefault(false);
    b->setDefault(false);
  }
  quiet_.setSingleShot(true);
  connect(&quiet_, &QTimer::timeout, this, [this] {
    if (!runner_->busy()) return;
    cancel_->show();
    busy_bar_->show();
    busy_text_->setText(tr("Fitting…"));
  });

  if (const QScreen* screen = this->screen()) {
    const QRect avail = screen->availableGeometry();
    resize(std::min(1400, avail.width() - 40), std::min(900, avail.height() - 60));
  }
  updateButtons();
}

IdentifyDialog::~IdentifyDialog() = default;

void IdentifyDialog::showRecording(std::shared_ptr<const Recording> recording) {
  recording_ = std::move(recording);
  identified_.reset();
  results_->clear();
  action_note_->clear();
  const double t0 = recording_->t_s.front(), t1 = recording_->t_s.back();
  for (QDoubleSpinBox* s : {from_, to_}) {
    const QSignalBlocker block(s);
    s->setEnabled(true);
    s->setRange(t0, t1);
  }
  {
    const QSignalBlocker block_from(from_), block_to(to_);
    from_->setValue(t0);
    to_->setValue(t1);
  }
  for (LiveChart* c : {angle_chart_, current_chart_}) c->setXRange(t0, t1);
  const int columns = std::max(angle_chart_->plotColumns(), 400);
  const QList<QPointF> angle =
      tracePoints(recording_->t_s, recording_->theta_rad, t0, t1, columns, kRadToDeg);
  const QList<QPointF> current =
      tracePoints(recording_->t_s, recording_->current_A, t0, t1, columns);
  auto range = [](const QList<QPointF>& points) {
    double lo = points.isEmpty() ? 0.0 : points.front().y(), hi = lo;
    for (const QPointF& p : points) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
    return std::pair{lo, hi};
  };
  const auto [a_lo, a_hi] = range(angle);
  const auto [i_lo, i_hi] = range(current);
  angle_chart_->fitY(a_lo, a_hi, false, 10.0);
  current_chart_->fitY(i_lo, i_hi, true, 0.5);
  angle_chart_->setTracePoints(angle_trace_, angle);
  current_chart_->setTracePoints(current_trace_, current);
  showWindow();
  updateButtons();
}

void IdentifyDialog::setWindow(double t0_s, double t1_s) {
  if (!recording_) return;
  if (t1_s < t0_s) std::swap(t0_s, t1_s);
  const QSignalBlocker block_from(from_), block_to(to_);
  from_->setValue(t0_s);
  to_->setValue(t1_s);
  showWindow();
}

void IdentifyDialog::showWindow() {
  if (!recording_) return;
  const bool whole = from_->value() <= from_->minimum() && to_->value() >= to_->maximum();
  for (LiveChart* c : {angle_chart_, current_chart_}) {
    c->setBand(whole ? std::nullopt
                     : std::optional<std::pair<double, double>>({from_->value(), to_->value()}),
               tr("fit window"));
  }
  updateButtons();
}

void IdentifyDialog::startFit() {
  if (!recording_ || runner_->busy()) return;
  base_ = model_->scenario().profile;
  IdentifyOptions options = identifyOptionsFor(base_);
  // The window's ends only when they cut the recording: a fit from its start leaves out the
  // device's start-up approach (IdentifyOptions::startup_s), one from inside it does not.
  if (from_->value() > from_->minimum()) options.from_s = from_->value();
  if (to_->value() < to_->maximum()) options.to_s = to_->value();
  action_note_->clear();
  busy_text_->clear();
  if (!runner_->start(recording_, options)) return;
  quiet_.start(IdentifyRunner::kQuietFor);
  updateButtons();
}

void IdentifyDialog::onFinished(const IdentifyOutcome& outcome) {
  quiet_.stop();
  cancel_->hide();
  busy_bar_->hide();
  busy_text_->setText(QLocale().toString(runner_->elapsed_s(), 'f', 2) + " s");
  results_->showOutcome(outcome, base_);
  identified_.reset();
  if (outcome.fit && recording_) {
    const IdentificationRecord record =
        identificationRecord(*outcome.fit, *recording_, identifyOptionsFor(base_).km_Nm_per_A,
                             QDate::currentDate().toString(Qt::ISODate).toStdString());
    identified_ = identifiedProfile(base_, record);
    identified_->name = identifiedName(base_.name);
  }
  updateButtons();
  emit fitFinished();
}

void IdentifyDialog::useForPatient() {
  if (!identified_ || !profile_->isEditable()) return;
  Scenario sc = model_->scenario();
  sc.profile = *identified_;
  views_->show(sc, tr("Identified from the recording %1").arg(picker_->fileName()),
               tr("Use identified plant"));
  action_note_->setText(
      tr("The Patient tab now uses the identified plant. Edit > Undo takes it back."));
}

QString IdentifyDialog::saveIdentified(const QString& path) {
  if (!identified_) return tr("There is no fit to save.");
  QString error;
  if (!saveProfile(path, *identified_, dirs_, &error)) return error;
  return {};
}

void IdentifyDialog::saveAs() {
  if (!identified_) return;
  const QString suggested = uniqueUserProfilePath(dirs_, qs(identified_->name));
  const QString path = QFileDialog::getSaveFileName(this, tr("Save the identified profile"),
                                                    suggested, tr("Profiles (*.json)"));
  if (path.isEmpty()) return;
  const QString error = saveIdentified(path);
  if (!error.isEmpty()) {
    action_note_->setText(tr("Not saved: %1").arg(error));
    QMessageBox::warning(this, tr("Profile not saved"), error);
    return;
  }
  action_note_->setText(tr("Saved to %1").arg(path));
}

void IdentifyDialog::updateButtons() {
  const bool busy = runner_->busy();
  fit_->setEnabled(recording_ && !busy && to_->value() > from_->value());
  save_->setEnabled(identified_.has_value() && !busy);
  use_->setEnabled(identified_.has_value() && !busy && profile_->isEditable());
  use_->setToolTip(profile_->isEditable()
                       ? tr("Put the estimates into the Patient tab (Edit > Undo takes them back)")
                       : tr("A run is active: stop it to change the patient"));
}

}  // namespace kjosim::ui
