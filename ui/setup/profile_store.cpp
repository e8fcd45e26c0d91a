#include "ui/setup/profile_store.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

namespace kjosim::ui {

QString userProfileDir() {
  return QString::fromStdString(defaultProfileDirs().user);
}

ProfileDirs profileDirs() {
  return defaultProfileDirs();  // the CLI's folders: one computation for both (docs/engine.md)
}

QString bundledTrajectoryDir(const ProfileDirs& dirs) {
  return QString::fromStdString(dirs.bundled) + "/trajectories";
}

QList<BundledTrajectory> bundledTrajectories(const ProfileDirs& dirs) {
  QList<BundledTrajectory> out;
  const QDir dir(bundledTrajectoryDir(dirs));
  for (const QFileInfo& f : dir.entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
    Problems problems;
    BundledTrajectory t{f.completeBaseName(), f.absoluteFilePath(),
                        loadTrajectory(f.absoluteFilePath().toStdString(), problems)};
    if (t.spec) t.name = QString::fromStdString(t.spec->name);
    out.append(std::move(t));
  }
  return out;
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
  if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
    if (error)
      *error =
          QCoreApplication::translate("ProfileStore", "%1: cannot create the folder").arg(path);
    return false;
  }
  std::string why;
  if (writeFileAtomically(path.toStdString(), content.toStdString(), &why, fail_after_bytes))
    return true;
  if (error) *error = QString::fromStdString(why);
  return false;
}

bool saveProfile(const QString& path, const Profile& profile, const ProfileDirs& dirs,
                 QString* error, qint64 fail_after_bytes) {
  if (isBundledPath(path, dirs)) {
    if (error)
      *error = QCoreApplication::translate(
          "ProfileStore", "bundled profiles are read-only: use Save as or Duplicate");
    return false;
  }
  auto problems = checkFields(profile);
  appendUnder(problems, checkConsistency(profile), "");
  if (!problems.empty()) {
    if (error)
      *error = QCoreApplication::translate("ProfileStore", "not saved: %1")
                   .arg(QString::fromStdString(problems.front().str()));
    return false;
  }
  return writeFileMakingDirs(path, QByteArray::fromStdString(profileToJson(profile)), error,
                             fail_after_bytes);
}

}  // namespace kjosim::ui
