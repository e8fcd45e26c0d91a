// Recordings left by a crashed session. A run's full-rate CSV is written as "<name>.partial" and
// renamed when the run ends, and the window removes its own recordings when it closes; so a
// ".partial" file found in the recordings folder at startup was left by a session that did not
// end normally. While a window owns a recording it holds "<name>.lock" (QLockFile), so the
// recording of another, live instance is not mistaken for one: a lock whose process is gone is
// stale and removed.
//
// Plain functions on files; call them from one thread (the UI thread).
#pragma once

#include <QDateTime>
#include <QList>
#include <QString>

namespace kjosim::ui {

struct PartialRecording {
  QString path;               // ".../run-20260101-101010-123.csv.partial"
  QDateTime modified;         // last write: about when the session ended
  long long rows = 0;         // complete data rows after the header
  qint64 complete_bytes = 0;  // up to and including the last newline
  bool has_header = false;    // the first line is the engine's CSV header
  QString session_path;       // the side file with the run's setup, "" if there is none
  QString patient;            // the profile's and the exercise's names from the side file
  QString exercise;
};

/// The side file written beside a recording when its run starts: the whole setup as a session
/// (kjosim-cli run --session accepts it), so a recording left by a crash says whose it is and
/// its setup can be restored. `recording` is the committed name (".../run-....csv").
QString recordingSessionPath(const QString& recording);

/// The lock file a window holds while it owns `recording` (the committed name).
QString recordingLockPath(const QString& recording);

/// Reads one partial recording: header check, complete rows, where the last complete line ends.
PartialRecording inspectPartialRecording(const QString& path);

/// The ".partial" files in dir not owned by a live process, oldest first. Removes stale locks.
QList<PartialRecording> findInterruptedRecordings(const QString& dir);

/// Keeps a partial recording as CSV: drops a truncated last line, renames it to
/// "<name>-recovered.csv" (or "-recovered-2.csv", ... if taken). Returns the new path, or "" and
/// the reason in *error (no header: not a recording the GUI wrote).
QString keepInterruptedRecording(const PartialRecording& recording, QString* error);

/// Like keepInterruptedRecording, but to `target` (replaced if it exists; e.g. a file the user
/// chose with Save as), with the side file as "<target>.session.json". Returns false and why.
bool saveInterruptedRecordingAs(const PartialRecording& recording, const QString& target,
                                QString* error);

/// Deletes a partial recording and its side file; false and the reason if it could not.
bool discardInterruptedRecording(const PartialRecording& recording, QString* error);

}  // namespace kjosim::ui
