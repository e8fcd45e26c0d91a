// The table of control laws (engine/control/control_law.h): the one place that lists them.
#include <algorithm>
#include <stdexcept>

#include "engine/control/control_law.h"

namespace kjosim {

// Each law's factory (and own fields) live in its own file.
namespace laws {
std::unique_ptr<ControlLaw> makeFfoasmc(const ControllerParams&, const ControlLawContext&);
std::unique_ptr<ControlLaw> makeItsmc(const ControllerParams&, const ControlLawContext&);
std::unique_ptr<ControlLaw> makeIsmc(const ControllerParams&, const ControlLawContext&);
std::unique_ptr<ControlLaw> makePdGravity(const ControllerParams&, const ControlLawContext&);
void visitPdGravityFields(FieldVisitor&, ControllerParams&);
std::unique_ptr<ControlLaw> makeSuperTwisting(const ControllerParams&, const ControlLawContext&);
void visitSuperTwistingFields(FieldVisitor&, ControllerParams&);
}  // namespace laws

namespace {
/// What the sliding-mode laws read besides their gains (sliding_mode_laws.cpp), then `extra`.
std::vector<std::string_view> slidingModeSettings(std::vector<std::string_view> extra = {}) {
  std::vector<std::string_view> s = {"switching", "regressor", "psi0", "adaptation_when_saturated",
                                     "sign_smoothing_rad_s"};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

/// The sliding-mode laws' tuning box: decades around the paper's values; Mbar reaches down to
/// 0.005 A s^2/rad because the bundled plants have M = J/km between 0.02 and 0.1 (the paper's
/// Mbar = 5 is 50-200 x that); the powers and the fractional order linearly in their stable ranges.
std::vector<GainBounds> slidingModeBox(bool with_beta) {
  std::vector<GainBounds> box = {{"Mbar", 0.005, 5.0, true},  {"rho", 0.3, 300.0, true},
                                 {"k", 0.3, 100.0, true},     {"gamma", 0.01, 30.0, true},
                                 {"eta", 0.001, 1.0, true},   {"mu", 0.01, 30.0, true},
                                 {"lambda", 0.5, 0.99, false}};
  if (with_beta) box.push_back({"beta", 0.5, 0.99, false});
  return box;
}

// Overlay colours (Okabe-Ito): FFOASMC and PD share vermillion, as before the table held them.
constexpr LawChartStyle kVermillion{213, 94, 0, "vermillion"};
constexpr LawChartStyle kReddishPurple{204, 121, 167, "reddish purple"};
constexpr LawChartStyle kSkyBlue{86, 180, 233, "sky blue"};
// Okabe-Ito's yellow (240, 228, 66) darkened to read on white; black is the reference line.
constexpr LawChartStyle kDarkYellow{160, 130, 0, "dark yellow"};

std::vector<ControlLawInfo> makeTable() {
  std::vector<ControlLawInfo> t;
  t.push_back({ControllerType::Ffoasmc,
               "ffoasmc",
               "FFOASMC",
               "fractional, the paper's",
               "FFOASMC  fractional (paper)",
               {"rho", "k", "alpha", "Mbar", "lambda", "beta", "eta", "mu", "gamma", "chi_n",
                "chi_min", "phi"},
               slidingModeSettings(),
               // I^(1-beta)[g] rises like t^(1-beta): s(0) = e'(0) would understate the surface.
               {true, 1,
                ", the surface after the first control step (k I^(1-beta)[g] has already risen "
                "to nearly k g(0) there; s(0) would understate it)"},
               laws::makeFfoasmc,
               nullptr,
               {},
               kVermillion,
               slidingModeBox(true)});
  t.push_back(
      {ControllerType::Itsmc,
       "itsmc",
       "ITSMC",
       "integer terminal",
       "ITSMC  integer terminal",
       {"rho", "k", "alpha", "Mbar", "lambda", "eta", "mu", "gamma", "chi_n", "chi_min", "phi"},
       slidingModeSettings({"itsmc_error_floor_rad"}),
       {true, 0, {}},
       laws::makeItsmc,
       nullptr,
       {},
       kReddishPurple,
       slidingModeBox(false)});
  t.push_back({ControllerType::Ismc,
               "ismc",
               "ISMC",
               "linear",
               "ISMC  integer linear",
               {"rho", "k", "Mbar", "lambda", "eta", "mu", "gamma", "chi_n", "chi_min", "phi"},
               slidingModeSettings(),
               {true, 0, {}},
               laws::makeIsmc,
               nullptr,
               {},
               kSkyBlue,
               slidingModeBox(false)});
  t.push_back({ControllerType::Pd,
               "pd",
               "PD + gravity comp.",
               "PD with gravity compensation, no sliding mode",
               "PD + gravity comp.  (commercial baseline)",
               {"Kp", "Kd"},
               {},
               {false, 0,
                "Lemma 1 holds for the sliding-mode laws; PD + gravity comp. has no reaching "
                "law (its s = e' + (Kp/Kd) e is a filtered tracking error)"},
               laws::makePdGravity,
               laws::visitPdGravityFields,
               {{"Kp", "Kp  proportional gain"}, {"Kd", "Kd  derivative gain"}},
               kVermillion,
               {{"Kp", 5.0, 500.0, true}, {"Kd", 0.5, 50.0, true}}});
  t.push_back(
      {ControllerType::Sta,
       "sta",
       "STA",
       "super-twisting, second-order sliding mode",
       "STA  super-twisting (2nd-order sliding mode)",
       {"k", "Mbar", "sta_k1", "sta_k2"},
       {},
       {false, 0,
        "Lemma 1 holds for the paper's reaching law; STA's finite-time reaching has "
        "its own bound (not computed)"},
       laws::makeSuperTwisting,
       laws::visitSuperTwistingFields,
       {{"sta_k1", "k1  super-twisting gain"}, {"sta_k2", "k2  super-twisting integral gain"}},
       kDarkYellow,
       {{"Mbar", 0.005, 5.0, true},
        {"k", 0.3, 100.0, true},
        {"sta_k1", 0.1, 10.0, true},
        {"sta_k2", 2.0, 200.0, true}}});
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (static_cast<std::size_t>(t[i].type) != i) throw std::logic_error("law table out of order");
  }
  return t;
}

}  // namespace

bool ControlLawInfo::uses(std::string_view key) const {
  return std::find(gains.begin(), gains.end(), key) != gains.end() ||
         std::find(settings.begin(), settings.end(), key) != settings.end();
}

const std::vector<ControlLawInfo>& controlLaws() {
  static const std::vector<ControlLawInfo> table = makeTable();
  return table;
}

const ControlLawInfo& controlLaw(ControllerType type) {
  return controlLaws().at(static_cast<std::size_t>(type));
}

const ControlLawInfo* findControlLaw(std::string_view token) {
  for (const ControlLawInfo& law : controlLaws()) {
    if (law.token == token) return &law;
  }
  return nullptr;
}

std::string controlLawTokens(std::string_view separator) {
  std::string out;
  for (const ControlLawInfo& law : controlLaws()) {
    if (!out.empty()) out += separator;
    out += law.token;
  }
  return out;
}

const std::vector<std::string>& controllerGainNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const FieldEntry& e : FieldIndex<ControllerParams>::get().entries()) {
      if (!e.numeric()) continue;
      for (const ControlLawInfo& law : controlLaws()) {
        if (std::find(law.gains.begin(), law.gains.end(), e.key) != law.gains.end()) {
          out.push_back(e.path);
          break;
        }
      }
    }
    return out;
  }();
  return names;
}

}  // namespace kjosim
