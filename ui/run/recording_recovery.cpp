#include "ui/run/recording_recovery.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <algorithm>

#include "engine/io/io.h"
#include "engine/io/recorder.h"

namespace kjosim::ui {

namespace {
constexpr char kPartialSuffix[] = ".partial";
}

QString recordingLockPath(const QString& recording) {
  return recording + ".lock";
}

QString recordingSessionPath(const QString& recording) {
  return recording + ".session.json";
}

namespace {
QString committedName(const QString& partial) {
  return partial.endsWith(kPartialSuffix) ? partial.chopped(int(sizeof(kPartialSuffix)) - 1)
                                          : partial;
}

/// Moves the side file of `r` (if any) to "<target>.session.json".
bool moveSideFile(const PartialRecording& r, const QString& target, QString* error) {
  if (r.session_path.isEmpty() || !QFile::exists(r.session_path)) return true;
  const QString to = recordingSessionPath(target);
  QFile::remove(to);
  if (QFile::rename(r.session_path, to)) return true;
  if (QFile::copy(r.session_path, to) && QFile::remove(r.session_path)) return true;
  if (error) *error = to + ": the setup beside the recording could not be written";
  return false;
}
}  // namespace

PartialRecording inspectPartialRecording(const QString& path) {
  PartialRecording r;
  r.path = path;
  const QFileInfo info(path);
  r.modified = info.lastModified();
  QFile f(path);  // only a regular file: a FIFO planted in the folder would block open()
  if (!whyNotReadable(path.toStdString()).empty() || !f.open(QIODevice::ReadOnly)) return r;
  // Count newlines in blocks: an hour at 1 kHz is a few hundred MB, read once.
  long long lines = 0;
  qint64 offset = 0;
  QByteArray first_line;
  while (!f.atEnd()) {
    const QByteArray block = f.read(1 << 20);
    if (block.isEmpty()) break;
    if (lines == 0 && first_line.size() < 4096) {
      const qsizetype nl = block.indexOf('\n');
      first_line += nl < 0 ? block : block.left(nl + 1);
    }
    for (qsizetype i = block.indexOf('\n'); i >= 0; i = block.indexOf('\n', i + 1)) {
      ++lines;
      r.complete_bytes = offset + i + 1;
    }
    offset += block.size();
  }
  const std::string header = first_line.toStdString();
  r.has_header = lines > 0 && isRunCsvHeader(header);
  r.rows = r.has_header ? lines - 1 : 0;
  const QString side = recordingSessionPath(committedName(path));
  if (QFile::exists(side)) {
    r.session_path = side;
    QFile sf(side);
    if (whyNotReadable(side.toStdString()).empty() && sf.open(QIODevice::ReadOnly) &&
        sf.size() < (1 << 24)) {
      const QJsonObject o = QJsonDocument::fromJson(sf.readAll()).object();
      r.patient = o.value("profile").toObject().value("name").toString();
      r.exercise = o.value("trajectory").toObject().value("name").toString();
    }
  }
  return r;
}

QList<PartialRecording> findInterruptedRecordings(const QString& dir) {
  QList<PartialRecording> found;
  const QFileInfoList files =
      QDir(dir).entryInfoList({QString("*") + kPartialSuffix}, QDir::Files, QDir::Time);
  for (const QFileInfo& fi : files) {
    const QString recording = fi.absoluteFilePath().chopped(int(sizeof(kPartialSuffix)) - 1);
    const QString lock_path = recordingLockPath(recording);
    if (QFile::exists(lock_path)) {
      QLockFile lock(lock_path);
      lock.setStaleLockTime(0);        // stale only when its process is gone, however old
      if (!lock.tryLock(0)) continue;  // a live window is writing it
      lock.unlock();                   // stale (its process is gone): removed
    }
    found.prepend(inspectPartialRecording(fi.absoluteFilePath()));  // QDir::Time = newest first
  }
  return found;
}

QString keepInterruptedRecording(const PartialRecording& r, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return QString();
  };
  if (!r.has_header) return fail(r.path + ": not a KJO Sim recording (no CSV header)");
  QFile f(r.path);
  if (f.size() > r.complete_bytes && !f.resize(r.complete_bytes))  // drop the truncated line
    return fail(r.path + ": " + f.errorString());
  QString base = r.path.chopped(int(sizeof(kPartialSuffix)) - 1);
  if (base.endsWith(".csv")) base.chop(4);
  QString target = base + "-recovered.csv";
  for (int n = 2; QFile::exists(target); ++n) target = base + QString("-recovered-%1.csv").arg(n);
  if (!f.rename(target)) return fail(target + ": " + f.errorString());
  if (!moveSideFile(r, target, error)) return QString();
  return target;
}

bool saveInterruptedRecordingAs(const PartialRecording& r, const QString& target, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!r.has_header) return fail(r.path + ": not a KJO Sim recording (no CSV header)");
  QFile f(r.path);
  if (f.size() > r.complete_bytes && !f.resize(r.complete_bytes))  // drop the truncated line
    return fail(r.path + ": " + f.errorString());
  if (QFile::exists(target) && !QFile::remove(target)) return fail(target + ": cannot be replaced");
  // A rename when the target is on the same file system; else a copy, then the cache file goes.
  if (!f.rename(target)) {
    if (!QFile::copy(r.path, target)) return fail(target + ": cannot be written");
    QFile::remove(r.path);
  }
  return moveSideFile(r, target, error);
}

bool discardInterruptedRecording(const PartialRecording& r, QString* error) {
  if (!r.session_path.isEmpty()) QFile::remove(r.session_path);
  QFile f(r.path);
  if (f.remove()) return true;
  if (error) *error = r.path + ": " + f.errorString();
  return false;
}

}  // namespace kjosim::ui
