// Profiles panel: pick a bundled or user profile, edit it in a generated form (field_form.h),
// see the derived plant J, B, A, τg and M = J/km update live, and save / save as / duplicate
// into the user folder (QSaveFile). Bundled profiles are read-only; an invalid profile cannot be
// saved. While a run is active the panel is read-only (changes apply at the next Start).
//
// UI thread only.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

#include "engine/io/io.h"
#include "engine/model/profile.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace kjosim::ui {

class FieldForm;

class ProfilePanel : public QWidget {
  Q_OBJECT

 public:
  ProfilePanel(const ProfileDirs& dirs, QWidget* parent = nullptr);

  /// Re-reads both folders; selects `select_path` if given (else keeps the current one).
  void reloadList(const QString& select_path = {});
  /// Selects a listed profile by file stem ("reference-adult") or path. False if not listed.
  bool selectProfile(const QString& name_or_path);
  /// Shows a profile that is not (yet) a listed file, e.g. from a session or --profile FILE.
  /// The drop-down then shows the listed file with exactly this content, or else an entry
  /// "<name>  (from session)" / "<name>  (file)" of its own (removed when another is picked).
  void setProfile(const Profile& profile, const QString& path, const QString& origin);

  /// The profile as edited (fields that do not parse keep their last good value).
  Profile profile() const;

  /// Everything undo needs to put the panel back: the file loaded, where it came from, the
  /// values shown and whether they differ from the file.
  struct State {
    Profile loaded;
    Profile shown;
    QString path;
    QString origin;
    bool modified = false;
  };
  State state() const;
  /// Puts the panel back into `state` (drop-down, form, buttons); emits changed().
  void restoreState(const State& state);
  /// Field problems of the form ("patient.body_mass_kg: must be ...").
  QStringList problems() const;
  /// Scenario problems about the profile (without the "profile." prefix) shown inline.
  void setExternalProblems(const FieldProblems& problems);
  void setEditable(bool editable);
  bool isEditable() const { return editable_; }

  QString currentPath() const { return path_; }
  /// What the drop-down shows ("Spastic adult  (bundled)", "Mine  (from session)").
  QString shownEntry() const;
  bool isBundled() const;
  bool isModified() const { return modified_; }
  FieldForm* form() const { return form_; }

  /// Saves to the current user file. Returns "" or why not (bundled, invalid, write error).
  QString save();
  /// Saves under a new name in the user folder and selects it.
  QString saveAs(const QString& name);
  /// Saves a copy named "<name> (copy)" in the user folder and selects it.
  QString duplicate();

 signals:
  void changed();
  void message(const QString& text);
  /// The user picked a profile file in the drop-down (for the recent files).
  void profileChosen(const QString& path);
  /// setEditable() changed it (a run started or ended).
  void editableChanged(bool editable);

 private:
  void onSelected(int index);
  void onEdited();
  void updateDerived();
  void updateButtons();
  void showModeFields();
  void removeUnlistedEntry();
  void loadIntoForm(const Profile& profile, const QString& path, const QString& origin);

  ProfileDirs dirs_;
  QComboBox* list_ = nullptr;
  QLabel* origin_ = nullptr;
  QLabel* description_ = nullptr;
  QLabel* derived_ = nullptr;
  QLabel* locked_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* save_as_ = nullptr;
  QPushButton* duplicate_ = nullptr;
  QPushButton* revert_ = nullptr;
  FieldForm* form_ = nullptr;
  Profile loaded_;
  QString path_;
  bool modified_ = false;
  bool editable_ = true;
  bool selecting_ = false;
};

}  // namespace kjosim::ui
