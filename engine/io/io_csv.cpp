// Trajectory CSV files: a header naming t_s and theta_deg / theta_rad, then one sample a line;
// and the line splitting, number parsing and problem cap every CSV reader shares (io_internal.h).
#include <charconv>
#include <cmath>
#include <sstream>

#include "engine/io/io_internal.h"
#include "engine/run/signals.h"

namespace kjosim {

namespace fs = std::filesystem;
using namespace io_detail;

namespace io_detail {

bool CsvLines::next() {
  while (std::getline(in_, line_)) {
    ++line_no_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    const auto first = line_.find_first_not_of(" \t");
    if (first == std::string::npos || line_[first] == '#') continue;
    fields_.clear();
    std::size_t start = 0;
    while (true) {
      const auto comma = line_.find(',', start);
      const std::string_view f = std::string_view(line_).substr(
          start, comma == std::string::npos ? std::string::npos : comma - start);
      const auto a = f.find_first_not_of(" \t\"");
      const auto b = f.find_last_not_of(" \t\"");
      fields_.emplace_back(a == std::string::npos ? std::string_view() : f.substr(a, b - a + 1));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return true;
  }
  return false;
}

bool finiteNumber(const std::string& field, double& value) {
  const char* b = field.data();
  const char* e = field.data() + field.size();
  const auto res = std::from_chars(b, e, value);
  return !field.empty() && res.ec == std::errc() && res.ptr == e && std::isfinite(value);
}

void LineProblems::add(std::size_t line, std::string what) {
  if (count_++ < kMaxReported)
    out_.push_back({file_, "line " + std::to_string(line), std::move(what)});
}

void LineProblems::finish() {
  if (count_ > kMaxReported)
    out_.push_back(
        {file_, "", "... and " + std::to_string(count_ - kMaxReported) + " more problems"});
}

}  // namespace io_detail

std::optional<TrajectorySpec> parseTrajectoryCsv(const std::string& text, const std::string& file,
                                                 Problems& problems) {
  const std::size_t before = problems.size();
  LineProblems line_problems(file, problems);
  const auto addp = [&](std::size_t line, std::string what) {
    line_problems.add(line, std::move(what));
  };
  TrajectorySpec spec;
  spec.type = TrajectoryType::Csv;
  spec.name = fileStem(file);
  spec.csv_file = file;
  int t_col = -1, a_col = -1;
  double scale = 1.0;
  std::size_t columns = 0;
  CsvLines lines(text);
  while (lines.next()) {
    const std::size_t line_no = lines.lineNumber();
    const std::vector<std::string>& fields = lines.fields();
    if (t_col < 0) {  // header
      // A run's recording reads back as a trajectory: its time and true angle columns.
      const char* run_time = signalSpec(Signal::Time).column;
      const char* run_angle = signalSpec(Signal::Angle).column;
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c] == run_time || fields[c] == "time_s") t_col = static_cast<int>(c);
        if (fields[c] == "theta_deg" || fields[c] == "angle_deg")
          a_col = static_cast<int>(c), scale = 3.14159265358979323846 / 180.0;
        if (fields[c] == run_angle || fields[c] == "angle_rad")
          a_col = static_cast<int>(c), scale = 1.0;
      }
      if (t_col < 0 || a_col < 0) {
        // Not a trajectory CSV (perhaps not a CSV at all: any file can be named as csv_file),
        // so none of its text is quoted back.
        addp(line_no,
             "the first line must be a header naming a time column t_s and an angle column "
             "theta_deg or theta_rad (it names neither: is this a trajectory CSV?)");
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
      if (!finiteNumber(f, v[k])) {
        addp(line_no, std::string(k == 0 ? "t_s" : "angle") + ": not a finite number (got \"" +
                          excerpt(f, 30) + "\")");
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
  line_problems.finish();
  if (problems.size() == before && spec.samples.size() < 2) {
    problems.push_back(
        {file, "", "needs at least 2 data rows (got " + std::to_string(spec.samples.size()) + ")"});
  }
  if (problems.size() != before) return std::nullopt;
  return spec;
}

}  // namespace kjosim
