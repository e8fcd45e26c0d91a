#include "ui/rehearse/rehearse_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMap>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>
#include <cmath>

#include "engine/io/io.h"
#include "engine/study/study_io.h"
#include "ui/rehearse/rehearse_fields.h"
#include "ui/rehearse/study_results_view.h"
#include "ui/run/run_controller.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/scenario_model.h"
#include "ui/setup/scenario_views.h"
#include "ui/widgets/job_page.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/problem_words.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

/// A preset's short name for the chooser: its label is too wide there in a longer language.
QString chooserName(const StudyPreset& p) {
  if (p.token == "table-uncertainty")
    return QCoreApplication::translate("RehearsePanel", "Table-based profile");
  if (p.token == "day-to-day") return QCoreApplication::translate("RehearsePanel", "Day to day");
  if (p.token == "identified-uncertainty")
    return QCoreApplication::translate("RehearsePanel", "Identified (recording)");
  return fieldText(p.label);
}

QString number(double v) {
  return QLocale().toString(v, 'g', 4);  // the language's decimal mark
}

QString fieldWords(const std::string& path) {
  return fieldLabel(qs(path));
}

}  // namespace

QString rehearsalPlanWords(const PreparedStudy& s) {
  // What varies, by name; then what of the choice does not and why, grouped by reason.
  QStringList varied;
  for (const auto& v : s.used) varied << fieldWords(v.field);
  const int n = static_cast<int>(s.used.size());
  QString plan;
  if (n == 0) {
    plan = s.spasm_seeds
               ? QCoreApplication::translate(
                     "RehearsePanel", "Varied for this patient: no field, and the spasm onsets.")
               : QCoreApplication::translate("RehearsePanel", "Varied for this patient: no field.");
  } else if (s.spasm_seeds) {
    plan = QCoreApplication::translate(
               "RehearsePanel", "Varied for this patient: %n field(s) (%1), and the spasm onsets.",
               nullptr, n)
               .arg(varied.join(", "));
  } else {
    plan = QCoreApplication::translate("RehearsePanel",
                                       "Varied for this patient: %n field(s) (%1).", nullptr, n)
               .arg(varied.join(", "));
  }
  if (!s.skipped.empty()) {
    QStringList order;
    QMap<QString, QStringList> by_why;
    for (const auto& k : s.skipped) {
      const QString why = skipGroupWords(k);
      if (!by_why.contains(why)) order << why;
      by_why[why] << fieldWords(k.variation.field);
    }
    QStringList groups;
    for (const QString& why : order)
      groups << QString("%1 %2 (%3)").arg(by_why[why].size()).arg(why, by_why[why].join(", "));
    const int k = static_cast<int>(s.skipped.size());
    if (k + n == 1) {
      plan += QCoreApplication::translate("RehearsePanel",
                                          " Not varied: the one field of this choice, as it does "
                                          "not apply to this patient: %1.")
                  .arg(groups.join("; "));
    } else {
      plan += QCoreApplication::translate("RehearsePanel",
                                          " Not varied: %1 of the %2 fields of this choice, as "
                                          "they do not apply to this patient: %3.")
                  .arg(k)
                  .arg(k + n)
                  .arg(groups.join("; "));
    }
  }
  if (!s.spasm_seeds_skipped.empty())
    plan += QCoreApplication::translate("RehearsePanel",
                                        " The spasm onsets are not varied (hover for why).");
  return plan;
}

RehearsePanel::RehearsePanel(ScenarioModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setObjectName("rehearsePanel");
  runner_ = new StudyRunner(this);
  JobPage job(this);
  page_scroll_ = job.scroll();
  QWidget* page = job.page();
  job.addTitle(tr("Rehearse the exercise"));
  job.addText(
      tr("Runs this patient, exercise and controller over many likely variations of the patient "
         "and judges every run. Variation 0 is the profile as it is."));

  QFormLayout* form = job.addForm();
  // Each label above its field: beside it, a longer language's label and the preset's choice
  // ("Typical uncertainty of a table-based profile") did not both fit the column at 1024 px.
  form->setRowWrapPolicy(QFormLayout::WrapAllRows);
  preset_ = new QComboBox(page);
  preset_->setObjectName("rehearsePreset");
  preset_->setToolTip(
      tr("Which of the patient's values vary from one likely patient to the next, "
         "and by how much (the text below lists them)"));
  preset_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  preset_->setMinimumContentsLength(12);
  form->addRow(tr("What varies"), preset_);
  members_ = new QSpinBox(page);
  members_->setObjectName("rehearseMembers");
  members_->setRange(1, static_cast<int>(kMaxStudyMembers));
  members_->setValue(200);
  members_->setSuffix(tr(" variations"));
  members_->setToolTip(
      tr("How many likely patients, the profile itself included (1 to %1)").arg(kMaxStudyMembers));
  seed_ = new QSpinBox(page);
  seed_->setObjectName("rehearseSeed");
  seed_->setRange(0, INT_MAX);
  seed_->setValue(1);
  seed_->setToolTip(tr("The same seed gives the same variations, here and in kjosim-cli study"));
  auto* counts = new QHBoxLayout();
  counts->addWidget(members_, 2);
  counts->addWidget(new QLabel(tr("Seed"), page));
  counts->addWidget(seed_, 1);
  form->addRow(tr("How many"), counts);
  preset_note_ = job.addText(
      tr("Identified uncertainty (the intervals of a fit to the device's recording) is offered "
         "once "
         "this patient's profile is identified: Patient tab, Identify from a recording…"),
      "hint");
  description_ = job.addText({}, "hint");
  fields_ = new RehearseFieldList(page);
  job.layout()->addWidget(fields_);
  plan_ = job.addText({}, "rehearsePlan");
  plan_->setTextFormat(Qt::PlainText);

  const JobPage::RunControls controls =
      job.addRunControls("rehearse", "rehearseRun", tr("Run rehearsal"), tr("%v of %m runs"));
  run_ = controls.run;
  run_->setDefault(true);
  cancel_ = controls.cancel;
  refusal_ = controls.refusal;
  progress_ = controls.progress;
  progress_text_ = controls.progress_text;
  progress_text_->setObjectName("hint");

  // The verdict, first and big, in the run verdict banner's colours and words.
  const JobPage::ResultBox box =
      job.addResultBox("studyVerdict", "studyVerdictWords", makeVerdictChip(page));
  verdict_ = box.frame;
  chip_ = box.chip;
  box.head_row->setSpacing(10);
  box.headline->setText(tr("Rehearsal verdict"));
  verdict_words_ = box.words;
  QFont big = verdict_words_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.1);
  verdict_words_->setFont(big);
  verdict_context_ = new QLabel(verdict_);
  verdict_context_->setWordWrap(true);
  box.layout->addWidget(verdict_context_);
  worst_ = new QPushButton(tr("Open worst case"), page);
  worst_->setObjectName("rehearseWorst");
  worst_->setToolTip(
      tr("Loads the worst variation into the Patient, Exercise and Controller tabs as a normal "
         "run: press Start to watch it. Edit > Undo returns to the studied patient."));
  replay_ = new QPushButton(tr("Replay in the leg view"), page);
  replay_->setObjectName("rehearseReplayWorst");
  replay_->setToolTip(
      tr("Plays the worst variation back in the Leg tab, with its own patient, without changing "
         "the setup tabs"));
  worst_values_ = job.addActionRow({worst_, replay_});
  stale_note_ = job.addStaleNote("rehearseStale");

  results_host_ = new QWidget(page);
  results_host_->setObjectName("studyResultsSlot");
  results_slot_ = new QVBoxLayout(results_host_);
  results_slot_->setContentsMargins(0, 0, 0, 0);
  results_host_->hide();
  job.layout()->addWidget(results_host_, 1);
  job.layout()->addStretch(0);

  connect(fields_, &RehearseFieldList::changed, this, [this] {
    plan_dirty_ = true;
    refreshPlan();
  });
  connect(preset_, &QComboBox::currentIndexChanged, this, &RehearsePanel::presetChosen);
  connect(members_, &QSpinBox::valueChanged, this, [this] {
    plan_dirty_ = true;
    refreshPlan();
  });
  connect(run_, &QPushButton::clicked, this, &RehearsePanel::startStudy);
  connect(cancel_, &QPushButton::clicked, runner_, &StudyRunner::cancel);
  connect(worst_, &QPushButton::clicked, this, &RehearsePanel::openWorstCase);
  connect(replay_, &QPushButton::clicked, this, [this] {
    if (const auto w = worstCase()) emit replayScenarioRequested(w->scenario, w->label);
  });
  connect(runner_, &StudyRunner::progressed, this, &RehearsePanel::onProgress);
  connect(runner_, &StudyRunner::finished, this, &RehearsePanel::onFinished);
  connect(model_, &ScenarioModel::scenarioChanged, this, &RehearsePanel::scenarioChanged);
  syncPresetList();
  presetChosen();
  showIdleVerdict(
      tr("No rehearsal yet: choose what varies and press Run rehearsal. The verdict for the whole "
         "population appears here."));
}

RehearsePanel::~RehearsePanel() = default;  // the runner (a child) cancels and joins

QCheckBox* RehearsePanel::customCheck(const QString& path) const {
  return fields_->check(path);
}

QDoubleSpinBox* RehearsePanel::customPercent(const QString& path) const {
  return fields_->percent(path);
}

void RehearsePanel::setResultsView(QWidget* view) {
  results_slot_->addWidget(view);
  results_host_->setVisible(shown_ && !shown_->result.cancelled);
}

void RehearsePanel::setMainRunActive(bool active) {
  main_run_active_ = active;
  plan_dirty_ = true;
  refreshPlan();
}

bool RehearsePanel::chosenSpasmSeeds() const {
  const StudyPreset* p = findStudyPreset(preset_->currentData().toString().toStdString());
  return p && p->spasm_seeds;
}

std::vector<PresetVariation> RehearsePanel::chosenVariations() const {
  const StudyPreset* p = findStudyPreset(preset_->currentData().toString().toStdString());
  if (p && p->token != "custom") return presetVariations(*p, model_->scenario().profile);
  return fields_->variations();
}

void RehearsePanel::syncPresetList() {
  const Profile& profile = model_->scenario().profile;
  QStringList tokens;
  for (const StudyPreset& p : studyPresets())
    if (presetApplies(p, profile)) tokens << qs(p.token);
  QStringList listed;
  for (int i = 0; i < preset_->count(); ++i) listed << preset_->itemData(i).toString();
  preset_note_->setVisible(tokens.size() < static_cast<int>(studyPresets().size()));
  if (listed == tokens) return;
  const QString chosen = preset_->currentData().toString();
  {
    const QSignalBlocker quiet(preset_);
    preset_->clear();
    for (const StudyPreset& p : studyPresets())
      if (presetApplies(p, profile)) {
        preset_->addItem(chooserName(p), qs(p.token));
        preset_->setItemData(preset_->count() - 1, fieldText(p.label), Qt::ToolTipRole);
      }
    preset_->setCurrentIndex(std::max(0, preset_->findData(chosen)));
  }
  if (preset_->currentData().toString() != chosen && !chosen.isEmpty()) presetChosen();
}

void RehearsePanel::presetChosen() {
  const StudyPreset* p = findStudyPreset(preset_->currentData().toString().toStdString());
  const bool custom = p && p->token == "custom";
  if (custom) {
    // Custom starts from what the preset shown before would vary here, so it is edited, not
    // retyped.
    const StudyPreset* before = findStudyPreset(last_preset_);
    if (before && before->token != "custom") {
      StudyRequest r;
      r.base = model_->scenario();
      r.variations = presetVariations(*before, r.base.profile);
      fields_->setVariations(prepareStudy(r).used);
    }
  }
  last_preset_ = preset_->currentData().toString().toStdString();
  description_->setText(p ? QCoreApplication::translate("RehearsePanel", "%1: %2")
                                .arg(fieldText(p->label), fieldText(p->description))
                          : QString());
  fields_->setVisible(custom);
  plan_dirty_ = true;
  refreshPlan();
}

PreparedStudy RehearsePanel::prepared() const {
  StudyRequest r;
  r.base = model_->scenario();
  r.variations = chosenVariations();
  r.spasm_seeds = chosenSpasmSeeds();
  r.members = members_->value();
  r.seed = static_cast<std::uint64_t>(seed_->value());
  r.name = "Rehearsal: " + preset_->currentText().toStdString();
  return prepareStudy(r);
}

void RehearsePanel::scenarioChanged() {
  syncPresetList();
  plan_dirty_ = true;
  if (isVisible()) refreshPlan();
}

void RehearsePanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (plan_dirty_) refreshPlan();
}

void RehearsePanel::refreshPlan() {
  if (!plan_dirty_) return;
  plan_dirty_ = false;
  updateStale();
  QString refusal;
  QString plan;
  QString skipped_tip;
  if (!model_->valid()) {
    refusal = tr("Cannot rehearse: %1").arg(problemInWords(model_->problems().front()));
  } else {
    const PreparedStudy s = prepared();
    // One short line (the preset's description says what and why); the list on hover.
    QStringList varied;
    for (const auto& v : s.used)
      varied << fieldWords(v.field) +
                    (v.range ? tr(" %1 to %2").arg(number((*v.range)[0]), number((*v.range)[1]))
                             : QString::fromUtf8(" ±") + number(v.percent) + " %");
    if (s.spasm_seeds) varied << tr("the spasm onsets (random onsets per variation)");
    QStringList skipped;
    for (const auto& k : s.skipped)
      skipped << fieldWords(k.variation.field) + ": " + skipReasonWords(k.why, k.variation.field);
    if (!s.spasm_seeds_skipped.empty())
      skipped << tr("Spasm onsets: %1").arg(skipReasonWords(s.spasm_seeds_skipped, ""));
    plan = rehearsalPlanWords(s) + tr(" Hover for each one's ± % and reason.");
    skipped_tip = tr("Varied:\n%1").arg(varied.isEmpty() ? tr("nothing") : varied.join("\n"));
    if (!skipped.isEmpty())
      skipped_tip += tr("\n\nNot varied for this profile:\n%1").arg(skipped.join("\n"));
    if (!s.problems.empty()) {
      const Problem& p = s.problems.front();
      std::string where = p.where;
      if (where.rfind("base.", 0) == 0) where = where.substr(5);
      refusal = tr("Cannot rehearse: %1").arg(problemInWords(qs(where + ": " + p.what)));
    } else if (s.used.empty() && !s.spasm_seeds) {
      refusal = tr("Cannot rehearse: nothing varies. Tick at least one field.");
    } else if (main_run_active_) {
      refusal =
          tr("The run in progress must end first (Stop, or let it finish): a rehearsal uses "
             "every core.");
    }
  }
  plan_->setText(plan);
  plan_->setToolTip(skipped_tip);
  refusal_->setText(refusal);
  refusal_->setVisible(!refusal.isEmpty());
  plan_ok_ = refusal.isEmpty();
  updateButtons();
}

void RehearsePanel::updateButtons() {
  const bool busy = runner_->busy();
  run_->setEnabled(!busy && plan_ok_);
  run_->setToolTip(plan_ok_ ? tr("Runs every variation on every core") : refusal_->text());
  cancel_->setEnabled(busy);
  preset_->setEnabled(!busy);
  members_->setEnabled(!busy);
  seed_->setEnabled(!busy);
  fields_->setEnabled(!busy);
  worst_->setEnabled(!busy && !main_run_active_ && shown_ && !shown_->result.cancelled &&
                     worstRun(shown_->result.results) >= 0);
  replay_->setEnabled(worst_->isEnabled());
}

void RehearsePanel::startStudy() {
  plan_dirty_ = true;
  refreshPlan();
  if (!plan_ok_ || runner_->busy()) return;
  const PreparedStudy s = prepared();
  if (!s.study) return;
  studied_json_ = sessionToJson(model_->scenario());
  worst_json_.clear();
  shown_.reset();
  results_host_->hide();
  stale_ = false;
  stale_note_->hide();
  progress_->setRange(0, static_cast<int>(std::min<long long>(s.study->runs(), INT_MAX)));
  progress_->setValue(0);
  progress_->setTextVisible(true);
  progress_text_->setText(tr("Starting…"));
  runner_->start(*s.study, 0);  // every core
  showIdleVerdict(tr("Running %1 variations…").arg(s.study->runs()));
  updateButtons();
}

void RehearsePanel::onProgress(long long done, long long total) {
  progress_->setMaximum(static_cast<int>(std::min<long long>(total, INT_MAX)));
  progress_->setValue(static_cast<int>(std::min<long long>(done, INT_MAX)));
  const double left = runner_->remaining_s();
  progress_text_->setText(
      tr("%1 of %2 runs · %3 elapsed%4")
          .arg(done)
          .arg(total)
          .arg(durationWords(runner_->elapsed_s()))
          .arg(left >= 0 ? tr(" · about %1 left").arg(durationWords(left)) : QString()));
}

void RehearsePanel::onFinished(std::shared_ptr<const FinishedStudy> study) {
  shown_ = std::move(study);
  const FinishedStudy& f = *shown_;
  progress_->setValue(static_cast<int>(std::min<long long>(f.result.runs_done, INT_MAX)));
  if (f.result.cancelled) {
    progress_text_->setText(tr("Cancelled after %1 of %2 runs (%3).")
                                .arg(f.result.runs_done)
                                .arg(f.study.runs())
                                .arg(durationWords(f.wall_s)));
    showIdleVerdict(tr("Cancelled after %1 of %2 runs: no verdict (a rehearsal judges the "
                       "whole population).")
                        .arg(f.result.runs_done)
                        .arg(f.study.runs()));
  } else {
    progress_text_->setText(tr("%1 runs in %2 on %3 cores.")
                                .arg(f.result.runs_done)
                                .arg(durationWords(f.wall_s))
                                .arg(f.jobs));
    showStudyVerdict();
    results_host_->setVisible(results_slot_->count() > 0);
    // The verdict and its button in view, once the new words are laid out.
    QTimer::singleShot(0, this, [this] { page_scroll_->ensureWidgetVisible(worst_, 8, 8); });
  }
  updateStale();
  updateButtons();
  if (!f.result.cancelled) emit studyFinished(shown_);
}

void RehearsePanel::showIdleVerdict(const QString& text) {
  verdict_->setStyleSheet(
      "QFrame#studyVerdict { background: #F4F6F8; border: 1px solid #C9CFD6;"
      " border-left: 6px solid #C9CFD6; border-radius: 4px; }"
      " QLabel { color: #3A4148; background: transparent; border: none; }"
      " QLabel#verdictChip { background: #E4E7EB; color: #3A4148; border-radius: 4px;"
      " padding: 2px 6px; }");
  chip_->setText(QString::fromUtf8("\u2014"));
  verdict_words_->setText(text);
  verdict_context_->clear();
  verdict_context_->hide();
  worst_values_->clear();
}

void RehearsePanel::showStudyVerdict() {
  const FinishedStudy& f = *shown_;
  VerdictLevel level = VerdictLevel::Ok;
  for (const auto& r : f.result.results) {
    if (r.ran()) level = std::max(level, r.level);
  }
  verdict_->setStyleSheet(verdictStyleSheet(level, "studyVerdict"));
  chip_->setText(verdictChipText(level));
  verdict_words_->setText(qs(studyVerdictWords(f.study, f.samples, f.result.results)));
  const double run_s = f.study.base.run.duration_s;
  const QString context = tr("%1 variations of %2 · runs of %3 s · seed %4")
                              .arg(f.study.members)
                              .arg(qs(f.study.base.profile.name))
                              .arg(number(run_s))
                              .arg(f.study.seed);
  const long long w = worstRun(f.result.results);
  worst_values_->setText(w >= 0 && !f.study.variations.empty()
                             ? tr("Member %1: ").arg(w % f.study.members) +
                                   memberValuesText(f.study, f.samples, w % f.study.members)
                             : QString());
  verdict_context_->setText(context);
  verdict_context_->show();
}

void RehearsePanel::updateStale() {
  if (!shown_ || studied_json_.empty()) {
    stale_ = false;
    stale_note_->hide();
    return;
  }
  const std::string now = sessionToJson(model_->scenario());
  stale_ = now != studied_json_;
  if (!stale_) {
    stale_note_->hide();
  } else if (!worst_json_.empty() && now == worst_json_) {
    stale_note_->setText(
        tr("The setup tabs show the worst case; this result is for the patient studied. Edit > "
           "Undo returns to it."));
    stale_note_->show();
  } else {
    stale_note_->setText(
        tr("Stale: the patient, exercise or controller changed after this rehearsal. Run it again "
           "for a verdict on the setup as it is now."));
    stale_note_->show();
  }
}

std::optional<RehearsePanel::WorstCase> RehearsePanel::worstCase() const {
  if (!shown_ || shown_->result.cancelled || main_run_active_) return std::nullopt;
  const FinishedStudy& f = *shown_;
  const long long w = worstRun(f.result.results);
  if (w < 0) return std::nullopt;
  Scenario sc = memberScenario(f.study, f.samples, w);
  const long long m = w % f.study.members;
  // The varied values to 4 significant digits, as the panel prints them ("Body mass 78.19 kg"):
  // the sampled 78.187951623742 was cut in its field and means nothing clinically. A value
  // whose rounding the checks refuse (at a bound) is kept as sampled.
  const auto& values = f.samples.values.at(static_cast<std::size_t>(m));
  for (std::size_t i = 0; i < f.study.variations.size() && i < values.size(); ++i) {
    Scenario rounded = sc;
    const std::string& field = f.study.variations[i].field;
    if (setProfileField(rounded.profile, field, QString::number(values[i], 'g', 4).toDouble()) &&
        checkScenario(rounded).empty()) {
      sc = rounded;
    }
  }
  QString name = tr("Worst case %1 · %2").arg(w).arg(qs(f.study.base.profile.name));
  sc.profile.name = name.left(80).toStdString();  // the profile's name rule: 80 characters
  const QString origin =
      tr("Worst case of the rehearsal (variation %1 of %2%3; to 4 significant digits). Edit > "
         "Undo returns to the studied patient.")
          .arg(m)
          .arg(f.study.members)
          .arg(f.study.variations.empty() ? QString()
                                          : ": " + memberValuesText(f.study, f.samples, m));
  return WorstCase{sc, origin, tr("Worst case %1 of the rehearsal").arg(w)};
}

void RehearsePanel::openWorstCase() {
  const auto w = worstCase();
  if (!w) return;
  worst_json_ = sessionToJson(w->scenario);
  emit openScenarioRequested(w->scenario, w->origin);
  updateStale();
}

RehearsePanel* addRehearseTab(QTabWidget* tabs, ScenarioModel* model, ScenarioViews* views,
                              RunController* run) {
  auto* panel = new RehearsePanel(model, tabs);
  tabs->addTab(panel, RehearsePanel::tr("Rehearse"));
  auto* view = new StudyResultsView(panel);
  panel->setResultsView(view);
  // Direct connections (no metatype for queued ones): both live on the UI thread.
  QObject::connect(panel, &RehearsePanel::studyFinished, view,
                   [view](const std::shared_ptr<const FinishedStudy>& f) {
                     view->showResults(f->study, f->samples, f->result);
                   });
  // Connected after the panel's own slot, so panel->stale() is already up to date.
  QObject::connect(model, &ScenarioModel::scenarioChanged, view,
                   [panel, view] { view->setStale(panel->stale()); });
  QObject::connect(run, &RunController::stateChanged, panel,
                   [panel, run] { panel->setMainRunActive(run->active()); });
  QObject::connect(panel, &RehearsePanel::openScenarioRequested, views,
                   [tabs, views](const Scenario& sc, const QString& origin) {
                     views->show(sc, origin, RehearsePanel::tr("Open worst case"));
                     tabs->setCurrentIndex(0);  // the Patient tab: the variant's values
                   });
  return panel;
}

}  // namespace kjosim::ui
