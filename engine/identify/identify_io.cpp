#include "engine/identify/identify_io.h"

#include <nlohmann/json.hpp>

#include "engine/model/profile.h"

namespace kjosim {

namespace {

using Json = nlohmann::ordered_json;

constexpr int kReportVersion = 1;

}  // namespace

std::string identifyReportJson(const PlantFit& fit, const IdentificationRecord& record,
                               const IdentifyReportInput& in) {
  const PlantParameters table = derivePlant(*in.base);
  const double base_values[4] = {table.inertia_kgm2, table.viscous_Nms_per_rad, table.coulomb_Nm,
                                 table.gravity_Nm};
  Json j = Json::object();
  j["kind"] = "identify_report";
  j["version"] = kReportVersion;
  j["profile_file"] = in.profile_file;
  j["base_profile"] = in.base->name;
  j["date"] = record.date;
  const Recording& rec = *in.recording;
  j["recording"] = {{"file", record.recording},
                    {"sha256", rec.sha256},
                    {"rows", fit.samples_total},
                    {"sample_period_s", fit.sample_period_s},
                    {"columns",
                     {{"t", rec.time_column},
                      {"theta", rec.theta_column},
                      {"theta_unit", in.theta_unit},
                      {"current", rec.current_column}}}};
  j["window"] = {{"from_s", fit.from_s}, {"to_s", fit.to_s}};
  j["km_Nm_per_A"] = record.km_Nm_per_A;
  Json params = Json::array();
  for (std::size_t k = 0; k < fit.parameters.size(); ++k) {
    const ParameterFit& p = fit.parameters[k];
    // The base profile's value: what the tables (or its own overrides) gave before the fit.
    params.push_back({{"override", std::string("overrides.") + p.key},
                      {"symbol", p.symbol},
                      {"unit", p.unit},
                      {"value", p.value},
                      {"std_error", p.std_error},
                      {"systematic", p.systematic},
                      {"low", p.low},
                      {"high", p.high},
                      {"base_value", base_values[k]}});
  }
  j["parameters"] = std::move(params);
  j["r_squared"] = fit.r_squared;
  j["residual_rms_A"] = fit.residual_rms_A;
  j["condition_number"] = fit.condition_number;
  j["cutoff_Hz"] = fit.cutoff_Hz;
  j["motion_bandwidth_Hz"] = fit.motion_bandwidth_Hz;
  Json left_out = Json::object();
  for (int r = 0; r < static_cast<int>(LeftOut::Count); ++r)
    left_out[leftOutName(static_cast<LeftOut>(r))] = fit.left_out[static_cast<std::size_t>(r)];
  j["samples"] = {{"total", fit.samples_total},
                  {"used", fit.samples_used},
                  {"left_out", fit.samples_total - fit.samples_used},
                  {"left_out_by_reason", std::move(left_out)}};
  j["warnings"] = fit.warnings;
  return j.dump(2) + "\n";
}

}  // namespace kjosim
