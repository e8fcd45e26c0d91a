#include "ui/protocol/protocol_results.h"

#include <QHeaderView>
#include <QLocale>

#include "engine/model/protocol.h"
#include "ui/protocol/protocol_timeline.h"
#include "ui/run/verdict_banner.h"
#include "ui/widgets/phrase_text.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;

QTableWidgetItem* cell(const QString& text, bool number = true) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}
}  // namespace

QString blockVerdictText(const Verdict& verdict) {
  QStringList lines{localVerdictWords(verdict.level)};
  for (const VerdictReason& r : verdict.reasons) {
    QString line = localText(r.phrase, r.text);
    if (!r.where.empty()) line += " (" + localText(r.where_phrase, r.where) + ")";
    lines << line;
  }
  return lines.join("\n");
}

ProtocolResults::ProtocolResults(QWidget* parent) : QTableWidget(0, kColumns, parent) {
  setObjectName("protocolResults");
  setHorizontalHeaderLabels({tr("Block"), tr("Sets"), tr("Time"), tr("RMS e [°]"), tr("Max e [°]"),
                             tr("Peak i [A]"), tr("Verdict")});
  horizontalHeaderItem(kRms)->setToolTip(tr("RMS tracking error θd − θ, degrees"));
  horizontalHeaderItem(kMax)->setToolTip(tr("Largest |θd − θ|, degrees"));
  horizontalHeaderItem(kPeak)->setToolTip(tr("Peak |motor current|, ampere"));
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setStretchLastSection(true);
  verticalHeader()->hide();
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setWordWrap(false);  // one line a block: the verdict's reasons in full in its tooltip
  connect(this, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = selectionModel()->selectedRows();
    if (rows.isEmpty()) return;
    const int b = rows.front().row();
    if (b < 0 || b >= static_cast<int>(blocks_.size())) return;
    const PartMetrics& whole = blocks_[static_cast<std::size_t>(b)].whole;
    emit blockSelected(b, whole.t_begin_s, whole.t_end_s);
  });
  clearResults(tr("Run the protocol to see the results per block."));
}

void ProtocolResults::clearResults(const QString& why) {
  blocks_.clear();
  clearSpans();
  setRowCount(1);  // one row that says why the table is empty
  setSpan(0, 0, 1, kColumns);
  setItem(0, 0, cell(why, false));
}

void ProtocolResults::showResults(const std::vector<BlockMetrics>& blocks) {
  const int kept = currentRow();
  blocks_ = blocks;
  const QSignalBlocker quiet(this);
  clearSpans();
  setRowCount(static_cast<int>(blocks.size()));
  for (int b = 0; b < rowCount(); ++b) {
    const BlockMetrics& block = blocks[static_cast<std::size_t>(b)];
    const RunMetrics& m = block.whole.metrics;
    int sets_ran = 0;
    for (const PartMetrics& s : block.sets) sets_ran += s.ran ? 1 : 0;
    auto* name = cell(QString("%1 %2").arg(b + 1).arg(QString::fromStdString(block.name)), false);
    name->setForeground(protocolBlockColour(b).darker(130));
    setItem(b, kBlock, name);
    setItem(b, kSets, cell(tr("%1 of %2").arg(sets_ran).arg(block.sets.size())));
    setItem(b, kSpan,
            cell(QString::fromUtf8("%1–%2").arg(
                QString::fromStdString(clockText(block.whole.t_begin_s)),
                QString::fromStdString(clockText(block.whole.t_end_s)))));
    const bool ran = block.whole.ran;
    setItem(b, kRms, cell(ran ? QLocale().toString(m.rms_error_rad * kRadToDeg, 'f', 2) : "–"));
    setItem(b, kMax, cell(ran ? QLocale().toString(m.max_error_rad * kRadToDeg, 'f', 2) : "–"));
    setItem(b, kPeak, cell(ran ? QLocale().toString(m.peak_current_A, 'f', 2) : "–"));
    const QString verdict = ran ? blockVerdictText(m.verdict) : tr("not reached");
    auto* v = cell(QString(verdict).replace('\n', QString::fromUtf8(" · ")), false);
    v->setToolTip(verdict);
    setItem(b, kVerdict, v);
    if (ran) {
      const VerdictColours c = verdictColours(m.verdict.level);
      for (int col = 0; col < kColumns; ++col) item(b, col)->setBackground(c.band_bg);
    }
  }
  if (kept >= 0 && kept < rowCount()) selectRow(kept);
}

}  // namespace kjosim::ui
