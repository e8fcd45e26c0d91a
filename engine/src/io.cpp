#include "kjosim/io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace kjosim {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr int kFormatVersion = 1;

std::string shortJson(const Json& j) {
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::string typeName(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "true/false";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "text";
  if (j.is_array()) return "a list";
  return "an object";
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

// Reads a JSON object into a config struct through its visitFields(), collecting problems.
class JsonReader final : public FieldVisitor {
 public:
  JsonReader(const Json& root, std::string file, std::string root_path, Problems& problems,
             std::initializer_list<std::string_view> extra_root_keys)
      : file_(std::move(file)), problems_(problems) {
    frames_.push_back({&root, std::move(root_path), {}, {}, {}});
    for (auto k : extra_root_keys) frames_.back().known.insert(std::string(k));
  }

  void finish() { closeFrame(); }

  void require(std::initializer_list<std::string_view> keys) override {
    for (auto k : keys) frames_.back().required.insert(std::string(k));
  }

  void number(const NumberSpec& spec, double& value) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_number()) return wrongType(spec.key, "a number", *j);
    const double v = j->get<double>();
    const std::string rule = checkNumber(spec, v);
    if (!rule.empty()) return add(spec.key, rule + " (got " + formatNumber(v) + ")");
    value = v;
  }
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    const Json* j = find(spec.key);
    if (!j || j->is_null()) return;  // absent or null: derived
    double v = 0.0;
    const std::size_t before = problems_.size();
    number(spec, v);
    if (problems_.size() == before) value = v;
  }
  void integer(const IntegerSpec& spec, long long& value) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_number_integer() && !j->is_number_unsigned()) {
      return wrongType(spec.key, "a whole number", *j);
    }
    const long long v = j->is_number_unsigned() && j->get<unsigned long long>() > 9e18
                            ? spec.max + 1
                            : j->get<long long>();
    if (v < spec.min || v > spec.max) {
      return add(spec.key, "must be a whole number from " + std::to_string(spec.min) + " to " +
                               std::to_string(spec.max) + " (got " + shortJson(*j) + ")");
    }
    value = v;
  }
  void flag(const FlagSpec& spec, bool& value) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_boolean()) return wrongType(spec.key, "true or false", *j);
    value = j->get<bool>();
  }
  void text(const TextSpec& spec, std::string& value) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_string()) return wrongType(spec.key, "text", *j);
    const auto& s = j->get_ref<const std::string&>();
    if (s.size() > spec.max_length) {
      return add(spec.key, "must be at most " + std::to_string(spec.max_length) +
                               " characters (got " + std::to_string(s.size()) + ")");
    }
    value = s;
  }
  void choice(const ChoiceSpec& spec, std::string& token) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_string()) return wrongType(spec.key, "one of " + options(spec), *j);
    const auto& s = j->get_ref<const std::string&>();
    if (std::find(spec.options.begin(), spec.options.end(), s) == spec.options.end()) {
      return add(spec.key, "must be one of " + options(spec) + " (got \"" + s + "\")");
    }
    token = s;
  }
  void table(const TableSpec& spec, std::vector<std::vector<double>>& rows) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_array()) return wrongType(spec.key, "a list", *j);
    const std::size_t cols = spec.columns.size();
    if (j->size() < spec.min_rows || j->size() > spec.max_rows) {
      return add(spec.key, "must have " + std::to_string(spec.min_rows) + " to " +
                               std::to_string(spec.max_rows) + " rows (got " +
                               std::to_string(j->size()) + ")");
    }
    std::vector<std::vector<double>> out;
    bool ok = true;
    for (std::size_t r = 0; r < j->size() && ok; ++r) {
      const Json& row = (*j)[r];
      const std::string where = std::string(spec.key) + "[" + std::to_string(r) + "]";
      std::vector<double> values;
      if (cols == 1 && row.is_number()) {
        values.push_back(row.get<double>());
      } else if (!row.is_array() || row.size() != cols) {
        add(where, "must be a list of " + std::to_string(cols) + " numbers [" + columnNames(spec) +
                       "] (got " + shortJson(row) + ")");
        ok = false;
        break;
      } else {
        for (const Json& cell : row) {
          if (!cell.is_number()) {
            add(where, "must hold numbers only (got " + shortJson(cell) + ")");
            ok = false;
            break;
          }
          values.push_back(cell.get<double>());
        }
      }
      for (std::size_t c = 0; c < values.size() && ok; ++c) {
        const std::string rule = checkNumber(spec.columns[c], values[c]);
        if (!rule.empty()) {
          add(where + "." + std::string(spec.columns[c].key),
              rule + " (got " + formatNumber(values[c]) + ")");
          ok = false;
        }
      }
      out.push_back(std::move(values));
    }
    if (ok) rows = std::move(out);
  }
  bool beginObject(std::string_view key, std::string_view) override {
    const Json* j = find(key);
    const std::string path = pathOf(key);
    if (!j) {
      frames_.push_back({nullptr, path, {}, {}, {}});
      return true;  // absent: the fields keep their defaults (missing required ones reported)
    }
    if (!j->is_object()) {
      wrongType(key, "an object { ... }", *j);
      frames_.push_back({nullptr, path, {}, {}, {}});
      return true;
    }
    frames_.push_back({j, path, {}, {}, {}});
    return true;
  }
  void endObject() override {
    closeFrame();
    frames_.pop_back();
  }

 private:
  struct Frame {
    const Json* object;
    std::string path;
    std::set<std::string> known;
    std::set<std::string> required;
    std::set<std::string> seen;
  };

  const Json* find(std::string_view key) {
    Frame& f = frames_.back();
    f.known.insert(std::string(key));
    if (!f.object) return nullptr;
    auto it = f.object->find(std::string(key));
    if (it == f.object->end()) return nullptr;
    f.seen.insert(std::string(key));
    return &*it;
  }
  void closeFrame() {
    Frame& f = frames_.back();
    const bool present = f.object != nullptr;
    if (!present) return;  // the parent reports a missing required object
    for (auto it = f.object->begin(); it != f.object->end(); ++it) {
      if (f.known.count(it.key())) continue;
      std::string best;
      std::size_t best_d = 3;
      for (const auto& k : f.known) {
        const std::size_t d = editDistance(k, it.key());
        if (d < best_d) {
          best_d = d;
          best = k;
        }
      }
      add(it.key(),
          best.empty() ? "unknown field" : "unknown field (did you mean \"" + best + "\"?)");
    }
    // After the unknown keys: a misspelt key usually explains the missing one.
    for (const auto& r : f.required) {
      if (!f.seen.count(r)) add(r, "is missing (required)");
    }
  }
  std::string pathOf(std::string_view key) const {
    const std::string& base = frames_.back().path;
    return base.empty() ? std::string(key) : base + "." + std::string(key);
  }
  void add(std::string_view key, std::string what) {
    problems_.push_back({file_, pathOf(key), std::move(what)});
  }
  void wrongType(std::string_view key, const std::string& expected, const Json& got) {
    add(key, "must be " + expected + " (got " + typeName(got) + " " + shortJson(got) + ")");
  }
  static std::string options(const ChoiceSpec& spec) {
    std::string s;
    for (auto o : spec.options) s += (s.empty() ? "\"" : ", \"") + std::string(o) + "\"";
    return s;
  }
  static std::string columnNames(const TableSpec& spec) {
    std::string s;
    for (const auto& c : spec.columns) s += (s.empty() ? "" : ", ") + std::string(c.key);
    return s;
  }

  std::string file_;
  Problems& problems_;
  std::vector<Frame> frames_;
};

// Writes a config struct as JSON through its visitFields().
class JsonWriter final : public FieldVisitor {
 public:
  JsonWriter() { stack_.push_back(&root_); }
  Json take() { return std::move(root_); }
  void require(std::initializer_list<std::string_view>) override {}
  void number(const NumberSpec& s, double& v) override { put(s.key, v); }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    if (v) put(s.key, *v);
  }
  void integer(const IntegerSpec& s, long long& v) override { put(s.key, v); }
  void flag(const FlagSpec& s, bool& v) override { put(s.key, v); }
  void text(const TextSpec& s, std::string& v) override { put(s.key, v); }
  void choice(const ChoiceSpec& s, std::string& token) override { put(s.key, token); }
  void table(const TableSpec& s, std::vector<std::vector<double>>& rows) override {
    Json arr = Json::array();
    for (const auto& r : rows) {
      if (s.columns.size() == 1 && r.size() == 1) {
        arr.push_back(r[0]);
      } else {
        arr.push_back(r);
      }
    }
    put(s.key, std::move(arr));
  }
  bool beginObject(std::string_view key, std::string_view) override {
    Json& obj = (*stack_.back())[std::string(key)];
    obj = Json::object();
    stack_.push_back(&obj);
    return true;
  }
  void endObject() override { stack_.pop_back(); }

 private:
  template <class T>
  void put(std::string_view key, T&& v) {
    (*stack_.back())[std::string(key)] = std::forward<T>(v);
  }
  Json root_ = Json::object();
  std::vector<Json*> stack_;
};

// Documentation rows through visitFields().
class DocWriter final : public FieldVisitor {
 public:
  explicit DocWriter(std::string& out) : out_(out) {}
  void require(std::initializer_list<std::string_view> keys) override {
    for (auto k : keys) required_.insert(prefix() + std::string(k));
  }
  void number(const NumberSpec& s, double& v) override {
    row(s.key, "number", s.unit, describeRange(s), formatNumber(v), s.help);
  }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    row(s.key, "number or absent", s.unit, describeRange(s), v ? formatNumber(*v) : "derived",
        s.help);
  }
  void integer(const IntegerSpec& s, long long& v) override {
    row(s.key, "whole number", "", std::to_string(s.min) + " to " + std::to_string(s.max),
        std::to_string(v), s.help);
  }
  void flag(const FlagSpec& s, bool& v) override {
    row(s.key, "true/false", "", "", v ? "true" : "false", s.help);
  }
  void text(const TextSpec& s, std::string& v) override {
    row(s.key, "text", "", "at most " + std::to_string(s.max_length) + " characters",
        v.empty() ? "\"\"" : "\"" + v + "\"", s.help);
  }
  void choice(const ChoiceSpec& s, std::string& token) override {
    std::string opts;
    for (auto o : s.options) opts += (opts.empty() ? "" : ", ") + std::string(o);
    row(s.key, "choice", "", "one of " + opts, token, s.help);
  }
  void table(const TableSpec& s, std::vector<std::vector<double>>&) override {
    std::string cols;
    for (const auto& c : s.columns) {
      cols += (cols.empty() ? "" : "; ") + std::string(c.key) + " " + describeRange(c);
    }
    row(s.key, "list of rows", "",
        std::to_string(s.min_rows) + " to " + std::to_string(s.max_rows) + " rows; " + cols, "",
        s.help);
  }
  bool beginObject(std::string_view key, std::string_view) override {
    path_.push_back(std::string(key));
    return true;
  }
  void endObject() override { path_.pop_back(); }

 private:
  std::string prefix() const {
    std::string p;
    for (const auto& s : path_) p += s + ".";
    return p;
  }
  void row(std::string_view key, std::string_view type, std::string_view unit,
           const std::string& rule, const std::string& def, std::string_view help) {
    const std::string name = prefix() + std::string(key);
    const bool req = required_.count(name) > 0;
    auto cell = [](std::string_view text) {  // a '|' would end the Markdown cell
      std::string c;
      for (char ch : text) c += ch == '|' ? std::string("\\|") : std::string(1, ch);
      return c;
    };
    out_ += "| `" + name + "` | " + std::string(type) + " | " + std::string(unit) + " | " +
            cell(rule) + (req ? "; **required**" : "") + " | " + cell(def) + " | " + cell(help) +
            " |\n";
  }
  std::string& out_;
  std::vector<std::string> path_;
  std::set<std::string> required_;
};

std::optional<Json> parseJson(const std::string& text, const std::string& file,
                              Problems& problems) {
  // Duplicate keys would silently keep the last value: report them.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    if (event == Json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == Json::parse_event_t::key && !keys.empty() && duplicate.empty()) {
      const std::string k = parsed.get<std::string>();
      if (!keys.back().insert(k).second) duplicate = k;
    }
    return true;
  };
  try {
    Json j = Json::parse(text, callback);
    if (!duplicate.empty()) {
      problems.push_back({file, duplicate, "appears twice in the same object"});
      return std::nullopt;
    }
    if (!j.is_object()) {
      problems.push_back({file, "", "must be a JSON object { ... } (got " + typeName(j) + ")"});
      return std::nullopt;
    }
    return j;
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for numbers like 1e999
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    problems.push_back({file, "", "is not valid JSON: " + what});
    return std::nullopt;
  }
}

bool checkHeader(const Json& j, const std::string& kind, const std::string& file,
                 Problems& problems) {
  auto it = j.find("kind");
  if (it == j.end()) {
    problems.push_back({file, "kind", "is missing (required): must be \"" + kind + "\""});
    return false;
  }
  if (!it->is_string() || it->get<std::string>() != kind) {
    problems.push_back({file, "kind", "must be \"" + kind + "\" (got " + shortJson(*it) + ")"});
    return false;
  }
  auto v = j.find("version");
  if (v != j.end() && (!v->is_number_integer() || v->get<long long>() != kFormatVersion)) {
    problems.push_back(
        {file, "version",
         "must be " + std::to_string(kFormatVersion) + " (got " + shortJson(*v) + ")"});
    return false;
  }
  return true;
}

template <class T>
bool readInto(const Json& j, const std::string& file, const std::string& root_path,
              Problems& problems, T& target, std::initializer_list<std::string_view> extra_keys) {
  const std::size_t before = problems.size();
  JsonReader reader(j, file, root_path, problems, extra_keys);
  visitFields(reader, target);
  reader.finish();
  return problems.size() == before;
}

void checkTrajectorySpec(const TrajectorySpec& s, const std::string& file,
                         const std::string& prefix, Problems& problems) {
  auto addp = [&](std::string where, std::string what) {
    problems.push_back({file, prefix.empty() ? where : prefix + "." + where, std::move(what)});
  };
  auto rowsIncreasing = [&](const std::vector<std::vector<double>>& rows, const char* key) {
    if (!rows.empty() && rows.front()[0] != 0.0) {
      addp(std::string(key) + "[0].t_s",
           "the first time must be 0 s (got " + formatNumber(rows.front()[0]) + ")");
    }
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (!(rows[i][0] > rows[i - 1][0])) {
        addp(std::string(key) + "[" + std::to_string(i) + "].t_s",
             "times must increase strictly (" + formatNumber(rows[i][0]) + " s after " +
                 formatNumber(rows[i - 1][0]) + " s)");
        return;
      }
    }
  };
  switch (s.type) {
    case TrajectoryType::Sinusoid: {
      const double lo = s.offset_deg - s.amplitude_deg, hi = s.offset_deg + s.amplitude_deg;
      if (lo < 0.0 || hi > 120.0) {
        addp("amplitude_deg", "offset +- amplitude spans " + formatNumber(lo) + " to " +
                                  formatNumber(hi) + " deg, outside the 0 to 120 deg range");
      }
      break;
    }
    case TrajectoryType::Waypoints:
      rowsIncreasing(s.waypoints, "waypoints");
      if (s.repeat && s.waypoints.size() >= 2 && s.waypoints.back()[1] != s.waypoints.front()[1]) {
        addp("repeat", "needs the last waypoint angle (" + formatNumber(s.waypoints.back()[1]) +
                           " deg) equal to the first (" + formatNumber(s.waypoints.front()[1]) +
                           " deg)");
      }
      break;
    case TrajectoryType::RampHold:
      break;
    case TrajectoryType::Csv:
      if (s.samples.size() < 2) {
        addp("samples", "a csv trajectory needs csv_file or at least 2 inline samples");
      }
      rowsIncreasing(s.samples, "samples");
      break;
  }
}

bool validUtf8(const std::string& s, std::size_t* bad_offset) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    std::size_t len = c < 0x80           ? 1
                      : (c >> 5) == 0x6  ? 2
                      : (c >> 4) == 0xE  ? 3
                      : (c >> 3) == 0x1E ? 4
                                         : 0;
    if (len == 0 || i + len > n || (len == 2 && c < 0xC2)) {
      *bad_offset = i;
      return false;
    }
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) {
        *bad_offset = i;
        return false;
      }
    }
    i += len;
  }
  return true;
}

std::string lineOfOffset(const std::string& s, std::size_t offset) {
  return "line " +
         std::to_string(1 + std::count(s.begin(), s.begin() + static_cast<long>(offset), '\n'));
}

std::string homeDataDir() {
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return x;
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/share";
  return ".";
}

std::string fileStem(const std::string& path) {
  return fs::path(path).stem().string();
}

}  // namespace

std::string Problem::str() const {
  std::string s = file;
  if (!where.empty()) s += (s.empty() ? "" : ": ") + where;
  return s + (s.empty() ? "" : ": ") + what;
}

std::optional<std::string> readTextFile(const std::string& path, Problems& problems) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    problems.push_back({path, "", "cannot be read: no such file"});
    return std::nullopt;
  }
  if (fs::is_directory(status)) {
    problems.push_back({path, "", "is a folder, not a file"});
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problems.push_back({path, "", std::string("cannot be read: ") + std::strerror(errno)});
    return std::nullopt;
  }
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes) {
      problems.push_back({path, "", "is larger than 10 MiB; input files are limited to 10 MiB"});
      return std::nullopt;
    }
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    problems.push_back({path, "", "is empty"});
    return std::nullopt;
  }
  std::size_t bad = 0;
  if (!validUtf8(text, &bad)) {
    problems.push_back({path, lineOfOffset(text, bad),
                        "is not UTF-8 text (invalid byte at offset " + std::to_string(bad) + ")"});
    return std::nullopt;
  }
  if (text.find('\0') != std::string::npos) {
    problems.push_back({path, "", "is not a text file (contains a NUL byte)"});
    return std::nullopt;
  }
  return text;
}

namespace {

std::string joinPath(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : key.empty() ? prefix : prefix + "." + key;
}

void splitInto(const std::vector<std::string>& messages, const std::string& file,
               const std::string& prefix, Problems& problems) {
  for (const auto& m : messages) {
    const auto colon = m.find(": ");
    problems.push_back({file, joinPath(prefix, m.substr(0, colon)), m.substr(colon + 2)});
  }
}

std::optional<Profile> profileFromJson(const Json& j, const std::string& file,
                                       const std::string& prefix, Problems& problems) {
  Profile p;
  if (!readInto(j, file, prefix, problems, p, {"kind", "version", "notes"})) return std::nullopt;
  if (auto notes = j.find("notes"); notes != j.end() && !notes->is_object()) {
    problems.push_back({file, joinPath(prefix, "notes"),
                        "must be an object of explanations {\"field\": \"text\"}"});
    return std::nullopt;
  }
  const auto issues = checkConsistency(p);
  splitInto(issues, file, prefix, problems);
  if (!issues.empty()) return std::nullopt;
  return p;
}

std::optional<TrajectorySpec> trajectoryFromJson(const Json& j, const std::string& file,
                                                 const std::string& prefix, Problems& problems) {
  TrajectorySpec s;
  s.waypoints.clear();
  if (!readInto(j, file, prefix, problems, s, {"kind", "version", "notes"})) return std::nullopt;
  if (!j.contains("name")) s.name = prefix.empty() ? fileStem(file) : "unnamed trajectory";
  if (s.type == TrajectoryType::Waypoints && !j.contains("waypoints")) {
    problems.push_back(
        {file, joinPath(prefix, "waypoints"), "is missing (required for type \"waypoints\")"});
    return std::nullopt;
  }
  if (s.type == TrajectoryType::Csv && !s.csv_file.empty() && !s.samples.empty()) {
    problems.push_back(
        {file, joinPath(prefix, "csv_file"), "give either csv_file or samples, not both"});
    return std::nullopt;
  }
  const std::size_t before = problems.size();
  if (!(s.type == TrajectoryType::Csv && !s.csv_file.empty())) {
    checkTrajectorySpec(s, file, prefix, problems);
  }
  if (problems.size() != before) return std::nullopt;
  return s;
}

}  // namespace

std::optional<Profile> parseProfile(const std::string& text, const std::string& file,
                                    Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "profile", file, problems)) return std::nullopt;
  return profileFromJson(*j, file, "", problems);
}

std::optional<TrajectorySpec> parseTrajectory(const std::string& text, const std::string& file,
                                              Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "trajectory", file, problems)) return std::nullopt;
  return trajectoryFromJson(*j, file, "", problems);
}

std::optional<TrajectorySpec> parseTrajectoryCsv(const std::string& text, const std::string& file,
                                                 Problems& problems) {
  constexpr std::size_t kMaxReported = 20;
  const std::size_t before = problems.size();
  std::size_t errors = 0;
  auto addp = [&](std::size_t line, std::string what) {
    if (errors++ < kMaxReported)
      problems.push_back({file, "line " + std::to_string(line), std::move(what)});
  };
  TrajectorySpec spec;
  spec.type = TrajectoryType::Csv;
  spec.name = fileStem(file);
  spec.csv_file = file;
  int t_col = -1, a_col = -1;
  double scale = 1.0;
  std::size_t columns = 0, line_no = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      std::string f =
          line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const auto a = f.find_first_not_of(" \t\"");
      const auto b = f.find_last_not_of(" \t\"");
      fields.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (t_col < 0) {  // header
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c] == "t_s" || fields[c] == "time_s") t_col = static_cast<int>(c);
        if (fields[c] == "theta_deg" || fields[c] == "angle_deg")
          a_col = static_cast<int>(c), scale = 3.14159265358979323846 / 180.0;
        if (fields[c] == "theta_rad" || fields[c] == "angle_rad")
          a_col = static_cast<int>(c), scale = 1.0;
      }
      if (t_col < 0 || a_col < 0) {
        addp(line_no,
             "the header must name a time column t_s and an angle column theta_deg or "
             "theta_rad (got \"" +
                 line.substr(0, 60) + "\")");
        return std::nullopt;
      }
      columns = fields.size();
      continue;
    }
    if (fields.size() != columns) {
      addp(line_no, "has " + std::to_string(fields.size()) + " fields, the header has " +
                        std::to_string(columns));
      continue;
    }
    double v[2];
    const int cols[2] = {t_col, a_col};
    bool ok = true;
    for (int k = 0; k < 2; ++k) {
      const std::string& f = fields[static_cast<std::size_t>(cols[k])];
      const char* b = f.data();
      const char* e = f.data() + f.size();
      const auto res = std::from_chars(b, e, v[k]);
      if (f.empty() || res.ec != std::errc() || res.ptr != e || !std::isfinite(v[k])) {
        addp(line_no, std::string(k == 0 ? "t_s" : "angle") + ": not a finite number (got \"" +
                          f.substr(0, 30) + "\")");
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    const double t = v[0], angle = v[1] * scale;
    if (spec.samples.empty() && t != 0.0) {
      addp(line_no, "t_s: the first time must be 0 s (got " + formatNumber(t) + ")");
    } else if (!spec.samples.empty() && !(t > spec.samples.back()[0])) {
      addp(line_no, "t_s: time must increase (got " + formatNumber(t) + " s after " +
                        formatNumber(spec.samples.back()[0]) + " s)");
    }
    if (angle < 0.0 || angle > 2.0943951023931953 + 1e-12) {
      addp(line_no, "angle: must be within 0 to 120 deg (got " + formatNumber(v[1]) +
                        (scale == 1.0 ? " rad)" : " deg)"));
    }
    spec.samples.push_back({t, angle});
    if (spec.samples.size() > 2000000) {
      addp(line_no, "more than 2000000 samples");
      break;
    }
  }
  if (t_col < 0) {
    problems.push_back({file, "", "has no header line (expected t_s,theta_deg or t_s,theta_rad)"});
    return std::nullopt;
  }
  if (errors > kMaxReported) {
    problems.push_back(
        {file, "", "... and " + std::to_string(errors - kMaxReported) + " more problems"});
  }
  if (problems.size() == before && spec.samples.size() < 2) {
    problems.push_back(
        {file, "", "needs at least 2 data rows (got " + std::to_string(spec.samples.size()) + ")"});
  }
  if (problems.size() != before) return std::nullopt;
  return spec;
}

ProfileDirs defaultProfileDirs() {
  ProfileDirs d;
  if (const char* b = std::getenv("KJOSIM_PROFILES_DIR"); b && *b) {
    d.bundled = b;
  } else {
#ifdef KJOSIM_BUNDLED_DIR
    d.bundled = KJOSIM_BUNDLED_DIR;
#endif
  }
  if (const char* u = std::getenv("KJOSIM_USER_DIR"); u && *u) {
    d.user = u;
  } else {
    // Matches QStandardPaths::AppDataLocation for organisation "KJOSim", application "kjosim".
    d.user = homeDataDir() + "/KJOSim/kjosim/profiles";
  }
  return d;
}

std::optional<Profile> loadProfile(const std::string& path, Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseProfile(*text, path, problems);
}

std::optional<Profile> resolveProfile(const std::string& name, const ProfileDirs& dirs,
                                      Problems& problems, std::string* resolved) {
  const bool looks_like_path = name.find('/') != std::string::npos ||
                               (name.size() > 5 && name.substr(name.size() - 5) == ".json");
  std::string path;
  if (looks_like_path) {
    path = name;
  } else {
    for (const auto& dir : {dirs.user, dirs.bundled}) {
      if (dir.empty()) continue;
      const std::string candidate = dir + "/" + name + ".json";
      std::error_code ec;  // a name too long for a file name is just not a profile
      if (fs::is_regular_file(candidate, ec)) {
        path = candidate;
        break;
      }
    }
    if (path.empty()) {
      std::string known;
      for (const auto& e : listProfiles(dirs)) known += (known.empty() ? "" : ", ") + e.name;
      problems.push_back({name, "", "is not a bundled or user profile (known: " + known + ")"});
      return std::nullopt;
    }
  }
  if (resolved) *resolved = path;
  return loadProfile(path, problems);
}

std::optional<TrajectorySpec> loadTrajectory(const std::string& path, Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".csv" || ext == ".CSV") return parseTrajectoryCsv(*text, path, problems);
  auto spec = parseTrajectory(*text, path, problems);
  if (spec && spec->type == TrajectoryType::Csv && !spec->csv_file.empty()) {
    const fs::path csv = fs::path(path).parent_path() / spec->csv_file;
    const auto csv_text = readTextFile(csv.string(), problems);
    if (!csv_text) return std::nullopt;
    auto data = parseTrajectoryCsv(*csv_text, csv.string(), problems);
    if (!data) return std::nullopt;
    spec->samples = std::move(data->samples);
  }
  return spec;
}

std::vector<ProfileEntry> listProfiles(const ProfileDirs& dirs) {
  std::vector<ProfileEntry> out;
  for (int pass = 0; pass < 2; ++pass) {
    const std::string& dir = pass == 0 ? dirs.bundled : dirs.user;
    std::error_code ec;
    if (dir.empty() || !fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    // increment(ec) and is_regular_file(ec): the range-for forms throw on an I/O error.
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code type_ec;
      if (it->is_regular_file(type_ec) && it->path().extension() == ".json")
        files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      ProfileEntry e{f.stem().string(), f.string(), pass == 0, std::nullopt, {}};
      Problems problems;
      e.profile = loadProfile(f.string(), problems);
      if (!problems.empty()) e.problem = problems.front().str();
      out.push_back(std::move(e));
    }
  }
  return out;
}

namespace {
// `controller_changes`: [[t_s, "name", value], ...]; value is a number, or a token for
// "switching". Shape problems here; names, ranges and times in checkControllerChanges().
std::vector<ControllerChange> controllerChangesFromJson(const Json& j, const std::string& file,
                                                        Problems& problems) {
  std::vector<ControllerChange> out;
  if (!j.is_array()) {
    problems.push_back({file, "controller_changes", "must be a list of [t_s, name, value]"});
    return out;
  }
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Json& e = j[i];
    const std::string where = "controller_changes[" + std::to_string(i) + "]";
    if (!e.is_array() || e.size() != 3 || !e[0].is_number() || !e[1].is_string() ||
        !(e[2].is_number() || e[2].is_string())) {
      problems.push_back({file, where, "must be [t_s, name, value] (got " + e.dump() + ")"});
      continue;
    }
    ControllerChange c;
    c.t_s = e[0].get<double>();
    c.name = e[1].get<std::string>();
    if (c.name == "switching") {
      if (!e[2].is_string()) {
        problems.push_back({file, where, "switching takes a token: pseudo|sign|sat|tanh"});
        continue;
      }
      c.token = e[2].get<std::string>();
    } else if (!e[2].is_number()) {
      problems.push_back({file, where, c.name + " must be a number (got " + e[2].dump() + ")"});
      continue;
    } else {
      c.value = e[2].get<double>();
    }
    out.push_back(std::move(c));
  }
  return out;
}
}  // namespace

std::optional<Scenario> parseSession(const std::string& text, const std::string& file,
                                     const ProfileDirs& dirs, Problems& problems) {
  const auto j = parseJson(text, file, problems);
  if (!j || !checkHeader(*j, "session", file, problems)) return std::nullopt;
  const std::size_t before = problems.size();
  const fs::path base = fs::path(file).parent_path();
  Scenario sc;
  for (auto it = j->begin(); it != j->end(); ++it) {
    static const std::set<std::string> known = {"kind",    "version",           "notes",
                                                "profile", "trajectory",        "controller",
                                                "run",     "controller_changes"};
    if (!known.count(it.key())) problems.push_back({file, it.key(), "unknown field"});
  }
  // Profile: a bundled/user name, a path relative to the session, or an inline object.
  if (auto p = j->find("profile"); p == j->end()) {
    problems.push_back({file, "profile", "is missing (required)"});
  } else if (p->is_string()) {
    std::string name = p->get<std::string>();
    if (name.find('/') != std::string::npos ||
        (name.size() > 5 && name.substr(name.size() - 5) == ".json")) {
      name = (base / name).string();
    }
    if (auto prof = resolveProfile(name, dirs, problems)) sc.profile = *prof;
  } else if (p->is_object()) {
    if (auto prof = profileFromJson(*p, file, "profile", problems)) sc.profile = *prof;
  } else {
    problems.push_back({file, "profile", "must be a profile name, a file path or an object"});
  }
  if (auto t = j->find("trajectory"); t == j->end()) {
    problems.push_back({file, "trajectory", "is missing (required)"});
  } else if (t->is_string()) {
    if (auto tr = loadTrajectory((base / t->get<std::string>()).string(), problems))
      sc.trajectory = *tr;
  } else if (t->is_object()) {
    if (auto tr = trajectoryFromJson(*t, file, "trajectory", problems)) {
      sc.trajectory = *tr;
      if (tr->type == TrajectoryType::Csv && !tr->csv_file.empty()) {
        const fs::path csv = base / tr->csv_file;
        if (auto csv_text = readTextFile(csv.string(), problems)) {
          if (auto data = parseTrajectoryCsv(*csv_text, csv.string(), problems))
            sc.trajectory.samples = data->samples;
        }
      }
    }
  } else {
    problems.push_back({file, "trajectory", "must be a file path or an object"});
  }
  for (const char* key : {"controller", "run"}) {
    auto c = j->find(key);
    if (c == j->end()) continue;
    if (!c->is_object()) {
      problems.push_back({file, key, "must be an object { ... }"});
      continue;
    }
    if (std::string(key) == "controller") {
      readInto(*c, file, key, problems, sc.controller, {});
    } else {
      readInto(*c, file, key, problems, sc.run, {});
    }
  }
  if (auto c = j->find("controller_changes"); c != j->end())
    sc.controller_changes = controllerChangesFromJson(*c, file, problems);
  if (problems.size() != before) return std::nullopt;
  splitInto(checkScenario(sc), file, "", problems);
  if (problems.size() != before) return std::nullopt;
  return sc;
}

std::optional<Scenario> loadSession(const std::string& path, const ProfileDirs& dirs,
                                    Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseSession(*text, path, dirs, problems);
}

std::string detectKind(const std::string& text) {
  try {
    const Json j = Json::parse(text, nullptr, false);
    if (j.is_object()) {
      auto k = j.find("kind");
      if (k != j.end() && k->is_string()) return k->get<std::string>();
    }
  } catch (...) {
  }
  return {};
}

namespace {

template <class T>
Json toJsonObject(const T& value) {
  T copy = value;
  JsonWriter writer;
  visitFields(writer, copy);
  return writer.take();
}

// Keeps a saved trajectory readable: only the fields of its own type.
void pruneTrajectory(Json& j, TrajectoryType type) {
  static const std::vector<std::string> by_type[4] = {
      {"offset_deg", "amplitude_deg", "frequency_Hz", "phase_deg"},
      {"waypoints", "repeat"},
      {"start_deg", "target_deg", "ramp_s", "hold_s", "rest_s", "repetitions"},
      {"csv_file", "samples"}};
  for (int t = 0; t < 4; ++t) {
    if (t == static_cast<int>(type)) continue;
    for (const auto& k : by_type[t]) j.erase(k);
  }
}

Json trajectoryObject(const TrajectorySpec& spec) {
  Json j = toJsonObject(spec);
  pruneTrajectory(j, spec.type);
  if (spec.type == TrajectoryType::Csv) {
    // A saved CSV trajectory is self-contained.
    j.erase("csv_file");
  }
  return j;
}

}  // namespace

std::string profileToJson(const Profile& profile) {
  Json j = Json::object();
  j["kind"] = "profile";
  j["version"] = kFormatVersion;
  const Json body = toJsonObject(profile);
  for (const auto& [k, v] : body.items()) j[k] = v;
  return j.dump(2) + "\n";
}

std::string trajectoryToJson(const TrajectorySpec& spec) {
  Json j = Json::object();
  j["kind"] = "trajectory";
  j["version"] = kFormatVersion;
  const Json body = trajectoryObject(spec);
  for (const auto& [k, v] : body.items()) j[k] = v;
  return j.dump(2) + "\n";
}

std::string sessionToJson(const Scenario& sc) {
  Json j = Json::object();
  j["kind"] = "session";
  j["version"] = kFormatVersion;
  j["profile"] = toJsonObject(sc.profile);
  j["trajectory"] = trajectoryObject(sc.trajectory);
  j["controller"] = toJsonObject(sc.controller);
  j["run"] = toJsonObject(sc.run);
  if (!sc.controller_changes.empty()) {
    Json changes = Json::array();
    for (const ControllerChange& c : sc.controller_changes) {
      changes.push_back(c.name == "switching" ? Json::array({c.t_s, c.name, c.token})
                                              : Json::array({c.t_s, c.name, c.value}));
    }
    j["controller_changes"] = std::move(changes);
  }
  return j.dump(2) + "\n";
}

bool writeFileAtomically(const std::string& path, const std::string& content, std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = path + ": " + what;
    return false;
  };
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return fail(std::string("cannot create a temporary file: ") + std::strerror(errno));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmpl.c_str());
      return fail("write failed: " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::fchmod(fd, 0644) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    ::unlink(tmpl.c_str());
    return fail("sync failed: " + why);
  }
  ::close(fd);
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmpl.c_str());
    return fail("rename failed: " + why);
  }
  return true;
}

namespace {
template <class T>
void appendTable(std::string& out, const std::string& heading) {
  out += heading +
         "\n\n| field | type | unit | rule | default | meaning |\n|---|---|---|---|---|---|\n";
  T defaults{};
  DocWriter doc(out);
  visitFields(doc, defaults);
}
}  // namespace

std::string schemaMarkdown() {
  std::string out =
      "# File formats\n\nGenerated by `kjosim-cli schema > docs/schema.md` from the field table "
      "(`visitFields` in the engine) that the loader validates with and the GUI builds its forms "
      "from; a test keeps this file equal to that output. Every file starts with `\"kind\"` "
      "(`profile`, `trajectory`, `session`) and may give `\"version\": 1` and a free `\"notes\"` "
      "object. Unknown keys, duplicate keys, wrong types, values out of range, missing required "
      "fields, files over 10 MiB and files that are not UTF-8 are refused with a message naming "
      "the file, the field and the rule.\n\n";
  appendTable<Profile>(out, "## Profile (`\"kind\": \"profile\"`)");
  appendTable<TrajectorySpec>(out, "\n## Trajectory (`\"kind\": \"trajectory\"`)");
  out +=
      "\n## Session (`\"kind\": \"session\"`): `profile` (name, path or object), "
      "`trajectory` (path or object), `controller`, `run`, `controller_changes`\n";
  out +=
      "\n### controller_changes\n\nOptional list of changes during the run, "
      "`[[t_s, name, value], ...]`, e.g. `[[4.979, \"k\", 1.5], [9.5, \"switching\", "
      "\"sign\"]]`. Each takes effect from the first control instant t_n = n dt_s >= t_s (the GUI "
      "records the exact t_n of a live change, so the session reproduces the run bit for bit). "
      "name: the `--set` names rho k alpha Mbar lambda eta mu gamma chi_n phi i_max, or "
      "itsmc_error_floor_rad, sign_smoothing_rad_s, switching (value pseudo|sign|sat|tanh); beta "
      "can only change between runs. Rules: value within the field's rule, 0 <= t_s <= "
      "duration_s, times never decrease, one change per name and time.\n";
  appendTable<ControllerParams>(out, "\n### controller");
  appendTable<RunSettings>(out, "\n### run");
  return out;
}

}  // namespace kjosim
