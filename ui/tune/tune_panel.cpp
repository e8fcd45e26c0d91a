#include "ui/tune/tune_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>

#include "engine/control/control_law.h"
#include "engine/control/controller_changes.h"
#include "engine/io/io.h"
#include "engine/study/study_presets.h"
#include "ui/run/compare.h"
#include "ui/run/run_controller.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/scenario_model.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/tune/tune_tables.h"
#include "ui/tune/tune_text.h"
#include "ui/tune/tuning_device_notice.h"
#include "ui/widgets/job_page.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

QString stageWords(const std::string& stage) {
  if (stage == "before")
    return QCoreApplication::translate("TunePanel", "checking the gains as they are");
  if (stage == "global") return QCoreApplication::translate("TunePanel", "global search");
  if (stage == "local") return QCoreApplication::translate("TunePanel", "local refinement");
  if (stage == "long session")
    return QCoreApplication::translate("TunePanel", "checking a long session");
  if (stage == "switching")
    return QCoreApplication::translate("TunePanel", "choosing a switching function that holds");
  if (stage == "done") return QCoreApplication::translate("TunePanel", "done");
  return qs(stage);
}

QString degrees(double v) {
  return localNumber(v, 'g', 3) + QString::fromUtf8("°");
}

constexpr long long kDefaultBudget = 600;  // the CLI's default
constexpr double kLongSession_s = 300.0;   // the long-session check

}  // namespace

TunePanel::TunePanel(ScenarioModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  setObjectName("tunePanel");
  runner_ = new TuneRunner(this);
  JobPage job(this);
  page_scroll_ = job.scroll();
  QWidget* page = job.page();
  back_ = new QPushButton(tr("‹ Gains"), page);
  back_->setObjectName("tuneBack");
  back_->setToolTip(tr("Back to the controller's gains (the tuning goes on meanwhile)"));
  job.addTitle(tr("Tune for this patient"), back_);
  intro_ = job.addText();

  job.layout()->addWidget(new QLabel(tr("<b>What is tuned</b>"), page));
  box_ = new TuneBoxEditor(page);
  job.layout()->addWidget(box_);
  reset_box_ = new QPushButton(tr("Default box"), page);
  reset_box_->setObjectName("tuneResetBox");
  reset_box_->setToolTip(
      tr("Every parameter ticked, with the tuner's default bounds for this law"));
  auto* reset_row = new QHBoxLayout();
  reset_row->addStretch(1);
  reset_row->addWidget(reset_box_);
  job.layout()->addLayout(reset_row);

  QFormLayout* form = job.addForm();
  target_ = new QLineEdit(localNumber(0.25), page);
  target_->setObjectName("tuneTarget");
  target_->setToolTip(
      tr("The search stops once a set tracks with this RMS error after start-up and keeps every "
         "limit with margin: a smaller error is more than the device's sensors can tell."));
  auto* target_row = new QHBoxLayout();
  target_row->addWidget(target_, 1);
  auto* target_unit = new QLabel(tr("° RMS after start-up"), page);
  target_unit->setWordWrap(true);  // a longer language's words wrap beside the box
  target_row->addWidget(target_unit, 1);
  form->addRow(tr("Target"), target_row);
  budget_ = new QSpinBox(page);
  budget_->setObjectName("tuneBudget");
  budget_->setRange(1, 100000);
  budget_->setValue(static_cast<int>(kDefaultBudget));
  budget_->setSuffix(tr(" candidates"));
  budget_->setToolTip(tr("At most this many gain sets are tried (each a few runs)"));
  form->addRow(tr("Budget"), budget_);
  variations_ = new QComboBox(page);
  variations_->setObjectName("tuneVariations");
  variations_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  variations_->setMinimumContentsLength(12);
  variations_->setToolTip(
      tr("Besides the nominal patient, every candidate must pass at twice the control period, at "
         "±20 % mass and friction, and on members of this variation set"));
  form->addRow(tr("Also pass on"), variations_);
  seed_ = new QSpinBox(page);
  seed_->setObjectName("tuneSeed");
  seed_->setRange(0, INT_MAX);
  seed_->setValue(1);
  seed_->setToolTip(
      tr("The same setup, box and seed give the same tuned gains (also in kjosim-cli "
         "tune)"));
  form->addRow(tr("Seed"), seed_);
  long_session_ =
      new QCheckBox(tr("Check a %L1 s session too").arg(kLongSession_s, 0, 'f', 0), page);
  long_session_->setObjectName("tuneLongSession");
  long_session_->setChecked(true);
  // Short: a check box's text does not wrap, and a longer language's made the page wider than
  // its column at 1024 px. The tooltip says the rest.
  long_session_->setToolTip(tr(
      "The kept set is also run for a whole long session. The paper's pseudo-sign can decay into "
      "chattering in long sessions; if it does, the tuner picks a switching function that holds "
      "and says so"));
  // As wide as its words (a click beside them, on the stretched row, did nothing).
  long_session_->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
  form->addRow(long_session_);
  job.wheelScrollsPage({budget_, seed_, variations_});

  const JobPage::RunControls controls =
      job.addRunControls("tune", "tuneStart", tr("Start tuning"), tr("%v of %m candidates"));
  start_ = controls.run;
  cancel_ = controls.cancel;
  refusal_ = controls.refusal;
  progress_ = controls.progress;
  progress_text_ = controls.progress_text;

  // The result: a chip and the tuner's words first, then the tables, then Apply.
  const JobPage::ResultBox box =
      job.addResultBox("tuneResult", "tuneMessage", makeVerdictChip(page));
  result_ = box.frame;
  chip_ = box.chip;
  headline_ = box.headline;
  message_ = box.words;
  stale_note_ = job.addStaleNote("tuneStale");
  apply_ = new QPushButton(tr("Apply the tuned gains"), page);
  apply_->setObjectName("tuneApply");
  apply_->setToolTip(
      tr("Puts the tuned gains into the Controller tab as one edit: Edit > Undo returns to the "
         "gains before"));
  apply_->setEnabled(false);
  apply_note_ = job.addActionRow(apply_);

  gains_ = makeTuneTable(page, "tuneGains");
  figures_ = makeTuneTable(page, "tuneFigures");
  constraints_ = makeTuneTable(page, "tuneConstraints");
  const std::pair<QString, QTableWidget*> sections[] = {
      {tr("<b>Gains</b>"), gains_},
      {tr("<b>Nominal run, before and after</b>"), figures_},
      {tr("<b>Every check of the tuned set</b>"), constraints_}};
  for (const auto& [words, table] : sections) {
    auto* heading = new QLabel(words, page);
    headings_.push_back(heading);
    job.layout()->addWidget(heading);
    job.layout()->addWidget(table);
  }
  switching_note_ = job.addText({}, "tuneSwitchingNote");
  job.layout()->addStretch(1);

  connect(back_, &QPushButton::clicked, this, &TunePanel::backRequested);
  connect(reset_box_, &QPushButton::clicked, this,
          [this] { box_->showLaw(model_->scenario().controller, true); });
  connect(start_, &QPushButton::clicked, this, &TunePanel::startTuning);
  connect(cancel_, &QPushButton::clicked, runner_, &TuneRunner::cancel);
  connect(apply_, &QPushButton::clicked, this, &TunePanel::apply);
  connect(runner_, &TuneRunner::progressed, this, &TunePanel::onProgress);
  connect(runner_, &TuneRunner::finished, this, &TunePanel::onFinished);
  connect(model_, &ScenarioModel::scenarioChanged, this, &TunePanel::scenarioChanged);
  connect(box_, &TuneBoxEditor::edited, this, [this] {
    start_refusal_.clear();
    updateState();
  });
  scenarioChanged();
  showResult();
}

TunePanel::~TunePanel() = default;  // the runner (a child) cancels and joins

TuneOptions TunePanel::options(QStringList* problems) const {
  TuneOptions o;
  QStringList bad;
  o.box = box_->read(&bad);
  if (o.box.empty() && bad.isEmpty())
    bad << tr("Nothing is ticked: tick at least one parameter to tune.");
  QString t = target_->text().trimmed();
  t.replace(',', '.');
  bool ok = false;
  o.target_rms_deg = t.toDouble(&ok);
  if (!ok || !std::isfinite(o.target_rms_deg) || o.target_rms_deg <= 0.0)
    bad << tr("The target must be an RMS error above 0° (got \"%1\")").arg(target_->text());
  o.budget = budget_->value();
  o.variations = variations_->currentData().toString().toStdString();
  o.seed = static_cast<std::uint64_t>(seed_->value());
  o.long_session_s = long_session_->isChecked() ? kLongSession_s : 0.0;
  if (bad.isEmpty()) {
    // The engine's own rules for this setup (keys the law reads, the fields' ranges, ...).
    for (const std::string& p : checkTuneOptions(model_->scenario(), o))
      bad << prettyMessage(qs(p));
  }
  if (problems) *problems = bad;
  return o;
}

void TunePanel::setMainRunActive(bool active) {
  main_run_active_ = active;
  updateState();
}

void TunePanel::syncVariationList() {
  // The presets that apply to this profile (the identified one needs an identification), then
  // none; a tuning takes a preset (or none), not a custom list.
  const Profile& profile = model_->scenario().profile;
  std::vector<const StudyPreset*> presets;
  for (const StudyPreset& p : studyPresets())
    if (p.token != "custom" && presetApplies(p, profile)) presets.push_back(&p);
  if (variations_->count() == static_cast<int>(presets.size()) + 1) return;
  const QSignalBlocker quiet(variations_);
  const QVariant chosen = variations_->currentData();
  variations_->clear();
  for (const StudyPreset* p : presets) {
    variations_->addItem(fieldText(p->label), qs(p->token));
    variations_->setItemData(variations_->count() - 1, qs(p->description), Qt::ToolTipRole);
  }
  variations_->addItem(tr("None (nominal, 2 × control period, ±20 % mass and friction)"), "none");
  variations_->setCurrentIndex(std::max(0, variations_->findData(chosen)));
}

void TunePanel::scenarioChanged() {
  syncVariationList();
  const Scenario& sc = model_->scenario();
  if (!runner_->busy()) box_->showLaw(sc.controller);
  box_->showCurrent(sc.controller);
  const ControlLawInfo& law = controlLaw(sc.controller.type);
  intro_->setText(
      tr("Searches the gains of %1 for this patient and exercise. Every candidate must also "
         "pass at twice the control period, at ±20 % mass and friction and on the variation "
         "set below. The charts then show the nominal run before and after. Nothing changes "
         "until you click Apply.")
          .arg(fieldText(law.label)));
  start_refusal_.clear();
  updateState();
}

void TunePanel::startTuning() {
  if (runner_->busy()) return;
  start_refusal_.clear();
  if (!model_->valid() || model_->scenario().run.continuous || main_run_active_) return;
  QStringList problems;
  const TuneOptions o = options(&problems);
  if (!problems.isEmpty()) {
    start_refusal_ = problems.join("\n");
    updateState();
    return;
  }
  runner_->start(model_->scenario(), o);
  progress_->setRange(0, static_cast<int>(std::min<long long>(o.budget, INT_MAX)));
  progress_->setValue(0);
  progress_->setFormat(tr("%v of %m candidates"));
  progress_->setTextVisible(true);
  progress_text_->setText(tr("Starting: the nominal run of the gains as they are."));
  updateState();
}

void TunePanel::onProgress(const TuneProgress& p) {
  progress_->setValue(static_cast<int>(std::min<long long>(p.candidates, progress_->maximum())));
  QString best;
  if (p.candidates > 0) {
    best = p.best_passes ? tr("best so far %1 RMS, passes every check (cost %L2)")
                               .arg(degrees(p.best_rms_deg))
                               .arg(p.best_cost, 0, 'g', 4)
                         : tr("best so far %1 RMS, still breaks a limit (cost %L2)")
                               .arg(degrees(p.best_rms_deg))
                               .arg(p.best_cost, 0, 'g', 4);
  }
  progress_text_->setText(tr("%1 · candidate %2 of %3 · %4 runs · %5%6")
                              .arg(stageWords(p.stage))
                              .arg(p.candidates)
                              .arg(p.budget)
                              .arg(p.runs)
                              .arg(durationWords(p.elapsed_s))
                              .arg(best.isEmpty() ? QString() : QString::fromUtf8(" · ") + best));
}

void TunePanel::onFinished(std::shared_ptr<const FinishedTuning> tuning) {
  shown_ = std::move(tuning);
  const TuneResult& r = shown_->result;
  Scenario applied = shown_->base;
  applied.controller = r.after;
  applied_json_ = sessionToJson(applied);
  const long long budget = progress_->maximum();
  progress_->setValue(static_cast<int>(std::min<long long>(r.candidates, budget)));
  // Fewer candidates than the budget: the bar is full and says why it stopped, not "3 of 600".
  const int candidates = static_cast<int>(r.candidates);
  QString done;
  if (r.cancelled) {
    done = tr("Cancelled after %n candidate(s) · %1 runs · %2", nullptr, candidates);
  } else if (r.candidates < budget && !r.invalid) {
    QString why = QString::fromStdString(r.stopped_because);
    if (r.stopped_because == "target") why = tr("the target error was reached");
    if (r.stopped_because == "converged") why = tr("the search converged");
    done =
        tr("Stopped early (%1) after %n candidate(s) · %2 runs · %3", nullptr, candidates).arg(why);
    progress_->setValue(progress_->maximum());
    progress_->setFormat(tr("stopped early: %1 of %2 candidates").arg(r.candidates).arg(budget));
  } else {
    done = tr("%n candidate(s) · %1 runs · %2", nullptr, candidates);
  }
  progress_text_->setText(done.arg(r.runs).arg(durationWords(shown_->wall_s)));
  showResult();
  updateState();
  if (!r.invalid) emit tuningFinished(shown_);
  QTimer::singleShot(0, this, [this] { page_scroll_->ensureWidgetVisible(apply_, 8, 8); });
}

void TunePanel::showResult() {
  if (!shown_) {
    result_->setStyleSheet(idleResultStyle());
    chip_->setText(QString::fromUtf8("\u2014"));
    headline_->setText(tr("No tuning yet"));
    message_->setText(
        tr("Check the box and the target, then press Start tuning. The tuned gains, their checks "
           "and Apply appear here; the charts show the nominal run before and after."));
    for (QTableWidget* t : {gains_, figures_, constraints_}) fitTuneTable(t, 0);
    for (QLabel* h : headings_) h->hide();
    switching_note_->clear();
    return;
  }
  const TuneResult& r = shown_->result;
  const VerdictLevel level =
      r.passes ? (r.target_met ? VerdictLevel::Ok : VerdictLevel::Caution) : VerdictLevel::NotOk;
  result_->setStyleSheet(r.invalid ? idleResultStyle() : verdictStyleSheet(level, "tuneResult"));
  chip_->setText(r.invalid ? QString::fromUtf8("\u2014") : verdictChipText(level));
  QString head;
  if (r.invalid) {
    head = tr("Not tuned");
  } else if (r.cancelled) {
    head = r.passes ? tr("Cancelled: the best set so far passes every check")
                    : tr("Cancelled: the best set so far breaks a limit");
  } else if (r.target_met) {
    head = tr("Tuned: the target is met and every check passes");
  } else if (r.passes) {
    head = tr("Every check passes, the target is not met");
  } else {
    head = tr("No set found that passes every check");
  }
  headline_->setText(head + QString::fromUtf8(" · ") + controllerLabel(r.after));
  message_->setText(prettyMessage(tuneText(r.message)));
  fillGainsTable(gains_, shown_->base.controller, r);
  fillFiguresTable(figures_, shown_->base, shown_->options, r);
  fillConstraintTable(constraints_, r);
  for (QLabel* h : headings_) h->setVisible(!r.invalid);
  switching_note_->setText(
      r.switching_note.empty()
          ? QString()
          : tr("Long session: %1").arg(prettyMessage(tuneText(r.switching_note))));
}

void TunePanel::updateState() {
  const bool busy = runner_->busy();
  // The result against the setup as it is now.
  stale_ = false;
  applied_ = false;
  if (shown_ && !shown_->result.invalid) {
    const std::string now = sessionToJson(model_->scenario());
    applied_ = now == applied_json_ &&
               !sameControllerSettings(shown_->base.controller, shown_->result.after);
    stale_ = now != shown_->base_json && !applied_;
  }
  if (stale_ && !sameDevice(shown_->base, model_->scenario())) {
    stale_note_->setText(tr("Stale: the device changed after this tuning (tuned with %1, the "
                            "setup now has %2). These gains were not checked with it: "
                            "Start tuning again to tune with this device.")
                             .arg(deviceName(shown_->base), deviceName(model_->scenario())));
  } else if (stale_) {
    stale_note_->setText(
        tr("Stale: the patient, exercise or controller changed after this tuning started. Start "
           "it again to tune the setup as it is now (Edit > Undo may also return to it)."));
  }
  stale_note_->setVisible(stale_);

  QString why_not;  // why Apply is disabled
  if (!shown_) {
    why_not = tr("Nothing to apply yet.");
  } else if (shown_->result.invalid) {
    why_not = tr("Nothing to apply: the tuning could not run.");
  } else if (applied_) {
    why_not =
        tr("Applied: the Controller tab has the tuned gains. Edit > Undo returns to the "
           "gains before.");
  } else if (stale_) {
    why_not = tr("Not offered: the result is for the setup as it was when the tuning started.");
  } else if (!shown_->result.passes) {
    why_not = tr("Not offered: this set breaks a limit (see the checks below).");
  } else if (sameControllerSettings(shown_->base.controller, shown_->result.after)) {
    why_not = tr("The gains as they are were the best found: nothing to apply.");
  } else if (main_run_active_) {
    why_not = tr("Stop the run first: the setup does not change during a run.");
  } else if (busy) {
    why_not = tr("A new tuning is running.");
  }
  apply_->setEnabled(why_not.isEmpty());
  apply_note_->setText(why_not.isEmpty()
                           ? tr("One edit of the Controller tab: Edit > Undo returns to the "
                                "gains before.")
                           : why_not);

  box_->setEditable(!busy);
  for (QWidget* w : {static_cast<QWidget*>(target_), static_cast<QWidget*>(budget_),
                     static_cast<QWidget*>(variations_), static_cast<QWidget*>(seed_),
                     static_cast<QWidget*>(long_session_), static_cast<QWidget*>(reset_box_)})
    w->setEnabled(!busy);
  // What keeps Start disabled, said at once; the box and target are checked when it is clicked.
  QString blocked;
  if (!model_->valid())
    blocked = tr("Cannot tune: %1").arg(model_->problems().front());
  else if (model_->scenario().run.continuous)
    blocked =
        tr("Cannot tune a continuous run: set a duration in the tool bar (the error is "
           "judged over the run).");
  else if (main_run_active_)
    blocked = tr("A run is active: the tuning waits for it to end (it takes every core).");
  start_->setEnabled(!busy && blocked.isEmpty());
  cancel_->setEnabled(busy);
  const QString refusal = busy ? QString() : start_refusal_.isEmpty() ? blocked : start_refusal_;
  refusal_->setText(refusal);
  refusal_->setVisible(!refusal.isEmpty());
}

void TunePanel::apply() {
  updateState();
  if (!apply_->isEnabled() || !shown_) return;
  emit applyRequested(shown_->result.after);
  updateState();
}

QString tunedRunLabel(const TuneResult& result) {
  if (result.cancelled) return kCancelledTuningBestSetLabel;
  if (!result.passes) return kFailedTuningBestSetLabel;
  return kTunedLabel;
}

TunePanel* addTunePage(ControllerPanel* controller, ScenarioModel* model, RunController* run) {
  auto* panel = new TunePanel(model, controller);
  controller->setTunePage(panel);
  QObject::connect(panel, &TunePanel::backRequested, controller,
                   [controller] { controller->showTunePage(false); });
  // Apply: the tuned set into the Controller tab as one edit (the edit history records it,
  // ScenarioViews reads it into the model); the tab then shows the gains it has now.
  QObject::connect(
      panel, &TunePanel::applyRequested, controller,
      [controller](const ControllerParams& params) { controller->replaceParams(params); });
  QObject::connect(run, &RunController::stateChanged, panel,
                   [panel, run] { panel->setMainRunActive(run->active()); });
  // Before and after on the charts: the two nominal runs as comparisons of their own labels
  // (a new tuning replaces the last one's; a new Start clears them like every comparison).
  QObject::connect(
      panel, &TunePanel::tuningFinished, run,
      [run](const std::shared_ptr<const FinishedTuning>& t) {
        if (t->before)
          run->addComparison({t->before, kBeforeTuningLabel, t->result.before_metrics});
        if (t->after)
          run->addComparison({t->after, tunedRunLabel(t->result), t->result.after_metrics});
      });
  return panel;
}

}  // namespace kjosim::ui
