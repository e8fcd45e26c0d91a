#include "engine/identify/recording.h"

#include <openssl/evp.h>

#include <cmath>

#include "engine/io/io_internal.h"
#include "engine/io/recorder.h"
#include "engine/run/signals.h"

namespace kjosim {

using namespace io_detail;

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

int columnOf(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == name) return static_cast<int>(c);
  }
  return -1;
}

std::string headerList(const std::vector<std::string>& header) {
  std::string out;
  for (std::size_t c = 0; c < header.size() && c < 12; ++c) {
    out += (c ? ", " : "") + excerpt(header[c], 30);
  }
  if (header.size() > 12) out += ", ...";
  return out;
}

bool endsWith(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

std::string sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (unsigned int k = 0; k < length; ++k) {
    out += kHex[digest[k] >> 4];
    out += kHex[digest[k] & 15];
  }
  return out;
}

std::optional<Recording> parseRecordingCsv(const std::string& text, const std::string& file,
                                           const RecordingColumns& columns, Problems& problems) {
  const std::size_t before = problems.size();
  LineProblems line_problems(file, problems);
  const auto addp = [&](std::size_t line, std::string what) {
    line_problems.add(line, std::move(what));
  };
  Recording rec;
  rec.file = file;
  int t_col = -1, a_col = -1, i_col = -1, sat_col = -1, stop_col = -1;
  double scale = 1.0;
  std::size_t width = 0;
  bool have_header = false;
  CsvLines lines(text);
  while (lines.next()) {
    const std::size_t line_no = lines.lineNumber();
    const std::vector<std::string>& fields = lines.fields();
    if (!have_header) {
      have_header = true;
      width = fields.size();
      const bool run_csv = isRunCsvHeader(lines.line() + "\n");
      rec.time_column = !columns.time.empty() ? columns.time : signalSpec(Signal::Time).column;
      rec.current_column =
          !columns.current.empty() ? columns.current : signalSpec(Signal::Current).column;
      if (!columns.theta.empty()) {
        rec.theta_column = columns.theta;
      } else if (columnOf(fields, signalSpec(Signal::AngleMeasured).column) >= 0) {
        rec.theta_column = signalSpec(Signal::AngleMeasured).column;
      } else {
        rec.theta_column = signalSpec(Signal::Angle).column;
      }
      t_col = columnOf(fields, rec.time_column);
      a_col = columnOf(fields, rec.theta_column);
      i_col = columnOf(fields, rec.current_column);
      rec.theta_unit = columns.theta_unit.value_or(
          endsWith(rec.theta_column, "_deg") ? AngleUnit::Degree : AngleUnit::Radian);
      scale = rec.theta_unit == AngleUnit::Degree ? kDegToRad : 1.0;
      if (run_csv) {
        sat_col = columnOf(fields, signalSpec(Signal::Saturated).column);
        stop_col = columnOf(fields, signalSpec(Signal::StopContact).column);
      }
      std::string missing;
      const std::pair<int, const std::string*> needed[] = {
          {t_col, &rec.time_column}, {a_col, &rec.theta_column}, {i_col, &rec.current_column}};
      for (const auto& [col, name] : needed) {
        if (col < 0) missing += (missing.empty() ? "" : ", ") + excerpt(*name, 40);
      }
      if (!missing.empty()) {
        problems.push_back(
            {file, "line " + std::to_string(line_no),
             "the header has no column " + missing + " (it has: " + headerList(fields) + ")"});
        return std::nullopt;
      }
      continue;
    }
    if (fields.size() != width) {
      addp(line_no, "has " + std::to_string(fields.size()) + " fields, the header has " +
                        std::to_string(width));
      continue;
    }
    const int cols[3] = {t_col, a_col, i_col};
    const std::string* names[3] = {&rec.time_column, &rec.theta_column, &rec.current_column};
    double v[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const std::string& f = fields[static_cast<std::size_t>(cols[k])];
      if (!finiteNumber(f, v[k])) {
        addp(line_no, "column " + excerpt(*names[k], 40) + ": not a finite number (got \"" +
                          excerpt(f, 30) + "\")");
        ok = false;
      }
    }
    if (!ok) continue;
    if (!rec.t_s.empty() && !(v[0] > rec.t_s.back())) {
      addp(line_no, "column " + excerpt(rec.time_column, 40) + ": time must increase (got " +
                        formatNumber(v[0]) + " s after " + formatNumber(rec.t_s.back()) + " s)");
      continue;
    }
    rec.t_s.push_back(v[0]);
    rec.theta_rad.push_back(v[1] * scale);
    rec.current_A.push_back(v[2]);
    const auto flagAt = [&](int col) -> std::uint8_t {
      return fields[static_cast<std::size_t>(col)] == "1" ? 1 : 0;
    };
    if (sat_col >= 0) rec.saturated.push_back(flagAt(sat_col));
    if (stop_col >= 0) rec.stop_contact.push_back(flagAt(stop_col));
    if (rec.t_s.size() > kMaxRecordingRows) {
      addp(line_no, "more than " + std::to_string(kMaxRecordingRows) + " rows");
      break;
    }
  }
  if (!have_header) {
    problems.push_back(
        {file, "", "has no header line (expected column names, e.g. t_s,theta_rad,current_A)"});
    return std::nullopt;
  }
  line_problems.finish();
  if (problems.size() == before && rec.t_s.size() < 100) {
    problems.push_back({file, "",
                        "needs at least 100 data rows to identify from (got " +
                            std::to_string(rec.t_s.size()) + ")"});
  }
  if (problems.size() != before) return std::nullopt;
  return rec;
}

std::optional<Recording> loadRecording(const std::string& path, const RecordingColumns& columns,
                                       Problems& problems) {
  const auto text = readTextFile(path, problems, std::size_t{512} * 1024 * 1024);
  if (!text) return std::nullopt;
  auto rec = parseRecordingCsv(*text, path, columns, problems);
  if (rec) rec->sha256 = sha256Hex(*text);
  return rec;
}

}  // namespace kjosim
