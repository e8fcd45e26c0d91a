#include "ui/setup/edit_words.h"

#include <QCoreApplication>
#include <vector>

#include "engine/schema/schema.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

QString withUnit(const QString& value, std::string_view unit) {
  const QString u = prettyUnit(unit);
  if (u.isEmpty()) return value;
  return u == QString::fromUtf8("°") ? value + u : value + " " + u;
}

/// One field (or one waypoint cell) as the user sees it.
struct Entry {
  QString path;   // "profile.patient.body_mass_kg", "trajectory.waypoints.1.0"
  QString label;  // "Body mass"
  QString value;  // "70", "on", "Waypoints (min. jerk)"
  std::string_view unit;
};

/// Every field of an object with its dotted path, label and value text.
class Flatten final : public FieldVisitor {
 public:
  Flatten(const QString& root, QString context) : context_(std::move(context)) {
    path_.push_back(root);
  }
  std::vector<Entry> entries;

  void number(const NumberSpec& s, double& v) override { add(s.key, qs(formatNumber(v)), s.unit); }
  void optionalNumber(const NumberSpec& s, std::optional<double>& v) override {
    add(s.key, v ? qs(formatNumber(*v)) : QCoreApplication::translate("EditWords", "auto"),
        v ? s.unit : std::string_view{});
  }
  void integer(const IntegerSpec& s, long long& v) override { add(s.key, QString::number(v), {}); }
  void flag(const FlagSpec& s, bool& v) override {
    add(s.key,
        v ? QCoreApplication::translate("EditWords", "on")
          : QCoreApplication::translate("EditWords", "off"),
        {});
  }
  void text(const TextSpec& s, std::string& v) override {
    add(s.key, QString::fromUtf8("“") + QString::fromStdString(v) + QString::fromUtf8("”"), {});
  }
  void choice(const ChoiceSpec& s, std::string& token) override {
    add(s.key, choiceLabel(path(s.key), QString::fromStdString(token)).simplified(), {});
  }
  void table(const TableSpec& s, std::vector<std::vector<double>>& rows) override {
    const QString table = path(s.key);
    entries.push_back({table, fieldLabel(table, context_), QString::number(rows.size()), {}});
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (std::size_t c = 0; c < rows[r].size() && c < s.columns.size(); ++c) {
        entries.push_back({QString("%1.%2.%3").arg(table).arg(r).arg(c), qs(s.columns[c].key),
                           qs(formatNumber(rows[r][c])), s.columns[c].unit});
      }
    }
  }
  void require(std::initializer_list<std::string_view>) override {}
  bool beginObject(std::string_view key, std::string_view) override {
    path_.push_back(path(key));
    return true;
  }
  void endObject() override { path_.pop_back(); }

 private:
  QString path(std::string_view key) const { return path_.back() + "." + qs(key); }
  void add(std::string_view key, const QString& value, std::string_view unit) {
    const QString p = path(key);
    // The forms' label: the path without its root ("patient.body_mass_kg", "k").
    entries.push_back({p, fieldLabel(p.section('.', 1), context_).simplified(), value, unit});
  }
  std::vector<QString> path_;
  QString context_;
};

std::vector<Entry> flatten(Scenario sc) {
  std::vector<Entry> all;
  auto take = [&all](Flatten& f) { all.insert(all.end(), f.entries.begin(), f.entries.end()); };
  Flatten profile("profile", {});
  visitFields(profile, sc.profile);
  take(profile);
  Flatten trajectory("trajectory", "trajectory.");
  visitFields(trajectory, sc.trajectory);
  take(trajectory);
  Flatten controller("controller", "controller.");
  visitFields(controller, sc.controller);
  take(controller);
  Flatten run("run", {});
  visitFields(run, sc.run);
  take(run);
  return all;
}

const QString kArrow = QString::fromUtf8(" → ");
const QString kWaypoints = "trajectory.waypoints";

/// "Waypoint 2 angle 60 → 40°" for the cells of one row that changed.
QString waypointWords(int row, const std::vector<std::pair<const Entry*, const Entry*>>& cells) {
  QStringList parts;
  for (const auto& [b, a] : cells) {
    const QString what = a->path.endsWith(".0") ? QCoreApplication::translate("EditWords", "time")
                                                : QCoreApplication::translate("EditWords", "angle");
    parts << what + " " + b->value + kArrow + withUnit(a->value, a->unit);
  }
  return QCoreApplication::translate("EditWords", "Waypoint %1 %2")
      .arg(row + 1)
      .arg(parts.join(", "));
}

}  // namespace

SetupChange describeSetupChange(const Scenario& before, const Scenario& after) {
  const std::vector<Entry> b = flatten(before);
  const std::vector<Entry> a = flatten(after);
  SetupChange change;
  std::vector<std::pair<const Entry*, const Entry*>> changed;
  int waypoint_rows_before = 0;
  int waypoint_rows_after = 0;
  std::size_t j = 0;
  for (const Entry& e : a) {
    if (e.path == kWaypoints) waypoint_rows_after = e.value.toInt();
  }
  for (const Entry& e : b) {
    if (e.path == kWaypoints) waypoint_rows_before = e.value.toInt();
  }
  // Both lists come from the same walk; only the waypoint rows can differ in number, so match
  // entries by path.
  for (const Entry& e : a) {
    const Entry* old = nullptr;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const std::size_t i = (j + k) % b.size();
      if (b[i].path == e.path) {
        old = &b[i];
        j = i + 1;
        break;
      }
    }
    if (old && old->value == e.value) continue;
    if (!old && e.path.startsWith(kWaypoints + ".")) continue;  // an added row: counted below
    if (old) changed.emplace_back(old, &e);
  }
  if (waypoint_rows_before != waypoint_rows_after) {
    change.paths << kWaypoints;
    change.words = waypoint_rows_after > waypoint_rows_before
                       ? QCoreApplication::translate("EditWords", "Add a waypoint (%n points)",
                                                     nullptr, waypoint_rows_after)
                       : QCoreApplication::translate("EditWords", "Remove a waypoint (%n points)",
                                                     nullptr, waypoint_rows_after);
  }
  std::vector<std::pair<const Entry*, const Entry*>> fields;
  std::vector<std::pair<const Entry*, const Entry*>> row_cells;
  int row = -1;
  bool one_row = true;
  for (const auto& pair : changed) {
    const QString& p = pair.second->path;
    if (p == kWaypoints) continue;
    if (p.startsWith(kWaypoints + ".")) {
      const int r = p.section('.', 2, 2).toInt();
      if (row >= 0 && r != row) one_row = false;
      row = r;
      row_cells.push_back(pair);
      const QString row_path = kWaypoints + "." + QString::number(r);
      if (!change.paths.contains(row_path)) change.paths << row_path;
    } else {
      fields.push_back(pair);
      change.paths << p;
    }
  }
  if (!change.words.isEmpty()) return change;  // a row added or removed (the rest follows)
  if (fields.empty() && !row_cells.empty()) {
    const int moved = static_cast<int>(change.paths.size());
    if (one_row) {
      change.words = waypointWords(row, row_cells);
    } else {
      change.words = QCoreApplication::translate("EditWords", "Move %n waypoints", nullptr, moved);
    }
    return change;
  }
  if (fields.size() == 1 && row_cells.empty()) {
    const auto& [o, n] = fields.front();
    change.words = n->label + " " + o->value + kArrow + withUnit(n->value, n->unit);  // unit once
    return change;
  }
  if (fields.empty()) return change;
  // Many fields at once (a profile or an exercise picked, a whole setup): name the object.
  for (const auto& [o, n] : fields) {
    if (n->path == "profile.name") {
      change.words = QCoreApplication::translate("EditWords", "Patient %1").arg(n->value);
      return change;
    }
  }
  for (const auto& [o, n] : fields) {
    if (n->path == "trajectory.name" || n->path == "trajectory.type") {
      change.words = QCoreApplication::translate("EditWords", "Exercise %1").arg(n->value);
      return change;
    }
  }
  QStringList labels;
  for (const auto& pair : fields) {
    if (!labels.contains(pair.second->label)) labels << pair.second->label;
  }
  const int n = static_cast<int>(labels.size()) + (row_cells.empty() ? 0 : 1);
  if (!row_cells.empty()) labels << QCoreApplication::translate("EditWords", "waypoints");
  if (n <= 2) {
    change.words = labels.join(QCoreApplication::translate("EditWords", " and "));
  } else {
    const int more = n - 2;
    change.words = QCoreApplication::translate("EditWords", "%1, %2 and %n more", nullptr, more)
                       .arg(labels[0], labels[1]);
  }
  return change;
}

}  // namespace kjosim::ui
