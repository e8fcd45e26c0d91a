// Where profiles live and how the GUI writes files: atomically, through the engine's
// writeFileAtomically (a failed write never replaces the old file). Bundled profiles are
// read-only.
//
// Plain functions, reentrant; any thread (the GUI calls them from the UI thread).
#pragma once

#include <QByteArray>
#include <QList>
#include <QString>
#include <optional>

#include "engine/io/io.h"
#include "engine/model/profile.h"
#include "engine/model/trajectory.h"

namespace kjosim::ui {

/// The user profile folder: defaultProfileDirs().user, the same folder the CLI uses
/// ($KJOSIM_USER_DIR, else QStandardPaths::AppDataLocation + "/profiles" of the GUI).
QString userProfileDir();
/// The engine's defaultProfileDirs(): bundled (build tree, or $KJOSIM_PROFILES_DIR) and user.
ProfileDirs profileDirs();
/// Bundled example trajectories (<bundled>/trajectories).
QString bundledTrajectoryDir(const ProfileDirs& dirs);
/// One bundled example exercise: its name (the file's "name", else its base name), its file and,
/// when the file reads, its spec.
struct BundledTrajectory {
  QString name;
  QString path;
  std::optional<TrajectorySpec> spec;
};
/// The bundled example exercises (*.json in bundledTrajectoryDir), by file name.
QList<BundledTrajectory> bundledTrajectories(const ProfileDirs& dirs);

/// True if path is inside the bundled folder (such files are never written).
bool isBundledPath(const QString& path, const ProfileDirs& dirs);

/// A file stem for a profile name: lower case, [a-z0-9-], e.g. "Mr X (copy)" -> "mr-x-copy".
QString fileStemFor(const QString& name);
/// <user dir>/<stem>.json, made unique with -2, -3... if taken.
QString uniqueUserProfilePath(const ProfileDirs& dirs, const QString& name);

/// Creates the folder of path if missing, then writes content with the engine's
/// writeFileAtomically (temporary file + fsync + rename). On failure returns false with the
/// reason, and the previous file, if any, is untouched.
/// fail_after_bytes >= 0 is for tests: the write stops there as if the disk were full.
bool writeFileMakingDirs(const QString& path, const QByteArray& content, QString* error,
                         qint64 fail_after_bytes = -1);

/// Saves a profile as JSON (profileToJson). Refuses an invalid profile (checkFields /
/// checkConsistency) and any path in the bundled folder; the reason goes to error.
bool saveProfile(const QString& path, const Profile& profile, const ProfileDirs& dirs,
                 QString* error, qint64 fail_after_bytes = -1);

}  // namespace kjosim::ui
