#include "ui/leg/replay.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/signals.h"

namespace kjosim::ui {

namespace {

/// What one CSV column becomes: a chart channel's index (-1: none) and its scale to display
/// units, or the emergency-stop flag.
struct Column {
  int channel = -1;
  double display_per_unit = 1.0;
  bool emergency_stop = false;
  bool time = false;
};

std::vector<std::string_view> splitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    cells.push_back(line.substr(from, comma == std::string_view::npos ? comma : comma - from));
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  return cells;
}

bool readNumber(std::string_view cell, double& value) {
  const char* end = cell.data() + cell.size();
  const auto result = std::from_chars(cell.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

/// 12.345 as a person reads it (up to 6 significant digits).
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::shared_ptr<RunHistory> readRunRecording(const std::string& path, std::optional<double>* stop_s,
                                             std::string* error,
                                             const std::function<bool()>& cancelled) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return std::shared_ptr<RunHistory>();
  };
  Problems problems;
  const std::optional<std::string> text = readTextFile(path, problems, kMaxReplayBytes);
  if (!text) return fail(name + " " + problems.front().what);
  const std::string_view all(*text);
  const std::size_t header_end = all.find('\n');
  const std::string header(
      all.substr(0, header_end == std::string_view::npos ? all.size() : header_end + 1));
  if (!isRunCsvHeader(header.back() == '\n' ? header : header + "\n")) {
    return fail(name +
                " is not a run recording of KJO Sim: its first line should be the header the "
                "GUI and kjosim-cli run write (t_s,theta_d_rad,theta_rad,...)");
  }
  std::vector<Column> columns;
  for (std::string_view cell : splitCells(std::string_view(header).substr(0, header.find('\n')))) {
    Column c;
    for (const SignalSpec& s : kSignals) {
      if (cell != s.column) continue;
      c.time = s.key == Signal::Time;
      c.emergency_stop = s.key == Signal::EmergencyStop;
      c.channel = channelIndex(s.key);
      c.display_per_unit = s.display_per_unit;
    }
    columns.push_back(c);
  }
  auto history = std::make_shared<RunHistory>();
  if (stop_s) stop_s->reset();
  std::size_t from = header_end == std::string_view::npos ? all.size() : header_end + 1;
  long long line_no = 1;
  double last_t_s = -INFINITY;
  std::vector<std::string_view> cells;
  while (from < all.size()) {
    ++line_no;
    if (cancelled && line_no % 4096 == 0 && cancelled()) return nullptr;
    std::size_t end = all.find('\n', from);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(from, end - from);
    from = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    cells = splitCells(line);
    const std::string where = name + ", line " + std::to_string(line_no) + ": ";
    if (cells.size() != columns.size()) {
      return fail(where + std::to_string(cells.size()) + " values where the header has " +
                  std::to_string(columns.size()) + " columns");
    }
    double t_s = 0.0;
    bool stopped = false;
    ChannelValues values{};
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = 0.0;
      if (!readNumber(cells[i], v)) {
        return fail(where + "\"" + std::string(cells[i].substr(0, 40)) +
                    "\" is not a finite number");
      }
      const Column& c = columns[i];
      if (c.time) t_s = v;
      if (c.emergency_stop) stopped = v != 0.0;
      if (c.channel >= 0)
        values[static_cast<std::size_t>(c.channel)] = static_cast<float>(v * c.display_per_unit);
    }
    if (t_s < last_t_s) {
      return fail(where + "the time " + shortNumber(t_s) + " s goes back (the row before is at " +
                  shortNumber(last_t_s) + " s)");
    }
    last_t_s = t_s;
    history->appendValues(t_s, values);
    if (stopped && stop_s && !*stop_s) *stop_s = t_s;
  }
  if (history->empty()) return fail(name + " has a header but no rows to play back");
  return history;
}

std::shared_ptr<RunHistory> runIntoHistory(const Scenario& scenario,
                                           const std::function<bool()>& cancelled) {
  Scenario sc = scenario;
  sc.run.continuous = false;  // a replay plays a finished run: a continuous one to duration_s
  Simulation sim(sc);
  auto history = std::make_shared<RunHistory>();
  history->reserve(static_cast<std::size_t>(std::max<long long>(0, sim.plannedSteps())));
  while (sim.advance()) {
    history->append(sim.sample());
    if (cancelled && sim.stepsDone() % 1024 == 0 && cancelled()) return nullptr;
  }
  if (cancelled && cancelled()) return nullptr;  // a short run is all one check
  return history;
}

void ReplayClock::setSpan(double start_s, double end_s) {
  start_s_ = start_s;
  end_s_ = std::max(start_s, end_s);
  t_s_ = start_s_;
  playing_ = false;
}

void ReplayClock::seek(double t_s) {
  t_s_ = std::clamp(t_s, start_s_, end_s_);
}

void ReplayClock::play() {
  if (t_s_ >= end_s_) t_s_ = start_s_;
  playing_ = end_s_ > start_s_;
}

void ReplayClock::setSpeed(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) speed_ = factor;
}

void ReplayClock::advance(double wall_s) {
  if (!playing_ || !(wall_s > 0.0)) return;
  t_s_ = std::min(end_s_, t_s_ + wall_s * speed_);
  if (t_s_ >= end_s_) playing_ = false;
}

}  // namespace kjosim::ui
