#include "kjosim/controller_changes.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "kjosim/schema.h"

namespace kjosim {

namespace {
// The numeric ControllerParams fields that may change between two control steps.
const std::vector<std::string> kNumberNames = {"rho",
                                               "k",
                                               "alpha",
                                               "Mbar",
                                               "lambda",
                                               "eta",
                                               "mu",
                                               "gamma",
                                               "chi_n",
                                               "phi",
                                               "itsmc_error_floor_rad",
                                               "sign_smoothing_rad_s"};

double* numberField(ControllerParams& p, const std::string& name) {
  const std::pair<const char*, double*> fields[] = {
      {"rho", &p.rho},
      {"k", &p.k},
      {"alpha", &p.alpha},
      {"Mbar", &p.Mbar},
      {"lambda", &p.lambda},
      {"eta", &p.eta},
      {"mu", &p.mu},
      {"gamma", &p.gamma},
      {"chi_n", &p.chi_n},
      {"phi", &p.phi},
      {"itsmc_error_floor_rad", &p.itsmc_error_floor_rad},
      {"sign_smoothing_rad_s", &p.sign_smoothing_rad_s}};
  for (const auto& [key, ptr] : fields) {
    if (name == key) return ptr;
  }
  return nullptr;
}

std::string knownList() {
  std::string list;
  for (const auto& n : controllerChangeNames()) list += (list.empty() ? "" : " ") + n;
  return list;
}
}  // namespace

std::string ControllerChange::valueText() const {
  return name == "switching" ? token : formatNumber(value);
}

const std::vector<std::string>& controllerChangeNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"rho",
                                  "k",
                                  "alpha",
                                  "Mbar",
                                  "lambda",
                                  "eta",
                                  "mu",
                                  "gamma",
                                  "chi_n",
                                  "phi",
                                  "i_max",
                                  "itsmc_error_floor_rad",
                                  "sign_smoothing_rad_s",
                                  "switching"};
    return n;
  }();
  return names;
}

std::string applyControllerChange(const ControllerChange& c, ControllerParams& params,
                                  Profile& profile) {
  if (c.name == "beta")
    return "beta can only change between runs (the fractional memory depends on it)";
  if (c.name == "switching") {
    for (std::size_t i = 0; i < kSwitchingNames.size(); ++i) {
      if (kSwitchingNames[i] == c.token) {
        params.switching = static_cast<SwitchingFunction>(i);
        return {};
      }
    }
    return "switching must be pseudo|sign|sat|tanh (got \"" + c.token + "\")";
  }
  if (!std::isfinite(c.value)) return c.name + " must be a finite number";
  if (c.name == "i_max") {
    Profile copy = profile;
    const std::string err = setNumberField(copy, "i_max_A", c.value);
    if (!err.empty()) return "i_max " + err;
    profile = std::move(copy);
    return {};
  }
  if (!numberField(params, c.name))
    return "unknown parameter \"" + c.name + "\" (known: " + knownList() + ")";
  ControllerParams copy = params;
  const std::string err = setNumberField(copy, c.name, c.value);
  if (!err.empty()) return c.name + " " + err;
  params = copy;
  return {};
}

std::vector<ControllerChange> diffControllerParams(const ControllerParams& from,
                                                   const ControllerParams& to, double t_s) {
  std::vector<ControllerChange> out;
  ControllerParams a = from, b = to;
  for (const std::string& name : kNumberNames) {
    const double va = *numberField(a, name), vb = *numberField(b, name);
    if (va != vb) out.push_back({t_s, name, vb, {}});
  }
  if (a.switching != b.switching) {
    out.push_back({t_s, "switching", 0.0,
                   std::string(kSwitchingNames[static_cast<std::size_t>(b.switching)])});
  }
  return out;
}

FieldProblems checkControllerChanges(const std::vector<ControllerChange>& changes,
                                     const ControllerParams& initial, const Profile& profile,
                                     double duration_s, bool continuous) {
  FieldProblems out;
  ControllerParams params = initial;
  Profile prof = profile;
  std::set<std::string> names_at_t;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const ControllerChange& c = changes[i];
    const std::string where = "controller_changes[" + std::to_string(i) + "]";
    if (!std::isfinite(c.t_s) || c.t_s < 0.0 || (!continuous && c.t_s > duration_s)) {
      out.push_back({where,
                     "t_s must be within the run, 0 to " +
                         (continuous ? std::string("any time") : formatNumber(duration_s) + " s"),
                     formatNumber(c.t_s) + " s"});
      continue;
    }
    if (i > 0) {
      const double before = changes[i - 1].t_s;
      if (c.t_s < before) {
        out.push_back({where, "t_s must not decrease",
                       formatNumber(c.t_s) + " s after " + formatNumber(before) + " s"});
        continue;
      }
      if (c.t_s > before) names_at_t.clear();
    }
    if (!names_at_t.insert(c.name).second) {
      out.push_back({where, c.name + " is changed twice at t = " + formatNumber(c.t_s) + " s", ""});
      continue;
    }
    if (const std::string err = applyControllerChange(c, params, prof); !err.empty())
      out.push_back({where, err, ""});
  }
  return out;
}

}  // namespace kjosim
