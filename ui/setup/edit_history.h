// Undo/redo of the setup: every change of the patient profile, the exercise, the controller,
// the digital implementation and the run length (duration, continuous) is one QUndoCommand on
// a QUndoStack this class owns. A command holds the whole setup before and after the change
// (snapshots, not per-field deltas), so a profile pick, an exercise file, a waypoint drag and a
// typed value are undone the same way, and undo can never leave the panels in a mix that never
// existed.
//
// One field edit is one command: the keystrokes typed into one field merge until the field is
// left (focus out, Enter) or another field is edited; anything else (a pick, a load, a cell, a
// named action) is a command of its own. Each command is labelled with what the user did in the
// forms' words (edit_words.h: "Body mass 70 → 85 kg"), or with the action's own name
// (nameStep: "Open worst case"), and undoes exactly that. While a run locks the form (setLocked),
// Undo and Redo are disabled. The stack's clean state is "as loaded or saved": isModified()
// and modifiedChanged() drive the window title's modified mark. A part of the setup kept outside
// these panels (the Protocol tab's protocol) joins through setProtocolPart().
//
// UI thread only.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>

#include "engine/control/controller.h"
#include "engine/model/trajectory.h"
#include "engine/run/simulator.h"
#include "ui/setup/profile_panel.h"

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QUndoStack;

namespace kjosim::ui {

class ControllerPanel;
class TrajectoryPanel;

class EditHistory : public QObject {
  Q_OBJECT

 public:
  /// The whole setup as the panels show it.
  struct Snapshot {
    ProfilePanel::State profile;
    TrajectorySpec trajectory;
    ControllerParams controller;
    RunSettings run;  // the form's, with duration_s and continuous of the run controls
    std::optional<ProtocolSpec> protocol;  // the protocol part's (setProtocolPart)
    std::string fingerprint;               // equal setups have equal fingerprints
  };

  EditHistory(ProfilePanel* profile, TrajectoryPanel* trajectory, ControllerPanel* controller,
              QDoubleSpinBox* duration, QCheckBox* continuous, QObject* parent = nullptr);
  ~EditHistory() override;

  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }
  QUndoStack* stack() const { return stack_; }

  /// While a run is active the setup is locked: no undo or redo.
  void setLocked(bool locked);
  /// A new document (session opened): forgets the history, the setup now is "clean".
  void reset();
  /// The setup now is what is on disk (session saved).
  void markSaved();
  bool isModified() const;
  /// Records a change still waiting for its event to end (before a save, in tests).
  void flush();
  /// Ends the current step: the next change starts an undo step of its own (a field confirmed
  /// with Enter or focus-out does this; a ticked box does not).
  void seal();
  /// The change made in this event (not yet recorded) is one step of its own called `words`
  /// ("Open worst case", "Apply tuned gains"); flush() first to keep earlier edits apart.
  void nameStep(const QString& words);

  Snapshot snapshot() const;

  /// Writes `next`'s exercise, controller, run settings and protocol into the panels as one
  /// undoable step of its own named `words` (a verdict suggestion: "Slow the exercise to 80 %");
  /// the profile stays as it is. Earlier edits are recorded first. Nothing while locked. Returns
  /// whether the setup changed.
  bool applySetup(const Scenario& next, const QString& words);

  /// The protocol, edited outside the panels: read into every snapshot, written back by undo and
  /// redo (set), its changes named by `words` (before, after) when the fields' words say nothing.
  struct ProtocolPart {
    std::function<std::optional<ProtocolSpec>()> get;
    std::function<void(const std::optional<ProtocolSpec>&)> set;
    std::function<QString(const std::optional<ProtocolSpec>&, const std::optional<ProtocolSpec>&)>
        words;
  };
  void setProtocolPart(ProtocolPart part);
  /// The protocol part changed: `field` names the field typed into (keystrokes merge), "" for a
  /// change complete in itself (a block added, moved, removed).
  void protocolEdited(const QString& field) { onChanged(field); }

 signals:
  void modifiedChanged(bool modified);
  /// Undo or redo put the panels back (validate the scenario again).
  void restored();

 private:
  class Command;
  bool eventFilter(QObject* watched, QEvent* event) override;
  void onChanged(const QString& field);
  void restore(const Snapshot& s);
  void writePanels(const Snapshot& s);  // the panels' own change signals are not new edits
  void updateActions();

  ProfilePanel* profile_;
  TrajectoryPanel* trajectory_;
  ControllerPanel* controller_;
  ProtocolPart protocol_;
  QDoubleSpinBox* duration_;
  QCheckBox* continuous_;
  QUndoStack* stack_;
  QAction* undo_;
  QAction* redo_;
  QTimer flush_timer_;      // records the change once the event that caused it is handled
  Snapshot current_;        // the setup as last recorded
  QString pending_field_;   // the form field whose edit() announced the next change
  QString pending_name_;    // the user action that made the next change (nameStep)
  bool sealed_ = true;      // the top command takes no more keystrokes
  bool restoring_ = false;  // panels emit while undo/redo writes them: not new edits
  bool locked_ = false;
};

}  // namespace kjosim::ui
