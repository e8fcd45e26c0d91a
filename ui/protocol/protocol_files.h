// The protocol tab's files, in one place: protocol files (open, save, the bundled ones by name)
// and OpenSim motion files imported as an exercise (engine/io/protocol_io.h, motion_io.h). Every
// problem comes back as one line of text per problem, ready to show.
//
// Reentrant; the GUI calls them on the UI thread (the files are small).
#pragma once

#include <QList>
#include <QString>
#include <QStringList>
#include <optional>

#include "engine/io/io.h"
#include "engine/io/motion_io.h"
#include "engine/run/simulator.h"

namespace kjosim::ui {

struct BundledProtocol {
  QString name;  // the file's "name", else its base name
  QString path;
};
/// The protocols in the bundled data's profiles/protocols/ (locateData), by file name.
QList<BundledProtocol> bundledProtocols(const ProfileDirs& dirs);

/// A protocol file as a scenario (its protocol set, the run fitted), or nullopt and the problems.
std::optional<Scenario> openProtocolFile(const QString& path, const ProfileDirs& dirs,
                                         QStringList* problems);
/// Writes the scenario's protocol file atomically; false and the reason.
bool saveProtocolFile(const QString& path, const Scenario& scenario, QString* error);

/// The knee columns of a motion file (empty when its header cannot be read; *error says why).
QStringList motionFileKneeColumns(const QString& path, QString* error);
/// The motion file's column as an exercise (angles mapped to 0 deg = extended, flexion
/// positive); nullopt and the problems.
std::optional<MotionImport> importMotionFile(const QString& path, const QString& column, bool clip,
                                             QStringList* problems);

}  // namespace kjosim::ui
