// identified.report.json, the report `kjosim-cli identify` writes beside the identified profile
// (its name: reportPathBeside, engine/io/io.h; docs/identification.md): the four estimates with
// their standard errors and 95 % intervals beside the base profile's values, the fit's figures
// (R², residual RMS, condition number, the cutoff and the motion's bandwidth), the samples used
// and left out by reason, the warnings, and the recording's name, columns and SHA-256. No Qt;
// pure functions, any thread.
#pragma once

#include <string>

#include "engine/identify/identify.h"

namespace kjosim {

/// What the report says of the input beside the fit.
struct IdentifyReportInput {
  const Recording* recording = nullptr;
  std::string theta_unit;  // "rad" or "deg": how the angle column was read
  const Profile* base = nullptr;
  std::string profile_file;  // the identified profile's file name, as written beside it
};

/// The report's JSON text ("kind": "identify_report"), ending in a newline.
std::string identifyReportJson(const PlantFit& fit, const IdentificationRecord& record,
                               const IdentifyReportInput& input);

}  // namespace kjosim
