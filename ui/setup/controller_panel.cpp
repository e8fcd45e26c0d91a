#include "ui/setup/controller_panel.h"

#include <algorithm>
#include <optional>

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStyle>
#include <QVBoxLayout>

#include "engine/control/control_law.h"
#include "engine/schema/phrase.h"
#include "ui/setup/engine_words.h"
#include "ui/setup/field_form.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  // Two pages in the tab: the gains, and the tuning page (setTunePage) that "Tune for this
  // patient…" opens in their place, so the charts beside the tab stay in view for its overlay.
  pages_ = new QStackedWidget(this);
  auto* stack_layout = new QVBoxLayout(this);
  stack_layout->setContentsMargins(0, 0, 0, 0);
  stack_layout->addWidget(pages_);
  auto* gains_page = new QWidget(pages_);
  pages_->addWidget(gains_page);
  auto* outer = new QVBoxLayout(gains_page);
  outer->setContentsMargins(8, 8, 8, 8);
  auto* title_row = new QHBoxLayout();
  auto* title = new QLabel(tr("Controller"), this);
  title->setObjectName("panelTitle");
  title_row->addWidget(title, 1);
  tune_ = new QPushButton(tr("Tune for this patient…"), this);
  tune_->setObjectName("tuneButton");
  tune_->setToolTip(
      tr("Search gains that track this patient and exercise within the target and keep every "
         "limit on nearby plants too. Nothing changes until you click Apply there."));
  tune_->setEnabled(false);  // until a tuning page is there
  title_row->addWidget(tune_, 0, Qt::AlignRight);
  outer->addLayout(title_row);
  connect(tune_, &QPushButton::clicked, this, [this] { showTunePage(true); });

  ts_bound_ = new QLabel(this);
  ts_bound_->setObjectName("derivedBox");
  ts_bound_->setWordWrap(true);
  ts_bound_->setTextFormat(Qt::RichText);
  ts_bound_->setToolTip(
      tr("In plain words: the longest time the paper's theory (Lemma 1, Eq. 37) allows the\n"
         "controller to bring the sliding surface s from its start value s(0) to zero with these\n"
         "gains -- a promise under the paper's assumptions (bounded disturbance, no current\n"
         "limit), not a measurement. The run's measured reaching time is in the live metrics."));
  outer->addWidget(ts_bound_);
  // The note and Apply come and go during a run inside a box of fixed height under the gains,
  // shown while a run is active: the gains above it never move under the pointer when a run
  // starts or a gain is edited (issue 8 item 4), and between runs it leaves no empty band
  // under the Ts bound (~60 px at 1024x700).
  auto* live_box = live_box_ = new QWidget(this);
  live_box->setObjectName("liveBox");
  auto* live_row = new QHBoxLayout(live_box);
  live_row->setContentsMargins(0, 0, 0, 0);
  live_note_ = new QLabel(this);
  live_note_->setObjectName("liveNote");
  live_note_->setWordWrap(true);
  live_note_->hide();
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setObjectName("applyGains");
  apply_->setToolTip(
      tr("Apply the edited gains to the running session now (Enter or leaving the field does the "
         "same). Each applied change is marked on the charts and recorded with its time."));
  apply_->setEnabled(false);
  apply_->hide();
  apply_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  live_row->addWidget(live_note_, 1);
  live_row->addStretch(0);  // with the note hidden, Apply keeps its size at the right
  live_row->addWidget(apply_, 0, Qt::AlignTop | Qt::AlignRight);
  ensurePolished();
  live_note_->ensurePolished();
  live_box->setFixedHeight(
      std::max(2 * live_note_->fontMetrics().lineSpacing() + 16, apply_->sizeHint().height() + 4));
  live_box->hide();
  connect(apply_, &QPushButton::clicked, this, &ControllerPanel::applyPending);

  auto* content = new QWidget(this);
  auto* layout = new QVBoxLayout(content);
  layout->setContentsMargins(0, 0, 0, 0);
  controller_form_ = new FieldForm(content);
  controller_form_->build(ControllerParams{});
  controller_form_->setResetValues(ControllerParams{});
  layout->addWidget(controller_form_);

  auto* run_box = new QGroupBox(tr("Digital implementation and start state"), content);
  auto* run_layout = new QVBoxLayout(run_box);
  run_form_ = new FieldForm(run_box);
  FieldForm::Options run_options;
  run_options.hidden = {"duration_s", "continuous"};  // in the run controls
  run_form_->build(RunSettings{}, run_options);
  run_form_->setResetValues(RunSettings{});
  run_layout->addWidget(run_form_);
  layout->addWidget(run_box);
  layout->addStretch(1);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(content);
  outer->addWidget(scroll, 1);
  outer->addWidget(live_box);

  connect(controller_form_, &FieldForm::edited, this, [this] {
    updateVisibility();
    emit controllerEdited();
    if (!run_active_) return;
    const auto pending = pendingChanges();
    apply_->setEnabled(!pending.empty());
    if (!pending.empty()) {
      QStringList what;
      for (const auto& c : pending) what << QString::fromStdString(c.name + " = " + c.valueText());
      setLiveNote(tr("Edited, not applied yet: %1. Press Enter, leave the field or click Apply.")
                      .arg(what.join(", ")),
                  false);
    }
  });
  connect(controller_form_, &FieldForm::committed, this, [this] {
    if (run_active_) applyPending();
  });
  connect(run_form_, &FieldForm::edited, this, [this] { emit runSettingsEdited(); });
  updateVisibility();
}

ControllerParams ControllerPanel::params() const {
  ControllerParams p;
  controller_form_->read(p);
  return p;
}

RunSettings ControllerPanel::runSettings(RunSettings base) const {
  run_form_->read(base);
  return base;
}

QStringList ControllerPanel::problems() const {
  QStringList out;
  ControllerParams p;
  for (const QString& s : controller_form_->read(p)) out << "controller." + s;
  RunSettings r;
  for (const QString& s : run_form_->read(r)) out << "run." + s;
  return out;
}

void ControllerPanel::setParams(const ControllerParams& params) {
  controller_form_->setValues(params);
  updateVisibility();
}

void ControllerPanel::replaceParams(const ControllerParams& params) {
  setParams(params);
  emit paramsReplaced();
  emit controllerEdited();
}

void ControllerPanel::setTunePage(QWidget* page) {
  if (tune_page_) return;  // one tuning page per panel
  tune_page_ = page;
  pages_->addWidget(page);
  tune_->setEnabled(true);
}

void ControllerPanel::showTunePage(bool shown) {
  if (!tune_page_) return;
  pages_->setCurrentIndex(shown ? 1 : 0);
}

bool ControllerPanel::tunePageShown() const {
  return tune_page_ && pages_->currentIndex() == 1;
}

void ControllerPanel::setRunSettings(const RunSettings& run) {
  run_form_->setValues(run);
}

void ControllerPanel::setExternalProblems(const FieldProblems& controller,
                                          const FieldProblems& run) {
  controller_form_->setExternalProblems(controller);
  run_form_->setExternalProblems(run);
}

void ControllerPanel::setTsBound(const ReachingTimeBound& bound) {
  // The engine's note in the window's language (engineText: its templates found again).
  const QString note = runText(bound.note);
  if (bound.bound_s) {
    const QString from = bound.t_start_s > 0.0
                             ? tr("from s = %L1 rad/s after the first "
                                  "control step (t = %L2 s)")
                                   .arg(bound.s_start, 0, 'f', 3)
                                   .arg(bound.t_start_s)
                             : tr("from s(0) = %L1 rad/s").arg(bound.s_start, 0, 'f', 3);
    ts_bound_->setText(tr("<b>Reaching time the theory promises</b> (Ts bound) for these settings: "
                          "<b>%L1 s</b><br>%2")
                           .arg(*bound.bound_s, 0, 'f', 3)
                           .arg(from.toHtmlEscaped()));
  } else {
    // "n/a: the run starts on the sliding surface (...)": the reason up to its details.
    const std::optional<Phrase> p = phraseFromText(bound.note, runTemplates());
    QString reason = note;
    if (p && p->id == "n/a: %1" && p->args.size() == 1) {
      reason = localArg(p->args.front());
    } else if (bound.note == "n/a: shown once the scenario is valid") {
      reason = tr("shown once the scenario is valid");  // the scenario model's own note
    }
    reason = reason.section(" (", 0, 0);
    ts_bound_->setText(tr("<b>Reaching time the theory promises</b> (Ts bound): <b>n/a</b> — %1")
                           .arg(reason.toHtmlEscaped()));
  }
  ts_bound_->setToolTip(
      tr("Finite-time bound on the reaching time (paper Lemma 1, Eq. 37): %1").arg(note));
}

QString ControllerPanel::tsBoundText() const {
  return ts_bound_->text();
}

void ControllerPanel::setLiveNote(const QString& text, bool refused) {
  live_note_->setText(text);
  live_note_->setProperty("refused", refused);
  live_note_->style()->unpolish(live_note_);
  live_note_->style()->polish(live_note_);
  live_note_->setVisible(!text.isEmpty());
}

void ControllerPanel::setRunActive(bool active) {
  run_form_->setEditable(!active);
  if (active && !run_active_) in_force_ = params();
  run_active_ = active;
  live_box_->setVisible(active);
  apply_->setVisible(active);
  apply_->setEnabled(false);
  if (!active) setLiveNote({}, false);
}

std::vector<ControllerChange> ControllerPanel::pendingChanges() const {
  if (!run_active_) return {};
  return diffControllerParams(in_force_, params(), 0.0);
}

void ControllerPanel::applyPending() {
  if (!run_active_) return;
  QStringList problems;
  ControllerParams p;
  for (const QString& s : controller_form_->read(p)) problems << s;
  if (!problems.isEmpty()) {
    setLiveNote(tr("Not applied: %1").arg(problems.front()), true);
    return;
  }
  // Fields the engine cannot change mid-run: said once, used at the next Start.
  // The same words as the engine's refusal (betweenRunsReasons: the fields that are not live).
  const std::vector<std::string> reasons = betweenRunsReasons(in_force_, p);
  const QString later = reasons.empty() ? QString() : QString::fromStdString(reasons.front());
  const auto changes = diffControllerParams(in_force_, p, 0.0);
  apply_->setEnabled(false);
  if (!later.isEmpty() && changes.empty()) {
    setLiveNote(
        tr("Not applied to the running session: %1. It will be used at the next Start.").arg(later),
        true);
    return;
  }
  if (changes.empty()) return;  // confirmed without a change (e.g. focus left an untouched field)
  // What is sent is in force from now on: the next diff starts from it (type, beta, regressor and
  // psi0 stay as the run started).
  for (const auto& c : changes) {
    Profile unused;
    applyControllerChange(c, in_force_, unused);
  }
  emit changesCommitted(changes);
}

void ControllerPanel::updateVisibility() {
  const QString type = controller_form_->text("type");
  const QString sw = controller_form_->text("switching");
  const ControlLawInfo* law = findControlLaw(type.toStdString());
  // Every field but the type: shown when the chosen law reads it (its row of the table of laws).
  FieldForm* f = controller_form_;
  for (const FieldEntry& e : FieldIndex<ControllerParams>::get().entries()) {
    const std::string_view key = e.key;
    if (key == "type") continue;
    bool shown = !law || law->uses(key);
    // Rows that matter only with one switching function.
    if (key == "chi_n" || key == "chi_min") shown = shown && sw == "pseudo";
    if (key == "phi") shown = shown && (sw == "sat" || sw == "tanh");
    f->setRowVisible(QString::fromUtf8(key.data(), static_cast<int>(key.size())), shown);
  }
}

}  // namespace kjosim::ui
