// Reading and writing config structs as JSON through their visitFields(): the field walkers,
// the JSON parser with duplicate-key detection, the file header check, detectKind().
#include <algorithm>
#include <set>

#include "engine/io/io_internal.h"

namespace kjosim {

using namespace io_detail;

namespace {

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
    if (const std::string rule = checkText(spec, s); !rule.empty()) return add(spec.key, rule);
    value = s;
  }
  void choice(const ChoiceSpec& spec, std::string& token) override {
    const Json* j = find(spec.key);
    if (!j) return;
    if (!j->is_string()) return wrongType(spec.key, "one of " + options(spec), *j);
    const auto& s = j->get_ref<const std::string&>();
    if (std::find(spec.options.begin(), spec.options.end(), s) == spec.options.end()) {
      return add(spec.key, "must be one of " + options(spec) + " (got \"" + excerpt(s, 40) + "\")");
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
      add(excerpt(it.key(), 60),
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

}  // namespace

namespace io_detail {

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

std::string excerpt(std::string_view text, std::size_t max_chars) {
  std::size_t chars = 0, i = 0, cut = std::string_view::npos;
  for (; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // inside a character
    if (chars == max_chars - 3) cut = i;
    if (++chars > max_chars) break;
  }
  if (chars <= max_chars) return std::string(text);
  return std::string(text.substr(0, cut)) + "...";
}

std::string rowsOneALine(std::string text, std::string_view key) {
  const std::string marker = "\"" + std::string(key) + "\": [";
  std::size_t at = 0;
  while ((at = text.find(marker, at)) != std::string::npos) {
    const std::size_t open = at + marker.size() - 1;
    std::size_t close = open;
    for (int depth = 0; close < text.size(); ++close) {
      if (text[close] == '[') ++depth;
      if (text[close] == ']' && --depth == 0) break;
    }
    if (close >= text.size()) break;
    const Json rows = Json::parse(text.substr(open, close - open + 1));
    const std::size_t line = text.rfind('\n', at);
    const std::string indent(at - (line == std::string::npos ? 0 : line + 1), ' ');
    std::string out = "[";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      out += (r ? ",\n" : "\n") + indent + "  " + rows[r].dump(-1, ' ', false);
    }
    out += rows.empty() ? "]" : "\n" + indent + "]";
    text.replace(open, close - open + 1, out);
    at = open + out.size();
  }
  return text;
}

std::string shortJson(const Json& j) {
  return excerpt(j.dump(), 40);
}

std::string typeName(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "true/false";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "text";
  if (j.is_array()) return "a list";
  return "an object";
}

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
    // nlohmann ends with "; last read: '<the token>'", which can be a whole line of whatever
    // file was named (a password file given as a session): line and column are enough.
    const auto last = what.find("; last read: ");
    if (last != std::string::npos) what.erase(last);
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

bool readFields(const Json& j, const std::string& file, const std::string& root_path,
                Problems& problems, const std::function<void(FieldVisitor&)>& visit,
                std::initializer_list<std::string_view> extra_keys) {
  const std::size_t before = problems.size();
  JsonReader reader(j, file, root_path, problems, extra_keys);
  visit(reader);
  reader.finish();
  return problems.size() == before;
}

Json writeFields(const std::function<void(FieldVisitor&)>& visit) {
  JsonWriter writer;
  visit(writer);
  return writer.take();
}

}  // namespace io_detail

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

}  // namespace kjosim
