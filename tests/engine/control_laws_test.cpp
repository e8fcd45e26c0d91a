// The table of control laws (kjosim/control_law.h): each row, the names every reader takes from
// it, and the laws' tokens through a session file.
#include "kjosim/control_law.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "kjosim/controller_changes.h"
#include "test_support.h"

using namespace kjosim;

namespace {
using Keys = std::vector<std::string_view>;

/// Every key of visitFields(ControllerParams), in order.
std::vector<std::string> controllerKeys() {
  struct Walk final : NumericFieldVisitor {
    std::vector<std::string> keys;
    void number(const NumberSpec& s, double&) override { keys.emplace_back(s.key); }
    void optionalNumber(const NumberSpec& s, std::optional<double>&) override {
      keys.emplace_back(s.key);
    }
    void integer(const IntegerSpec& s, long long&) override { keys.emplace_back(s.key); }
    void choice(const ChoiceSpec& s, std::string&) override { keys.emplace_back(s.key); }
  } walk;
  ControllerParams p;
  visitFields(walk, p);
  return walk.keys;
}

const Keys kSlidingSettings = {"switching", "regressor", "psi0", "sign_smoothing_rad_s"};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : " ") + n;
  return out;
}
}  // namespace

TEST_CASE("the table: one row per ControllerType, each key a ControllerParams field",
          "[control_laws]") {
  const auto keys = controllerKeys();
  std::set<std::string_view> tokens, labels;
  for (std::size_t i = 0; i < controlLaws().size(); ++i) {
    const ControlLawInfo& law = controlLaws()[i];
    CAPTURE(law.token);
    CHECK(static_cast<std::size_t>(law.type) == i);
    CHECK(&controlLaw(law.type) == &law);
    CHECK(findControlLaw(law.token) == &law);
    CHECK(tokens.insert(law.token).second);
    CHECK(labels.insert(law.label).second);
    CHECK_FALSE(law.description.empty());
    CHECK(law.choice_label.substr(0, law.label.size()) == law.label);
    REQUIRE(law.make != nullptr);
    for (auto list : {law.gains, law.settings}) {
      for (std::string_view key : list) {
        CAPTURE(key);
        CHECK(std::find(keys.begin(), keys.end(), key) != keys.end());
        CHECK(key != "type");
      }
    }
  }
  CHECK(findControlLaw("bogus") == nullptr);
}

TEST_CASE("the sliding-mode laws' rows", "[control_laws]") {
  const ControlLawInfo& f = controlLaw(ControllerType::Ffoasmc);
  CHECK(f.token == "ffoasmc");
  CHECK(f.label == "FFOASMC");
  CHECK(f.gains ==
        Keys{"rho", "k", "alpha", "Mbar", "lambda", "beta", "eta", "mu", "gamma", "chi_n", "phi"});
  CHECK(f.settings == kSlidingSettings);
  CHECK(f.reaching_bound.applies);
  CHECK(f.reaching_bound.after_steps == 1);  // s(h): I^(1-beta)[g] has risen by then

  const ControlLawInfo& i = controlLaw(ControllerType::Itsmc);
  CHECK(i.token == "itsmc");
  CHECK(i.label == "ITSMC");
  CHECK(i.gains ==
        Keys{"rho", "k", "alpha", "Mbar", "lambda", "eta", "mu", "gamma", "chi_n", "phi"});
  CHECK(i.settings ==
        Keys{"switching", "regressor", "psi0", "sign_smoothing_rad_s", "itsmc_error_floor_rad"});
  CHECK(i.reaching_bound.applies);
  CHECK(i.reaching_bound.after_steps == 0);

  const ControlLawInfo& l = controlLaw(ControllerType::Ismc);
  CHECK(l.token == "ismc");
  CHECK(l.label == "ISMC");
  CHECK(l.gains == Keys{"rho", "k", "Mbar", "lambda", "eta", "mu", "gamma", "chi_n", "phi"});
  CHECK(l.settings == kSlidingSettings);
  CHECK(l.reaching_bound.applies);
  CHECK(l.reaching_bound.after_steps == 0);
  CHECK_FALSE(l.uses("alpha"));
  CHECK_FALSE(l.uses("beta"));
}

TEST_CASE("the names the CLI and the live changes list come from the table, in file order",
          "[control_laws]") {
  CHECK(joined(controllerGainNames()) == "rho k alpha Mbar lambda beta eta mu gamma chi_n phi");
  // The live-change names: the gains but beta, the drive's limit, the other numbers, the token
  // (the order of the "known:" list in messages).
  CHECK(joined(controllerChangeNames()) ==
        "rho k alpha Mbar lambda eta mu gamma chi_n phi i_max itsmc_error_floor_rad "
        "sign_smoothing_rad_s switching");
  CHECK(controlLawTokens("|") == "ffoasmc|itsmc|ismc");
}

TEST_CASE("every law's token round-trips through a session file", "[control_laws]") {
  for (const ControlLawInfo& law : controlLaws()) {
    CAPTURE(law.token);
    Scenario sc = test::defaultScenario();
    sc.controller.type = law.type;
    const std::string json = sessionToJson(sc);
    CHECK(json.find("\"type\": \"" + std::string(law.token) + "\"") != std::string::npos);
    Problems problems;
    const auto back = parseSession(json, "session.json", {}, problems);
    REQUIRE(problems.empty());
    REQUIRE(back.has_value());
    CHECK(back->controller.type == law.type);
  }
  // An unknown token is refused with the table's list.
  Scenario sc = test::defaultScenario();
  std::string json = sessionToJson(sc);
  const std::string from = "\"type\": \"ffoasmc\"";
  json.replace(json.find(from), from.size(), "\"type\": \"nope\"");
  Problems problems;
  CHECK_FALSE(parseSession(json, "session.json", {}, problems).has_value());
  REQUIRE_FALSE(problems.empty());
  CHECK(problems.front().str().find("ffoasmc") != std::string::npos);
}
