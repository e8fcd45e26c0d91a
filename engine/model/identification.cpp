#include "engine/model/identification.h"

namespace kjosim {

namespace {

void visitValue(FieldVisitor& v, std::string_view key, std::string_view help, std::string_view unit,
                double max, IdentifiedValue& value) {
  if (v.beginObject(key, help)) {
    v.require({"value", "low", "high"});
    v.number({"value", unit, -max, max, false, false, "The estimate"}, value.value);
    v.number({"low", unit, -max, max, false, false, "Lower end of the 95 % interval"}, value.low);
    v.number({"high", unit, -max, max, false, false, "Upper end of the 95 % interval"}, value.high);
    v.endObject();
  }
}

}  // namespace

void visitFields(FieldVisitor& v, IdentificationRecord& r) {
  v.require({"recording", "recording_sha256", "inertia_kgm2", "viscous_Nms_per_rad", "coulomb_Nm",
             "gravity_Nm"});
  v.text({"recording", 255, "File name of the device recording the values were fitted to"},
         r.recording);
  v.text({"recording_sha256", 64, "SHA-256 of the recording's bytes (lowercase hex)"},
         r.recording_sha256);
  v.text({"date", 32, "Date of the fit (ISO 8601)"}, r.date);
  v.number({"from_s", "s", 0.0, 1e6, false, false, "Start of the fitted window"}, r.from_s);
  v.number({"to_s", "s", 0.0, 1e6, false, false, "End of the fitted window"}, r.to_s);
  v.number({"km_Nm_per_A", "N m/A", 0.0, 100.0, false, false,
            "Torque constant the current was scaled by (the base profile's drive)"},
           r.km_Nm_per_A);
  visitValue(v, "inertia_kgm2", "Total inertia J", "kg m^2", 100.0, r.inertia_kgm2);
  visitValue(v, "viscous_Nms_per_rad", "Total viscous damping B", "N m s/rad", 1000.0,
             r.viscous_Nms_per_rad);
  visitValue(v, "coulomb_Nm", "Total solid friction A", "N m", 1000.0, r.coulomb_Nm);
  visitValue(v, "gravity_Nm", "Gravity torque amplitude tau_g", "N m", 1000.0, r.gravity_Nm);
  v.number({"r_squared", "", -1e9, 1.0, false, false, "R^2 of the predicted current"}, r.r_squared);
  v.number({"residual_rms_A", "A", 0.0, 1e3, false, false, "RMS of the current's residual"},
           r.residual_rms_A);
  v.number({"condition_number", "", 0.0, 1e300, false, false,
            "Condition number of the column-scaled regressor"},
           r.condition_number);
  v.number({"filter_cutoff_Hz", "Hz", 0.0, 1e5, false, false,
            "Cutoff of the zero-phase low-pass applied to angle and current"},
           r.filter_cutoff_Hz);
  v.integer({"samples_used", 0, 1000000000, "Samples the fit used"}, r.samples_used);
  v.integer({"samples_left_out", 0, 1000000000, "Samples left out (see the report)"},
            r.samples_left_out);
  v.table(
      {"fit_trace",
       {{"t_s", "s", 0.0, 1e6}, {"measured_A", "A", -1e3, 1e3}, {"predicted_A", "A", -1e3, 1e3}},
       0,
       kMaxFitTraceRows,
       "The fit's chart: filtered measured and predicted current over the window"},
      r.fit_trace);
}

}  // namespace kjosim
