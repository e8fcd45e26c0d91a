// The setup's files, for the window: open and save a session (the File menu's actions with their
// dialogs), pick a profile by name or path, load an exercise file, open a recent file, and the
// save offered before the window closes or another session replaces the setup. A session loaded
// goes into the panels through the ScenarioViews (one check); a session saved is the
// ScenarioModel's scenario, only when valid. Also the run's files: save the run as a session,
// export its recording as CSV.
//
// UI thread only. Dialogs and warnings are parented to the window.
#pragma once

#include <QObject>
#include <QString>

#include "engine/io/io.h"
#include "ui/window/session_document.h"

class QAction;
class QWidget;

namespace kjosim::ui {

class EditHistory;
class ProfilePanel;
class RunController;
class ScenarioModel;
class ScenarioViews;
class TrajectoryPanel;

class SetupFiles : public QObject {
  Q_OBJECT

 public:
  struct Parts {
    QWidget* window = nullptr;
    ScenarioModel* model = nullptr;
    ScenarioViews* views = nullptr;
    EditHistory* history = nullptr;
    SessionDocument* document = nullptr;
    ProfilePanel* profile = nullptr;
    TrajectoryPanel* trajectory = nullptr;
    RunController* run = nullptr;
  };
  SetupFiles(const Parts& parts, const ProfileDirs& dirs, QObject* parent = nullptr);

  QAction* openSessionAction() const { return open_; }
  QAction* saveSessionAction() const { return save_; }
  QAction* saveSessionAsAction() const { return save_as_; }
  /// File > Save run as session, Export run as CSV (with their dialogs).
  QAction* saveRunSessionAction() const { return save_run_; }
  QAction* exportCsvAction() const { return export_csv_; }

  bool selectProfile(const QString& name_or_path, QString* error);
  bool loadTrajectoryFile(const QString& path, QString* error);
  bool loadSessionFile(const QString& path, QString* error);
  bool saveSessionFile(const QString& path, QString* error);
  /// File > Open recent (a session, a profile or an exercise).
  void openRecent(int kind, const QString& path);
  /// Before the window closes: asks about unsaved edits or a paused run, saves if asked.
  /// False: do not close.
  bool confirmClose();
  /// Before a session replaces the setup (File > Open session, Open recent): refuses during a
  /// run, asks about unsaved edits (unless asking is off), saves if asked. False: do not open.
  bool confirmReplace();
  /// Whether to ask before discarding edits (off in tests and for a scripted quit).
  void setConfirm(bool confirm) { confirm_ = confirm; }
  /// The run's full-rate recording copied to `path` (says so in the status bar).
  bool exportCsv(const QString& path, QString* error);

 signals:
  void message(const QString& text, int timeout_ms);

 private:
  /// What the question before leaving the setup said: Cancel stays (false), Close leaves (true),
  /// Save saves to the session's file or a new one and leaves only once it is written.
  bool followAnswer(SessionDocument::CloseAnswer answer);
  Parts p_;
  ProfileDirs dirs_;
  bool confirm_ = true;
  QAction* open_ = nullptr;
  QAction* save_ = nullptr;
  QAction* save_as_ = nullptr;
  QAction* save_run_ = nullptr;
  QAction* export_csv_ = nullptr;
};

}  // namespace kjosim::ui
