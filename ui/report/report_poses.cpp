#include "ui/report/report_poses.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

#include "ui/leg/leg_painter.h"
#include "ui/leg/leg_scene.h"
#include "ui/report/report_painter.h"
#include "ui/report/report_sections.h"
#include "ui/setup/run_reference.h"

namespace kjosim::ui {

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;
constexpr double kCellHeight_mm = 40.0;     // the drawing; the words go under it
constexpr double kCaptionHeight_mm = 11.0;  // the time and two lines of reason
constexpr int kPerRow = 3;
// The scan's columns: every row of a run up to this many (the chart store's min/max columns
// beyond, which keep each extreme's row, and a first contact to within a column).
constexpr int kScanColumns = 1 << 17;

struct Extreme {
  double t_s = 0.0;
  double value = 0.0;       // signed
  double magnitude = -1.0;  // |value|; -1: none seen
};

/// Two decimals with a true minus sign, as the leg view prints its values.
QString signedText(double v) {
  const QString s = reportFixed(std::abs(v), 2);
  const bool shows_zero = QString::number(std::abs(v), 'f', 2).toDouble() == 0.0;  // "0.00"
  return v < 0.0 && !shows_zero ? QString::fromUtf8("\u2212") + s : s;
}

QString timeText(double t_s) {
  return QString("t = %1 s").arg(reportFixed(t_s, 3));
}

}  // namespace

std::vector<PoseMoment> poseMoments(const Scenario& scenario, const ReportRun& run) {
  std::vector<PoseMoment> out;
  const RunHistory& h = *run.history;
  if (h.empty()) return out;
  const LegScene scene = legScene(scenario);
  using K = PoseMoment::Kind;
  out.push_back({K::Start, h.startTime_s(),
                 QCoreApplication::translate("ReportPoses", "Start", "the run's")});
  if (const std::optional<double> a = approachEnd_s(scenario.run); a && *a <= h.endTime_s()) {
    if (const auto v = h.valueAt(*a))
      out.push_back(
          {K::ApproachEnd, v->t_s,
           QCoreApplication::translate("ReportPoses", "End of the approach: the exercise begins")});
  }
  // Every row (min/max columns for a run longer than kScanColumns rows) of θ, e and i.
  const int columns = static_cast<int>(std::min<long long>(kScanColumns, h.rowCount()));
  const auto lines = h.decimateChannels(
      channelBit(Signal::Angle) | channelBit(Signal::Error) | channelBit(Signal::Current),
      h.startTime_s(), h.endTime_s() + 1e-9, std::max(1, columns));
  auto line = [&lines](Signal s) -> const QList<QPointF>& {
    return lines[static_cast<std::size_t>(channelIndex(s))];
  };
  const double judged_from_s = run.metrics.verdict.startup_end_s;
  Extreme error, current;
  for (const QPointF& p : line(Signal::Error)) {
    if (p.x() >= judged_from_s && std::abs(p.y()) > error.magnitude)
      error = {p.x(), p.y(), std::abs(p.y())};
  }
  for (const QPointF& p : line(Signal::Current)) {
    if (std::abs(p.y()) > current.magnitude) current = {p.x(), p.y(), std::abs(p.y())};
  }
  if (error.magnitude >= 0.0)
    out.push_back(
        {K::LargestError, error.t_s,
         QCoreApplication::translate("ReportPoses", "Largest error after the start-up: %1°")
             .arg(signedText(error.value))});
  if (current.magnitude > 0.0) {
    const double pct = scene.i_max_A > 0.0 ? 100.0 * current.magnitude / scene.i_max_A : 0.0;
    out.push_back({K::PeakCurrent, current.t_s,
                   QCoreApplication::translate("ReportPoses", "Peak current: %1 A, %2 % of i_max")
                       .arg(signedText(current.value))
                       .arg(std::lround(pct))});
  }
  for (const QPointF& p : line(Signal::Angle)) {
    const double theta = p.y() / kRadToDeg;
    if (theta < scene.theta_min_rad || theta > scene.theta_max_rad) {
      out.push_back(
          {K::StopContact, p.x(),
           QCoreApplication::translate("ReportPoses", "First stop contact, at the %1° stop")
               .arg(std::lround(
                   (theta < scene.theta_min_rad ? scene.theta_min_rad : scene.theta_max_rad) *
                   kRadToDeg))});
      break;
    }
  }
  if (run.stop_s) {
    if (const auto v = h.valueAt(*run.stop_s))
      out.push_back(
          {K::EmergencyStop, v->t_s,
           QCoreApplication::translate("ReportPoses", "Emergency stop: the drive is off")});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PoseMoment& a, const PoseMoment& b) { return a.t_s < b.t_s; });
  return out;
}

void drawPoseStrip(ReportPainter& page, const Scenario& scenario, const ReportRun& run) {
  const std::vector<PoseMoment> moments = poseMoments(scenario, run);
  page.paragraph(
      QCoreApplication::translate(
          "ReportPoses",
          "The knee seen from the side (the patient faces right) as the leg view draws it: the "
          "shank and foot at θ, the dashed ghost where the exercise wants them (θd), the 0° and "
          "120° stops and the free range (grey arc), the exercise's range (blue arc), the "
          "motor's torque as an arc arrow at the knee (its length the share of i_max, blue, "
          "orange when high, vermillion at the limit), the patient's torque τk in green, a push "
          "τext in purple; positive torques turn towards flexion (clockwise here)."),
      8.0);
  const LegScene scene = legScene(scenario);
  LegPaintOptions options;
  options.setFont(page.font(7.0));
  const double gap = page.mm(3.0);
  const double cell_w = (page.contentWidth() - (kPerRow - 1) * gap) / kPerRow;
  const double cell_h = page.mm(kCellHeight_mm), caption_h = page.mm(kCaptionHeight_mm);
  QPainter& p = page.painter();
  for (std::size_t i = 0; i < moments.size(); i += kPerRow) {
    page.ensureSpace(kCellHeight_mm + kCaptionHeight_mm + 2.0);
    const double y = page.y();
    for (std::size_t j = i; j < std::min(moments.size(), i + kPerRow); ++j) {
      const PoseMoment& m = moments[j];
      const double x = page.left() + static_cast<double>(j - i) * (cell_w + gap);
      const QRectF cell(x, y, cell_w, cell_h);
      const auto value = run.history->valueAt(m.t_s);
      if (!value) continue;
      const LegPose pose = legPose(*value, scene, run.stop_s);
      paintLeg(p, LegLayout(scene, cell, options.font), scene, pose, options);
      p.save();
      p.setPen(QPen(QColor(190, 190, 190), 0.0));
      p.setBrush(Qt::NoBrush);
      p.drawRect(cell);
      const QRectF caption(x, y + cell_h + page.mm(1.0), cell_w, caption_h);
      p.setFont(page.font(8.0, true));
      p.setPen(QColor(26, 26, 26));
      p.drawText(caption, Qt::AlignLeft | Qt::AlignTop, timeText(m.t_s));
      p.setFont(page.font(7.5));
      p.drawText(caption.adjusted(0, page.mm(3.6), 0, 0),
                 Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, m.reason);
      p.restore();
    }
    page.advance(cell_h + caption_h + page.mm(3.0));
  }
}

}  // namespace kjosim::ui
