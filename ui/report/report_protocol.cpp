// The protocol section of the clinic report (report.h): for a protocol run, the session timeline
// (the Protocol tab's widget, drawn as vectors), the verdict table per block (RunMetrics::blocks)
// and, block by block, its verdict in the banner's colours with the reasons and where they
// happened, then the knee angle with θd and the current over the block's window (the report's
// own charts, zoomed to it). Deterministic: drawn twice per report, the same both times.
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <memory>

#include "ui/protocol/protocol_results.h"
#include "ui/protocol/protocol_timeline.h"
#include "ui/report/report_sections.h"
#include "ui/run/charts_panel.h"
#include "ui/run/verdict_banner.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
constexpr double kTimelineHeight_mm = 17.0;
constexpr double kBlockChartHeight_mm = 52.0;  // two per block, a block and a half per page
constexpr double kBandHeight_mm = 8.0;
constexpr double kTableRow_mm = 6.0;      // a row of the verdict table (a block name may wrap once)
constexpr double kReasonHeight_mm = 8.5;  // a reason with its place: two lines at 8 pt

QString clock(double t_s) {
  return QString::fromStdString(clockText(t_s));
}

/// A band in the verdict's colours: its chip word, then `title`; kept on the page of its
/// `reasons` lines and its first chart.
void verdictBand(ReportPainter& page, VerdictLevel level, const QString& title, int reasons) {
  const VerdictColours c = verdictColours(level);
  page.ensureSpace(kBandHeight_mm + kReasonHeight_mm * reasons + kBlockChartHeight_mm);
  QPainter& p = page.painter();
  const QRectF band(page.left(), page.y(), page.contentWidth(), page.mm(kBandHeight_mm));
  p.fillRect(band, c.band_bg);
  const QFont chip_font = page.font(9.0, true);
  const QFontMetricsF fm(chip_font, p.device());
  const QString chip = verdictChipText(level);
  double chip_w = 0.0;  // the widest chip word of the language: every band's title starts level
  for (const VerdictLevel l : {VerdictLevel::Ok, VerdictLevel::Caution, VerdictLevel::NotOk})
    chip_w = std::max(chip_w, fm.horizontalAdvance(verdictChipText(l)));
  const QRectF chip_rect(band.left() + page.mm(1.5), band.top() + page.mm(1.2),
                         chip_w + page.mm(3.0), band.height() - page.mm(2.4));
  p.fillRect(chip_rect, c.chip_bg);
  p.setFont(chip_font);
  p.setPen(c.chip_fg);
  p.drawText(chip_rect, Qt::AlignCenter, chip);
  p.setFont(page.font(10.0, true));
  p.setPen(QColor(26, 26, 26));
  p.drawText(QRectF(chip_rect.right() + page.mm(3.0), band.top(),
                    band.right() - chip_rect.right() - page.mm(4.0), band.height()),
             Qt::AlignLeft | Qt::AlignVCenter, title);
  page.advance(band.height() + page.mm(1.5));
}
}  // namespace

void ReportContent::protocol(ReportPainter& page) {
  const ReportRun& run = *in_.run;
  const std::shared_ptr<const ProtocolPlan> plan = run.protocol_plan;
  if (!plan || run.metrics.blocks.empty()) return;
  const double start_s = exerciseStart_s(in_.scenario.run);
  // No forced break (docs/report.md "Pages"): the heading keeps with the timeline and the table.
  page.heading(tr("The session, block by block"),
               kTimelineHeight_mm + 18.0 + kTableRow_mm * (1.0 + run.metrics.blocks.size()));
  const QString name =
      in_.scenario.protocol ? QString::fromStdString(in_.scenario.protocol->name) : tr("Protocol");
  const QString approach =
      start_s > 0.0 ? tr(", after the device's approach of %1 s").arg(reportFixed(start_s, 1))
                    : QString();
  page.paragraph(tr("%1: %n block(s), %2 in all (min:s%3). In each block's bar the sets' "
                    "exercise is solid, the rests pale, the moves grey.",
                    nullptr, static_cast<int>(plan->blocks().size()))
                     .arg(name, clock(plan->duration_s()), approach),
                 8.5);
  auto timeline = std::make_unique<ProtocolTimeline>();
  timeline->setAttribute(Qt::WA_DontShowOnScreen);
  timeline->setPlan(plan);
  timeline->setFixedSize(static_cast<int>(std::lround(page.contentWidth())),
                         static_cast<int>(std::lround(page.mm(kTimelineHeight_mm))));
  timeline->show();
  page.drawWidget(timeline.get(), kTimelineHeight_mm);
  page.space(2.0);

  // The table: one row per block, the verdict with its reasons and where.
  std::vector<QStringList> rows;
  for (std::size_t b = 0; b < run.metrics.blocks.size(); ++b) {
    const BlockMetrics& block = run.metrics.blocks[b];
    const RunMetrics& m = block.whole.metrics;
    int sets_ran = 0;
    for (const PartMetrics& s : block.sets) sets_ran += s.ran ? 1 : 0;
    const bool ran = block.whole.ran;
    rows.push_back(
        {QString("%1 %2").arg(b + 1).arg(QString::fromStdString(block.name)),
         tr("%1 of %2", "sets run of the block's sets").arg(sets_ran).arg(block.sets.size()),
         QString::fromUtf8("%1–%2").arg(clock(block.whole.t_begin_s), clock(block.whole.t_end_s)),
         ran ? reportFixed(m.rms_error_rad * kRadToDeg, 2) : "-",
         ran ? reportFixed(m.max_error_rad * kRadToDeg, 2) : "-",
         ran ? reportFixed(m.peak_current_A, 2) : "-",
         ran ? localVerdictWords(m.verdict.level) : tr("not run")});
  }
  page.table({tr("Block"), tr("Sets"), tr("Run time"), tr("RMS error [°]"), tr("Max error [°]"),
              tr("Peak current [A]"), tr("Verdict")},
             rows, {0.22, 0.09, 0.14, 0.12, 0.12, 0.16, 0.15});
  page.paragraph(tr("Each block judged on its own rows (run time, min:s), with the patient's "
                    "clinical limits; the reasons and where they happened are under each "
                    "block's charts."),
                 8.0);

  // Per block: the verdict band, its reasons, the angle and the current over its window.
  for (std::size_t b = 0; b < run.metrics.blocks.size(); ++b) {
    const BlockMetrics& block = run.metrics.blocks[b];
    if (!block.whole.ran) continue;
    const Verdict& v = block.whole.metrics.verdict;
    verdictBand(page, v.level,
                tr("Block %1 · %2 · %3–%4")
                    .arg(b + 1)
                    .arg(QString::fromStdString(block.name), clock(block.whole.t_begin_s),
                         clock(block.whole.t_end_s)),
                static_cast<int>(v.reasons.size()));
    for (const QString& line : blockVerdictText(v).split('\n').mid(1)) page.paragraph(line, 8.0);
    const double t0 = block.whole.t_begin_s;
    const double t1 = std::max(block.whole.t_end_s, t0 + 1e-3);
    charts_->setManualRange(t0, t1);
    for (const ChartId id : {ChartId::Angle, ChartId::Current}) {
      page.ensureSpace(kBlockChartHeight_mm);
      QWidget* frame = charts_->chartFrame(id);
      frame->resize(static_cast<int>(std::lround(page.contentWidth())),
                    static_cast<int>(std::lround(page.mm(kBlockChartHeight_mm))));
      charts_->markDirty();
      charts_->redraw(false);
      page.drawWidget(frame, kBlockChartHeight_mm);
    }
    page.space(2.0);
  }
  charts_->setView(ChartsPanel::View::Whole);  // as the whole-run charts left it
}

}  // namespace kjosim::ui
