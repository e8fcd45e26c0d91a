// The session as a document of the main window: its file (window title "name.json* — KJO Sim"
// via setWindowFilePath / setWindowModified), the recent files of the File menu (sessions,
// profiles, exercises; newest first, at most kMaxRecent each, files that are gone are dropped),
// and the question before the window closes with unsaved edits or a paused run, or before
// another session replaces a setup with unsaved edits (the same Save / Discard / Cancel).
//
// Recent files persist in the settings file (openSettings(): "recent/sessions",
// "recent/profiles", "recent/exercises") only when `remember` is true (tests keep them in
// memory); with setReadOnly (a run that quits by itself) they are read but never written.
//
// UI thread only.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <array>

class QMainWindow;
class QMenu;

namespace kjosim::ui {

class SessionDocument : public QObject {
  Q_OBJECT

 public:
  enum class Kind { Session, Profile, Exercise };
  static constexpr int kMaxRecent = 8;
  enum class CloseAnswer { Close, Save, Cancel };

  SessionDocument(QMainWindow* window, bool remember, QObject* parent = nullptr);

  /// The session file now shown ("" = not from or saved to a file); updates the title.
  void setFile(const QString& path);
  QString file() const { return file_; }
  void setModified(bool modified);
  bool isModified() const { return modified_; }

  /// Read the recent files but never write them (a scripted run leaves the settings alone).
  void setReadOnly(bool read_only) { read_only_ = read_only; }
  void addRecent(Kind kind, const QString& path);
  QStringList recent(Kind kind) const;
  /// "Open recent": one section per kind; rebuilt whenever it is about to show.
  QMenu* recentMenu() const { return menu_; }

  /// Asks (Save / Discard / Cancel) when the setup has unsaved edits or a run is paused at
  /// paused_at_s; Close when there is nothing to ask.
  CloseAnswer askBeforeClose(bool paused, double paused_at_s);
  /// Asks (Save / Open without saving / Cancel) before `what` ("another session") replaces a
  /// setup with unsaved edits; Close (go on) when there is nothing to ask.
  CloseAnswer askBeforeReplace(const QString& what);

 signals:
  void openRecent(kjosim::ui::SessionDocument::Kind kind, const QString& path);

 private:
  void updateTitle();
  void rebuildMenu();
  void store(Kind kind);
  QString unsavedWords() const;
  static CloseAnswer answerOf(int button);

  QMainWindow* window_;
  bool remember_;
  bool read_only_ = false;
  QString file_;
  bool modified_ = false;
  std::array<QStringList, 3> recent_;
  QMenu* menu_;
};

}  // namespace kjosim::ui
