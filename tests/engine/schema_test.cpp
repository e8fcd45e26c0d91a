// Field specs (schema.h): the variant a field belongs to is data (`only_for`), and what the
// reader sees agrees with it: a field of one trajectory type or human-torque mode says so at the
// start of its help ("sinusoid: ..."), and no other field looks like it does.
#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <string>

#include "engine/model/human_torque.h"
#include "engine/model/trajectory.h"
#include "engine/schema/schema.h"

using namespace kjosim;

namespace {

/// Every field's key, help and only_for, and the tokens of the choices seen.
class VariantCollector final : public FieldVisitor {
 public:
  struct Field {
    std::string help, only_for;
  };
  std::map<std::string, Field> fields;
  std::set<std::string> tokens;  // of every choice (the possible variants)

  void number(const NumberSpec& s, double&) override { add(s.key, s.help, s.only_for); }
  void optionalNumber(const NumberSpec& s, std::optional<double>&) override {
    add(s.key, s.help, s.only_for);
  }
  void integer(const IntegerSpec& s, long long&) override { add(s.key, s.help, s.only_for); }
  void flag(const FlagSpec& s, bool&) override { add(s.key, s.help, s.only_for); }
  void text(const TextSpec& s, std::string&) override { add(s.key, s.help, s.only_for); }
  void choice(const ChoiceSpec& s, std::string&) override {
    add(s.key, s.help, s.only_for);
    for (auto o : s.options) tokens.emplace(o);
  }
  void table(const TableSpec& s, std::vector<std::vector<double>>&) override {
    add(s.key, s.help, s.only_for);
  }
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view, std::string_view) override { return true; }
  void endObject() override {}

 private:
  void add(std::string_view key, std::string_view help, std::string_view only_for) {
    fields[std::string(key)] = {std::string(help), std::string(only_for)};
  }
};

template <class T>
VariantCollector collect() {
  VariantCollector c;
  T object{};
  visitFields(c, object);
  return c;
}

/// The variant named at the start of a help text ("sinusoid: ..."), "" if none.
std::string helpPrefix(const std::string& help, const std::set<std::string>& tokens) {
  const auto colon = help.find(": ");
  if (colon == std::string::npos) return {};
  const std::string head = help.substr(0, colon);
  return tokens.count(head) ? head : std::string();
}

void checkAgreement(const VariantCollector& c, const std::set<std::string>& expected_variants) {
  std::set<std::string> seen;
  for (const auto& [key, f] : c.fields) {
    INFO(key << ": help \"" << f.help << "\", only_for \"" << f.only_for << "\"");
    if (!f.only_for.empty()) {
      CHECK(c.tokens.count(f.only_for) == 1);  // a real variant token
      seen.insert(f.only_for);
    }
    CHECK(helpPrefix(f.help, c.tokens) == f.only_for);
  }
  CHECK(seen == expected_variants);
}

}  // namespace

TEST_CASE("trajectory fields name their type in only_for, and their help agrees", "[schema]") {
  const VariantCollector c = collect<TrajectorySpec>();
  checkAgreement(c, {"sinusoid", "waypoints", "ramp_hold", "csv", "motion"});
  CHECK(c.fields.at("offset_deg").only_for == "sinusoid");
  CHECK(c.fields.at("motion_file").only_for == "motion");
  CHECK(c.fields.at("repeat").only_for == "waypoints");
  CHECK(c.fields.at("repetitions").only_for == "ramp_hold");
  CHECK(c.fields.at("samples").only_for == "csv");
  CHECK(c.fields.at("name").only_for.empty());
  CHECK(c.fields.at("type").only_for.empty());
}

TEST_CASE("human torque fields name their mode in only_for, and their help agrees", "[schema]") {
  const VariantCollector c = collect<HumanTorqueData>();
  checkAgreement(c, {"constant", "sinusoid", "spasm", "spasticity"});
  CHECK(c.fields.at("seed").only_for == "spasm");
  CHECK(c.fields.at("spasm_onsets_s").only_for == "spasm");
  CHECK(c.fields.at("mode").only_for.empty());
}
