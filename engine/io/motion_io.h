// OpenSim motion and storage files (.mot / .sto, docs/protocols.md): a header of key=value lines
// ending in `endheader` (inDegrees=yes|no), then tab-separated columns with `time` first. The
// knee column (knee_angle_r by default) becomes an exercise. OpenSim's gait models count knee
// flexion negative (knee_angle_r from about -120 deg to 10 deg); this project counts 0 deg =
// extended and flexion positive, so the angle is negated. Reentrant; any thread.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/io/io.h"
#include "engine/model/trajectory.h"

namespace kjosim {

struct MotionImportOptions {
  std::string column = "knee_angle_r";
  /// Samples outside 0-120 deg (after the sign change) are clipped into it, with a note; false:
  /// refused with a problem that names the worst sample.
  bool clip = false;
};

struct MotionImport {
  TrajectorySpec spec;             // type csv: samples [t_s from 0, angle_rad]
  std::vector<std::string> notes;  // what the import did: the sign change, the unit, clipping
};

std::optional<MotionImport> parseMotionFile(const std::string& text, const std::string& file,
                                            const MotionImportOptions& options, Problems& problems);
std::optional<MotionImport> loadMotionFile(const std::string& path,
                                           const MotionImportOptions& options, Problems& problems);

/// The columns of a motion file's header that hold a knee angle (names starting "knee_angle"),
/// in file order; empty when the header cannot be read.
std::vector<std::string> motionKneeColumns(const std::string& text);

}  // namespace kjosim
