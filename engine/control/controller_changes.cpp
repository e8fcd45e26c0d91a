#include "engine/control/controller_changes.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "engine/control/control_law.h"
#include "engine/schema/schema.h"

namespace kjosim {

namespace {
// The one number that can only change between runs (the fractional memory is built from it).
constexpr std::string_view kBetweenRunsNumber = "beta";

/// Every numeric ControllerParams field, {key, address}, in the order of visitFields.
class NumberFields final : public NumericFieldVisitor {
 public:
  std::vector<std::pair<std::string_view, double*>> fields;
  void number(const NumberSpec& s, double& v) override { fields.emplace_back(s.key, &v); }
  void optionalNumber(const NumberSpec&, std::optional<double>&) override {}
  void integer(const IntegerSpec&, long long&) override {}
};

double* numberField(ControllerParams& p, const std::string& name) {
  NumberFields walk;
  visitFields(walk, p);
  for (const auto& [key, ptr] : walk.fields) {
    if (key == name && key != kBetweenRunsNumber) return ptr;
  }
  return nullptr;
}

/// The numeric fields that may change between two control steps, in visitFields order.
const std::vector<std::string>& liveNumberNames() {
  static const std::vector<std::string> names = [] {
    NumberFields walk;
    ControllerParams p;
    visitFields(walk, p);
    std::vector<std::string> n;
    for (const auto& field : walk.fields) {
      if (field.first != kBetweenRunsNumber) n.emplace_back(field.first);
    }
    return n;
  }();
  return names;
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

std::string controllerChangeCountProblem(std::size_t count) {
  if (count <= kMaxControllerChanges) return {};
  return std::to_string(count) + " changes; a session holds at most " +
         std::to_string(kMaxControllerChanges);
}

const std::vector<std::string>& controllerChangeNames() {
  // The laws' gains (as --set lists them), the drive's limit, the other live numbers, the token.
  static const std::vector<std::string> names = [] {
    const std::vector<std::string>& gains = controllerGainNames();
    auto isGain = [&](const std::string& n) {
      return std::find(gains.begin(), gains.end(), n) != gains.end();
    };
    std::vector<std::string> n;
    for (const std::string& g : liveNumberNames()) {
      if (isGain(g)) n.push_back(g);
    }
    n.emplace_back("i_max");
    for (const std::string& g : liveNumberNames()) {
      if (!isGain(g)) n.push_back(g);
    }
    n.emplace_back("switching");
    return n;
  }();
  return names;
}

std::string applyControllerChange(const ControllerChange& c, ControllerParams& params,
                                  Profile& profile) {
  if (c.name == kBetweenRunsNumber)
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
  NumberFields fa, fb;
  visitFields(fa, a);
  visitFields(fb, b);
  for (std::size_t i = 0; i < fa.fields.size(); ++i) {
    const auto& [name, va] = fa.fields[i];
    const double vb = *fb.fields[i].second;
    if (name != kBetweenRunsNumber && *va != vb) out.push_back({t_s, std::string(name), vb, {}});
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
  if (std::string too_many = controllerChangeCountProblem(changes.size()); !too_many.empty()) {
    out.push_back({"controller_changes", std::move(too_many), ""});
    return out;  // each change costs a check; refused whole, no need to look at them
  }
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
