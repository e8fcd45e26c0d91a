#include "protocol_table.h"

#include <cstdio>

#include "engine/model/protocol.h"

namespace kjosim::cli {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

std::string line(const std::string& label, double from_s, double to_s, const std::string& verdict,
                 const RunMetrics& m) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-32.32s %8s %8s  %-8s %8.3f %8.3f %7.2f", label.c_str(),
                clockText(from_s).c_str(), clockText(to_s).c_str(), verdict.c_str(),
                m.rms_error_rad * kDegPerRad, m.max_error_rad * kDegPerRad, m.peak_current_A);
  return buf;
}

}  // namespace

std::vector<std::string> blockTable(const RunMetrics& m) {
  if (m.blocks.empty()) return {};
  char head[160];
  std::snprintf(head, sizeof head, "%-32s %8s %8s  %-8s %8s %8s %7s", "block", "from", "to",
                "verdict", "rms_deg", "max_deg", "peak_A");
  std::vector<std::string> out = {head};
  for (std::size_t i = 0; i < m.blocks.size(); ++i) {
    const BlockMetrics& b = m.blocks[i];
    const std::string verdict =
        b.whole.ran ? std::string(verdictWords(b.whole.metrics.verdict.level)) : "not run";
    out.push_back(line(std::to_string(i + 1) + " " + b.name, b.whole.t_begin_s, b.whole.t_end_s,
                       verdict, b.whole.metrics));
  }
  out.push_back(line("session", 0.0, m.duration_s, std::string(verdictWords(m.verdict.level)), m));
  for (const VerdictReason& r : m.verdict.reasons) {
    out.push_back("  " + std::string(verdictWords(r.level)) + ": " + r.text +
                  (r.where.empty() ? "" : " (" + r.where + ")"));
  }
  return out;
}

}  // namespace kjosim::cli
