#include "kjosim/ui/profile_store.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>
#include <QStandardPaths>

namespace kjosim::ui {

QString userProfileDir() {
  const QByteArray env = qgetenv("KJOSIM_USER_DIR");
  if (!env.isEmpty()) return QString::fromLocal8Bit(env);
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/profiles";
}

ProfileDirs profileDirs() {
  ProfileDirs dirs = defaultProfileDirs();
  dirs.user = userProfileDir().toStdString();
  return dirs;
}

QString bundledTrajectoryDir(const ProfileDirs& dirs) {
  return QString::fromStdString(dirs.bundled) + "/trajectories";
}

bool isBundledPath(const QString& path, const ProfileDirs& dirs) {
  if (dirs.bundled.empty() || path.isEmpty()) return false;
  const QString bundled = QFileInfo(QString::fromStdString(dirs.bundled)).absoluteFilePath();
  const QString dir = QFileInfo(path).absoluteDir().absolutePath();
  return dir == bundled || dir.startsWith(bundled + "/");
}

QString fileStemFor(const QString& name) {
  QString stem = name.toLower();
  stem.replace(QRegularExpression("[^a-z0-9]+"), "-");
  stem.remove(QRegularExpression("^-+|-+$"));
  if (stem.isEmpty()) stem = "profile";
  return stem.left(60);
}

QString uniqueUserProfilePath(const ProfileDirs& dirs, const QString& name) {
  const QString dir = QString::fromStdString(dirs.user);
  const QString stem = fileStemFor(name);
  QString path = dir + "/" + stem + ".json";
  for (int i = 2; QFileInfo::exists(path); ++i)
    path = dir + "/" + stem + "-" + QString::number(i) + ".json";
  return path;
}

bool writeFileMakingDirs(const QString& path, const QByteArray& content, QString* error,
                         qint64 fail_after_bytes) {
  auto fail = [&](const QString& why) {
    if (error) *error = path + ": " + why;
    return false;
  };
  const QFileInfo info(path);
  if (!QDir().mkpath(info.absolutePath())) return fail("cannot create the folder");
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(file.errorString());
  const bool simulate_failure = fail_after_bytes >= 0 && fail_after_bytes < content.size();
  const QByteArray part = simulate_failure ? content.left(fail_after_bytes) : content;
  if (file.write(part) != part.size()) {
    file.cancelWriting();
    return fail(file.errorString());
  }
  if (simulate_failure) {
    file.cancelWriting();  // what QSaveFile does on a device error: commit() will not rename
    file.commit();
    return fail("write failed (simulated: no space left on device)");
  }
  if (!file.commit()) return fail(file.errorString());
  return true;
}

bool saveProfile(const QString& path, const Profile& profile, const ProfileDirs& dirs,
                 QString* error, qint64 fail_after_bytes) {
  if (isBundledPath(path, dirs)) {
    if (error) *error = "bundled profiles are read-only: use Save as or Duplicate";
    return false;
  }
  auto problems = checkFields(profile);
  for (auto& p : checkConsistency(profile)) problems.push_back(p);
  if (!problems.empty()) {
    if (error) *error = "not saved: " + QString::fromStdString(problems.front());
    return false;
  }
  return writeFileMakingDirs(path, QByteArray::fromStdString(profileToJson(profile)), error,
                             fail_after_bytes);
}

}  // namespace kjosim::ui
