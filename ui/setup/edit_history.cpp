#include "ui/setup/edit_history.h"

#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>
#include <QTableWidget>
#include <QTimer>
#include <QUndoStack>

#include "engine/io/io.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/edit_words.h"
#include "ui/setup/field_form.h"
#include "ui/setup/trajectory_panel.h"

namespace kjosim::ui {

namespace {
Scenario setupOf(const EditHistory::Snapshot& s) {
  return Scenario{s.profile.shown, s.trajectory, s.controller, s.run, {}};
}

/// Every field of a protocol as text (equal protocols, equal text).
std::string protocolFingerprint(const std::optional<ProtocolSpec>& spec) {
  if (!spec) return "-";
  std::string out = spec->name + "\n" + spec->description + "\n";
  const FieldIndex<ProtocolBlock>& index = FieldIndex<ProtocolBlock>::get();
  for (const ProtocolBlock& b : spec->blocks) {
    for (const FieldEntry& e : index.entries()) out += index.text(b, e) + ",";
    out += b.exercise_ref + "\n" + trajectoryToJson(b.exercise) + "\n";
  }
  return out;
}
}  // namespace

class EditHistory::Command : public QUndoCommand {
 public:
  /// `name`: what the user did when it was one action ("Open worst case"); else the words come
  /// from the fields that changed.
  Command(EditHistory* owner, Snapshot before, Snapshot after, QString field, bool mergeable,
          QString name)
      : owner_(owner),
        before_(std::move(before)),
        after_(std::move(after)),
        field_(std::move(field)),
        mergeable_(mergeable),
        name_(std::move(name)) {
    describe();
  }
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const Command*>(other);
    // Keystrokes into one field merge, and only while they change nothing this step did not
    // (a field's default may follow the first keystroke: the exercise's start).
    if (!o->mergeable_ || o->field_ != field_ || field_.isEmpty() || !name_.isEmpty()) return false;
    for (const QString& p : o->paths_) {
      if (!paths_.contains(p)) return false;
    }
    after_ = o->after_;
    describe();
    return true;
  }
  void undo() override { owner_->restore(before_); }
  void redo() override {
    if (first_redo_) {  // push(): the panels already show `after`
      first_redo_ = false;
      return;
    }
    owner_->restore(after_);
  }

 private:
  void describe() {
    const SetupChange change = describeSetupChange(setupOf(before_), setupOf(after_));
    paths_ = change.paths;
    QString words = !name_.isEmpty() ? name_ : change.words;
    if (words.isEmpty() && owner_->protocol_.words)
      words = owner_->protocol_.words(before_.protocol, after_.protocol);
    if (words.isEmpty())
      words = QCoreApplication::translate("EditHistory",
                                          "change of the setup");  // e.g. only the profile's file
    setText(words);
  }
  EditHistory* owner_;
  Snapshot before_, after_;
  QString field_;
  bool mergeable_;
  QString name_;
  QStringList paths_;
  bool first_redo_ = true;
};

EditHistory::EditHistory(ProfilePanel* profile, TrajectoryPanel* trajectory,
                         ControllerPanel* controller, QDoubleSpinBox* duration,
                         QCheckBox* continuous, QObject* parent)
    : QObject(parent),
      profile_(profile),
      trajectory_(trajectory),
      controller_(controller),
      duration_(duration),
      continuous_(continuous),
      stack_(new QUndoStack(this)) {
  undo_ = new QAction(tr("Undo"), this);
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = new QAction(tr("Redo"), this);
  // Ctrl+Shift+Z everywhere (QKeySequence::Redo is Ctrl+Y on some platforms), Ctrl+Y too.
  redo_->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  connect(undo_, &QAction::triggered, this, [this] {
    if (locked_) return;
    flush();  // the keystrokes just typed are the edit to undo
    stack_->undo();
  });
  connect(redo_, &QAction::triggered, this, [this] {
    if (locked_) return;
    flush();
    stack_->redo();
  });
  connect(stack_, &QUndoStack::canUndoChanged, this, &EditHistory::updateActions);
  connect(stack_, &QUndoStack::canRedoChanged, this, &EditHistory::updateActions);
  connect(stack_, &QUndoStack::indexChanged, this, &EditHistory::updateActions);
  connect(stack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });

  // Field edits name their field (keystrokes into one field merge); any other change of a panel
  // (a profile picked, an exercise file, a table cell, a drag) is recorded from changed().
  // Both are recorded once the event that caused them has been handled, when the panels are
  // consistent again.
  auto field = [this](const QString& prefix) {
    return [this, prefix](const QString& path) { onChanged(prefix + path); };
  };
  connect(profile_->form(), &FieldForm::edited, this, field("profile."));
  connect(trajectory_->form(), &FieldForm::edited, this, field("trajectory."));
  connect(controller_->controllerForm(), &FieldForm::edited, this, field("controller."));
  connect(controller_->runForm(), &FieldForm::edited, this, field("run."));
  connect(duration_, &QDoubleSpinBox::valueChanged, this, [this] { onChanged("run.duration_s"); });
  connect(continuous_, &QCheckBox::toggled, this, [this] { onChanged("run.continuous"); });
  // A cell edited is complete in itself (no field name: never merged); a table the panel fills
  // anew (an exercise loaded) is the panel's change, not an edit of its last cell.
  connect(trajectory_->waypointTable(), &QTableWidget::itemChanged, this,
          [this](QTableWidgetItem* item) {
            if (item) onChanged({});
          });
  connect(trajectory_->preview(), &TrajectoryPreview::handleMoved, this,
          [this](int index) { onChanged(QString("trajectory.drag.%1").arg(index)); });
  connect(profile_, &ProfilePanel::changed, this, [this] { onChanged({}); });
  connect(trajectory_, &TrajectoryPanel::changed, this, [this] { onChanged({}); });
  // A tuned set applied (ControllerPanel::replaceParams): one step of its own, never merged.
  connect(controller_, &ControllerPanel::paramsReplaced, this,
          [this] { nameStep(tr("Apply tuned gains")); });
  // Leaving a field (focus out, Enter) or releasing a dragged point ends that edit.
  for (FieldForm* form : {profile_->form(), trajectory_->form(), controller_->controllerForm(),
                          controller_->runForm()}) {
    for (QLineEdit* e : form->findChildren<QLineEdit*>()) {
      connect(e, &QLineEdit::editingFinished, this, &EditHistory::seal);
      e->installEventFilter(this);
    }
  }
  trajectory_->preview()->viewport()->installEventFilter(this);
  flush_timer_.setSingleShot(true);
  flush_timer_.setInterval(0);
  connect(&flush_timer_, &QTimer::timeout, this, &EditHistory::flush);
  current_ = snapshot();
  updateActions();
}

EditHistory::~EditHistory() = default;

bool EditHistory::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride && qobject_cast<QLineEdit*>(watched)) {
    // A field would take Ctrl+Z / Ctrl+Shift+Z for its own text undo; in the setup forms they
    // undo the setup (a whole field edit at a time), so the field does not claim them.
    auto* key = static_cast<QKeyEvent*>(event);
    const QKeyCombination combo = key->keyCombination();
    if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) ||
        combo == QKeyCombination(Qt::CTRL | Qt::SHIFT, Qt::Key_Z) ||
        combo == QKeyCombination(Qt::CTRL, Qt::Key_Y)) {
      return true;  // not accepted: the window's Undo/Redo shortcut runs
    }
    return QObject::eventFilter(watched, event);
  }
  // After the view has handled the release (its last move is then recorded first).
  if (event->type() == QEvent::MouseButtonRelease && watched == trajectory_->preview()->viewport())
    QTimer::singleShot(0, this, &EditHistory::seal);
  return QObject::eventFilter(watched, event);
}

EditHistory::Snapshot EditHistory::snapshot() const {
  Snapshot s;
  s.profile = profile_->state();
  s.trajectory = trajectory_->spec();
  s.controller = controller_->params();
  RunSettings run;
  run.duration_s = duration_->value();
  run.continuous = continuous_->isChecked();
  s.run = controller_->runSettings(run);
  if (protocol_.get) s.protocol = protocol_.get();
  const Scenario sc{s.profile.shown, s.trajectory, s.controller, s.run, {}};
  s.fingerprint = sessionToJson(sc) + "\n" + profileToJson(s.profile.loaded) + "\n" +
                  s.profile.path.toStdString() + (s.profile.modified ? "\n*" : "\n") +
                  protocolFingerprint(s.protocol);
  return s;
}

void EditHistory::onChanged(const QString& field) {
  if (restoring_) return;
  // A panel's changed() comes before its form's edited() names the field: the change is
  // recorded once the event is handled, under the field's name if one was given.
  if (!field.isEmpty()) pending_field_ = field;
  if (!flush_timer_.isActive()) flush_timer_.start();
  updateActions();  // Undo is available at once, before the change is recorded
}

void EditHistory::nameStep(const QString& words) {
  if (restoring_) return;
  pending_name_ = words;
  if (!flush_timer_.isActive()) flush_timer_.start();
  updateActions();
}

void EditHistory::flush() {
  flush_timer_.stop();
  const QString field = pending_field_;
  const QString name = pending_name_;
  pending_field_.clear();
  pending_name_.clear();
  if (restoring_) return;
  Snapshot now = snapshot();
  if (now.fingerprint == current_.fingerprint) return;  // no change after all
  const bool mergeable = !sealed_ && !field.isEmpty() && name.isEmpty();
  sealed_ = field.isEmpty() || !name.isEmpty();  // a load, pick or named action is complete
  Snapshot before = std::move(current_);
  current_ = now;
  stack_->push(new Command(this, std::move(before), std::move(now), field, mergeable, name));
}

void EditHistory::restore(const Snapshot& s) {
  writePanels(s);
  flush_timer_.stop();
  pending_field_.clear();
  pending_name_.clear();
  current_ = snapshot();
  sealed_ = true;
  emit restored();
}

bool EditHistory::applySetup(const Scenario& next, const QString& words) {
  if (locked_) return false;
  flush();  // what was typed before is a step of its own
  Snapshot target = current_;
  target.trajectory = next.trajectory;
  target.controller = next.controller;
  target.run = next.run;
  target.protocol = next.protocol;
  writePanels(target);
  Snapshot now = snapshot();
  if (now.fingerprint == current_.fingerprint) return false;
  Snapshot before = std::move(current_);
  current_ = now;
  sealed_ = true;
  stack_->push(new Command(this, std::move(before), std::move(now), {}, false, words));
  emit restored();  // the views read the panels into the model
  return true;
}

void EditHistory::writePanels(const Snapshot& s) {
  restoring_ = true;
  const Snapshot now = snapshot();
  if (profileToJson(now.profile.shown) != profileToJson(s.profile.shown) ||
      profileToJson(now.profile.loaded) != profileToJson(s.profile.loaded) ||
      now.profile.path != s.profile.path || now.profile.modified != s.profile.modified) {
    profile_->restoreState(s.profile);
  }
  if (trajectoryToJson(now.trajectory) != trajectoryToJson(s.trajectory))
    trajectory_->restoreSpec(s.trajectory);
  controller_->setParams(s.controller);
  controller_->setRunSettings(s.run);
  duration_->setValue(s.run.duration_s);
  continuous_->setChecked(s.run.continuous);
  if (protocol_.set && protocolFingerprint(now.protocol) != protocolFingerprint(s.protocol))
    protocol_.set(s.protocol);
  restoring_ = false;
}

void EditHistory::setProtocolPart(ProtocolPart part) {
  protocol_ = std::move(part);
  current_ = snapshot();  // the protocol as it is now is the start of its history
}

void EditHistory::setLocked(bool locked) {
  locked_ = locked;
  updateActions();
}

void EditHistory::seal() {
  flush();
  sealed_ = true;
}

void EditHistory::reset() {
  flush_timer_.stop();
  pending_field_.clear();
  pending_name_.clear();
  stack_->clear();
  current_ = snapshot();
  sealed_ = true;
  updateActions();
  emit modifiedChanged(false);
}

void EditHistory::markSaved() {
  flush();
  stack_->setClean();
}

bool EditHistory::isModified() const {
  return !stack_->isClean();
}

void EditHistory::updateActions() {
  undo_->setEnabled(!locked_ && (stack_->canUndo() || flush_timer_.isActive()));
  redo_->setEnabled(!locked_ && stack_->canRedo());
  undo_->setText(stack_->canUndo() ? tr("Undo %1").arg(stack_->undoText()) : tr("Undo"));
  redo_->setText(stack_->canRedo() ? tr("Redo %1").arg(stack_->redoText()) : tr("Redo"));
  undo_->setToolTip(locked_ ? tr("Stop the run to undo setup changes") : undo_->text());
}

}  // namespace kjosim::ui
