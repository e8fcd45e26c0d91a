// OpenSim motion and storage files (.mot / .sto): the header up to `endheader`, the column names,
// the rows; the knee column becomes a csv-type exercise with flexion = -knee_angle.
#include "engine/io/motion_io.h"

#include <cmath>
#include <sstream>

#include "engine/io/io_internal.h"
#include "engine/schema/units.h"

namespace kjosim {

using namespace io_detail;

namespace {

constexpr double kMaxFlexion_deg = 120.0;
constexpr std::size_t kMaxMotionRows = 2000000;  // the samples table's own limit

std::string trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

/// Fields split at tabs and blanks (OpenSim writes tabs; hand-made files often use blanks).
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string f;
  while (in >> f) out.push_back(f);
  return out;
}

/// The file's lines, a trailing CR stripped.
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t nl = std::min(text.find('\n', at), text.size());
    std::string line = text.substr(at, nl - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    if (nl == text.size()) break;
    at = nl + 1;
  }
  return lines;
}

struct MotionHeader {
  std::size_t column_line = 0;  // 0-based index of the column-name line
  std::vector<std::string> columns;
  std::string in_degrees;  // "yes", "no" or "" (absent)
  std::optional<long long> n_rows, n_columns;
};

/// The header and the column line; nullopt with a problem when they cannot be read.
std::optional<MotionHeader> readHeader(const std::vector<std::string>& lines,
                                       const std::string& file, Problems* problems) {
  auto refuse = [&](std::string where, std::string what) {
    if (problems) problems->push_back({file, std::move(where), std::move(what)});
    return std::nullopt;
  };
  MotionHeader h;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const std::string line = trimmed(lines[i]);
    if (line == "endheader") break;
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;  // the name line, or a free comment line of .mot
    const std::string key = trimmed(line.substr(0, eq)), value = trimmed(line.substr(eq + 1));
    const std::string where = "line " + std::to_string(i + 1);
    if (key == "inDegrees") {
      if (value != "yes" && value != "no")
        return refuse(where, "inDegrees must be yes or no (got \"" + excerpt(value, 20) + "\")");
      h.in_degrees = value;
    } else if (key == "nRows" || key == "nColumns") {
      double v = 0.0;
      if (!finiteNumber(value, v) || v < 0.0 || v != std::floor(v) || v > 1e12)
        return refuse(where, key + " must be a whole number (got \"" + excerpt(value, 20) + "\")");
      (key == "nRows" ? h.n_rows : h.n_columns) = static_cast<long long>(v);
    }
  }
  if (i == lines.size()) {
    return refuse("",
                  "has no endheader line: an OpenSim motion file's header ends with one (is "
                  "this a .mot or .sto file?)");
  }
  if (h.in_degrees.empty()) {
    return refuse("",
                  "the header does not say inDegrees=yes or inDegrees=no, so the unit of "
                  "its angles is unknown");
  }
  for (++i; i < lines.size() && trimmed(lines[i]).empty(); ++i) {
  }
  if (i == lines.size()) return refuse("", "has no column names after endheader");
  h.column_line = i;
  h.columns = splitFields(lines[i]);
  if (h.columns.empty() || h.columns.front() != "time") {
    return refuse("line " + std::to_string(i + 1),
                  "the first column after endheader must be time (got \"" +
                      excerpt(h.columns.empty() ? "" : h.columns.front(), 30) + "\")");
  }
  if (h.n_columns && *h.n_columns != static_cast<long long>(h.columns.size())) {
    return refuse("", "the header says nColumns=" + std::to_string(*h.n_columns) + " but line " +
                          std::to_string(i + 1) + " names " + std::to_string(h.columns.size()) +
                          " columns");
  }
  return h;
}

std::vector<std::string> kneeColumnsOf(const MotionHeader& h) {
  std::vector<std::string> out;
  for (const std::string& c : h.columns) {
    if (c.rfind("knee_angle", 0) == 0) out.push_back(c);
  }
  return out;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::vector<std::string> motionKneeColumns(const std::string& text) {
  if (text.size() > kMaxInputBytes) return {};
  const auto header = readHeader(splitLines(text), "", nullptr);
  return header ? kneeColumnsOf(*header) : std::vector<std::string>{};
}

std::optional<MotionImport> parseMotionFile(const std::string& text, const std::string& file,
                                            const MotionImportOptions& options,
                                            Problems& problems) {
  if (text.size() > kMaxInputBytes) {
    problems.push_back({file, "",
                        "is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB (" +
                            std::to_string(text.size()) + " bytes)"});
    return std::nullopt;
  }
  const std::vector<std::string> lines = splitLines(text);
  const auto header = readHeader(lines, file, &problems);
  if (!header) return std::nullopt;
  std::size_t col = 0;
  for (; col < header->columns.size() && header->columns[col] != options.column; ++col) {
  }
  if (col == header->columns.size()) {
    std::string found;
    for (const std::string& c : kneeColumnsOf(*header)) found += (found.empty() ? "" : ", ") + c;
    problems.push_back({file, "line " + std::to_string(header->column_line + 1),
                        "has no column " + excerpt(options.column, 40) +
                            " (knee columns found: " + (found.empty() ? "none" : found) + ")"});
    return std::nullopt;
  }
  const bool degrees = header->in_degrees == "yes";
  const double to_deg = degrees ? 1.0 : 180.0 / kPi;
  const std::size_t before = problems.size();
  LineProblems line_problems(file, problems);
  std::vector<std::vector<double>> rows;  // [t_s as in the file, flexion_deg]
  for (std::size_t i = header->column_line + 1; i < lines.size(); ++i) {
    if (trimmed(lines[i]).empty()) continue;
    const std::vector<std::string> fields = splitFields(lines[i]);
    if (fields.size() != header->columns.size()) {
      line_problems.add(i + 1, "has " + std::to_string(fields.size()) +
                                   " fields, the column line has " +
                                   std::to_string(header->columns.size()));
      continue;
    }
    double t = 0.0, angle = 0.0;
    if (!finiteNumber(fields[0], t)) {
      line_problems.add(i + 1,
                        "time: not a finite number (got \"" + excerpt(fields[0], 30) + "\")");
      continue;
    }
    if (!finiteNumber(fields[col], angle)) {
      line_problems.add(i + 1, options.column + ": not a finite number (got \"" +
                                   excerpt(fields[col], 30) + "\")");
      continue;
    }
    if (!rows.empty() && !(t > rows.back()[0])) {
      line_problems.add(i + 1, "time must increase (got " + formatNumber(t) + " s after " +
                                   formatNumber(rows.back()[0]) + " s)");
      continue;
    }
    if (rows.size() == kMaxMotionRows) {
      line_problems.add(i + 1, "more than " + std::to_string(kMaxMotionRows) + " rows");
      break;
    }
    rows.push_back({t, -angle * to_deg});
  }
  line_problems.finish();
  if (problems.size() != before) return std::nullopt;
  if (rows.size() < 2) {
    problems.push_back(
        {file, "", "needs at least 2 data rows (got " + std::to_string(rows.size()) + ")"});
    return std::nullopt;
  }
  if (header->n_rows && *header->n_rows != static_cast<long long>(rows.size())) {
    problems.push_back({file, "",
                        "the header says nRows=" + std::to_string(*header->n_rows) +
                            " but the file has " + std::to_string(rows.size()) + " rows"});
    return std::nullopt;
  }
  // The worst sample outside 0-120 deg: refused, or clipped with a note.
  std::size_t outside = 0, worst = 0;
  double worst_by = 0.0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double by = rows[r][1] < 0.0               ? -rows[r][1]
                      : rows[r][1] > kMaxFlexion_deg ? rows[r][1] - kMaxFlexion_deg
                                                     : 0.0;
    if (by > 0.0) ++outside;
    if (by > worst_by) worst_by = by, worst = r;
  }
  MotionImport out;
  const double t0 = rows.front()[0];
  const std::string what =
      options.column + " = " + fixed(-rows[worst][1] / to_deg, degrees ? 2 : 4) +
      (degrees ? " deg" : " rad") + " at time " + formatNumber(rows[worst][0]) + " s, " +
      fixed(rows[worst][1], 2) + " deg of flexion";
  if (outside > 0 && !options.clip) {
    problems.push_back({file, "line " + std::to_string(header->column_line + 2 + worst),
                        std::to_string(outside) +
                            (outside == 1 ? " sample leaves" : " samples leave") +
                            " the 0 to 120 deg range of the device (the worst: " + what +
                            "); clip them (--clip) or use another column"});
    return std::nullopt;
  }
  out.notes.push_back("Knee flexion = -" + options.column +
                      ": OpenSim's gait models count knee flexion negative, this project counts "
                      "0 deg = extended and flexion positive.");
  out.notes.push_back(degrees ? "Angles read in degrees (inDegrees=yes)."
                              : "Angles converted from radians to degrees (inDegrees=no).");
  if (t0 != 0.0) {
    out.notes.push_back("Times shifted by " + formatNumber(-t0) +
                        " s to start at 0 (the file starts at " + formatNumber(t0) + " s).");
  }
  if (outside > 0) {
    out.notes.push_back(std::to_string(outside) + " of " + std::to_string(rows.size()) +
                        " samples clipped into 0 to 120 deg (the worst: " + what + ").");
  }
  TrajectorySpec& spec = out.spec;
  spec.type = TrajectoryType::Csv;
  spec.name = excerpt(fileStem(file) + " " + options.column, 80);
  spec.description =
      excerpt("Knee flexion from " + options.column + " of the OpenSim motion file " +
                  fileStem(file) + " (flexion = -knee angle).",
              2000);
  spec.samples.reserve(rows.size());
  for (const auto& r : rows) {
    const double flexion_deg = std::min(std::max(r[1], 0.0), kMaxFlexion_deg);
    // Capped at the samples table's own 120 deg in rad, which the product may pass by an ulp.
    spec.samples.push_back({r[0] - t0, std::min(flexion_deg * kPi / 180.0, 2.0943951023931953)});
  }
  spec.samples.front()[0] = 0.0;
  return out;
}

std::optional<MotionImport> loadMotionFile(const std::string& path,
                                           const MotionImportOptions& options, Problems& problems) {
  const auto text = readTextFile(path, problems);
  if (!text) return std::nullopt;
  return parseMotionFile(*text, path, options, problems);
}

}  // namespace kjosim
