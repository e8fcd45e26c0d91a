// The identification section of the clinic report (issue 26): when the session's profile carries
// an identification (Profile::identification, engine/model/identification.h), the recording it
// came from (name, SHA-256, date, the fitted window), the four estimates with their 95 %
// intervals beside the values the population tables give, the fit's figures (R², residual RMS,
// condition number, cutoff, samples used and left out) and the fit chart drawn from the record's
// fit_trace: the measured and the predicted current, and the residual. It draws the record as
// it is: it fits nothing and needs no recording.
//
// UI thread only (the charts are widgets).
#pragma once

#include <optional>

#include "engine/model/profile.h"
#include "ui/report/report_painter.h"

namespace kjosim::ui {

/// The section's title (the report's heading of it).
QString identificationSectionTitle();
/// The section of `profile`'s identification, or nullopt when it carries none.
std::optional<ReportSection> identificationReportSection(const Profile& profile);

}  // namespace kjosim::ui
