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
};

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

/// Deletes a partial recording; false and the reason in *error if it could not be removed.
bool discardInterruptedRecording(const PartialRecording& recording, QString* error);

}  // namespace kjosim::ui
