#include "ui/report/report_painter.h"

#include <QFontDatabase>
#include <QFontMetricsF>
#include <QPagedPaintDevice>
#include <QTextLayout>
#include <QWidget>
#include <algorithm>
#include <cmath>

#include "ui/run/verdict_banner.h"

namespace kjosim::ui {

namespace {

const QColor kInk(26, 26, 26);
const QColor kRule(190, 196, 204);
const QColor kShade(240, 242, 245);

/// `text` broken into lines no wider than `width` (device units) in `font`, on `device`;
/// explicit newlines are kept. Long words are broken anywhere (QTextOption::WrapAnywhere after
/// a word that does not fit), so nothing is ever clipped at the margin.
/// keep_indent: leading spaces stay (the appendix's JSON keeps its indentation).
QStringList wrapLines(const QString& text, const QFont& font, QPaintDevice* device, double width,
                      bool keep_indent = false) {
  QStringList out;
  for (const QString& para : text.split('\n')) {
    if (para.isEmpty()) {
      out << QString();
      continue;
    }
    QTextLayout layout(para, font, device);
    QTextOption option;
    option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
    layout.setTextOption(option);
    layout.beginLayout();
    QString carried;  // spaces a verbatim line was broken at
    for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
      line.setLineWidth(width);
      const QString piece = para.mid(line.textStart(), line.textLength());
      if (!keep_indent) {
        out << piece.trimmed();
      } else {
        // Verbatim text: a line broken to fit goes on after a mark, so that a reader (or a
        // script: sed -z 's/\n↪//g') joins it back. The spaces it was broken at begin the
        // continuation (after the mark), not end this line, where text extractors drop them.
        int end = static_cast<int>(piece.size());
        while (end > 0 && piece[end - 1] == ' ') --end;
        out << (line.textStart() > 0 ? QString::fromUtf8("↪") : QString()) + carried +
                   piece.left(end);
        carried = piece.mid(end);
      }
    }
    layout.endLayout();
  }
  return out;
}

}  // namespace

ReportPainter::ReportPainter(QPagedPaintDevice& device, QPainter& painter, ReportFooter footer,
                             int page_count)
    : device_(device), painter_(painter), footer_(std::move(footer)), page_count_(page_count) {
  y_ = mm(kMarginTop_mm);
  painter_.setRenderHint(QPainter::Antialiasing);
  painter_.setRenderHint(QPainter::TextAntialiasing);
}

double ReportPainter::mm(double millimetres) const {
  return millimetres / 25.4 * device_.logicalDpiY();
}
double ReportPainter::left() const {
  return mm(kMarginLeft_mm);
}
double ReportPainter::contentWidth() const {
  return mm(contentWidth_mm());
}
double ReportPainter::bottom() const {
  return mm(kPageHeight_mm - kMarginBottom_mm);
}
double ReportPainter::remaining_mm() const {
  return (bottom() - y_) / mm(1.0);
}

QFont ReportPainter::font(double point_size, bool bold) const {
  QFont f("DejaVu Sans");
  f.setStyleHint(QFont::SansSerif);
  // Qt 6.4's PDF engine places shaped combining marks about a line too high (the hat of ψ̂
  // floated over the row above); unshaped, the font's own mark offsets put it on its letter.
  f.setStyleStrategy(QFont::PreferNoShaping);
  f.setPointSizeF(point_size);
  f.setBold(bold);
  return f;
}

void ReportPainter::ensureSpace(double height_mm) {
  if (y_ > mm(kMarginTop_mm) + 1.0 && mm(height_mm) > bottom() - y_) newPage();
}

void ReportPainter::newPage() {
  drawFooter();
  device_.newPage();
  ++page_;
  y_ = mm(kMarginTop_mm);
}

void ReportPainter::finish() {
  drawFooter();
}

void ReportPainter::drawFooter() {
  painter_.save();
  const QFont f = font(7.5);
  painter_.setFont(f);
  painter_.setPen(QColor(80, 86, 94));
  const double top = mm(kPageHeight_mm - kMarginBottom_mm + 6.0);
  painter_.setPen(QPen(kRule, mm(0.2)));
  painter_.drawLine(QPointF(left(), top), QPointF(left() + contentWidth(), top));
  painter_.setPen(QColor(80, 86, 94));
  const QFontMetricsF fm(f, &device_);
  const QRectF line(left(), top + mm(1.5), contentWidth(), fm.height());
  const QString page =
      page_count_ > 0
          ? QCoreApplication::translate("kjosim::ui::ReportPainter", "page %1 of %2")
                .arg(page_)
                .arg(page_count_)
          : QCoreApplication::translate("kjosim::ui::ReportPainter", "page %1").arg(page_);
  painter_.drawText(line, Qt::AlignLeft | Qt::AlignVCenter, footer_.note);
  painter_.drawText(line, Qt::AlignRight | Qt::AlignVCenter, page);
  painter_.drawText(line.translated(0, fm.height() * 1.15), Qt::AlignLeft | Qt::AlignVCenter,
                    footer_.fingerprint);
  painter_.restore();
}

void ReportPainter::space(double mm_amount) {
  y_ += mm(mm_amount);
}

void ReportPainter::heading(const QString& text, double keep_with_mm) {
  const QFont f = font(13.0, true);
  const QFontMetricsF fm(f, &device_);
  const double h = fm.height() + mm(3.0);
  ensureSpace(h / mm(1.0) + keep_with_mm);
  if (y_ > mm(kMarginTop_mm) + 1.0) y_ += mm(3.0);
  painter_.setFont(f);
  painter_.setPen(kInk);
  painter_.drawText(QRectF(left(), y_, contentWidth(), fm.height()),
                    Qt::AlignLeft | Qt::AlignVCenter, text);
  y_ += fm.height() + mm(0.8);
  painter_.setPen(QPen(kRule, mm(0.3)));
  painter_.drawLine(QPointF(left(), y_), QPointF(left() + contentWidth(), y_));
  y_ += mm(2.2);
}

void ReportPainter::subheading(const QString& text, double keep_with_mm) {
  const QFont f = font(10.5, true);
  const QFontMetricsF fm(f, &device_);
  ensureSpace(fm.height() / mm(1.0) + 2.0 + keep_with_mm);
  y_ += mm(1.5);
  painter_.setFont(f);
  painter_.setPen(kInk);
  painter_.drawText(QRectF(left(), y_, contentWidth(), fm.height()),
                    Qt::AlignLeft | Qt::AlignVCenter, text);
  y_ += fm.height() + mm(1.2);
}

void ReportPainter::paragraph(const QString& text, double point_size, bool bold,
                              const QColor& color) {
  const QFont f = font(point_size > 0.0 ? point_size : kBodyPoints, bold);
  const QFontMetricsF fm(f, &device_);
  painter_.setFont(f);
  painter_.setPen(color);
  for (const QString& line : wrapLines(text, f, &device_, contentWidth())) {
    ensureSpace(fm.lineSpacing() / mm(1.0));
    painter_.setFont(f);
    painter_.setPen(color);
    painter_.drawText(QPointF(left(), y_ + fm.ascent()), line);
    y_ += fm.lineSpacing();
  }
  y_ += mm(1.2);
}

void ReportPainter::monospace(const QString& text, double point_size) {
  QFont f("DejaVu Sans Mono");
  f.setStyleHint(QFont::Monospace);
  f.setStyleStrategy(QFont::PreferNoShaping);
  f.setPointSizeF(point_size);
  const QFontMetricsF fm(f, &device_);
  QStringList lines = wrapLines(text, f, &device_, contentWidth(), true);
  // A file's final newline is no line: drawn, it took a page of its own (the appendix's page 8).
  while (!lines.isEmpty() && lines.back().isEmpty()) lines.removeLast();
  const int count = static_cast<int>(lines.size());
  const double line_mm = fm.lineSpacing() / mm(1.0);
  int break_before = -1;  // the line a page starts with early, so no page holds only a tail
  for (int i = 0; i < count; ++i) {
    const QString& line = lines[i];
    const int fit = static_cast<int>(remaining_mm() / line_mm);
    if (break_before < 0 && fit < count - i && count - i - fit < kMinTailLines)
      break_before = std::max(i, count - kMinTailLines);
    if (i == break_before) {
      newPage();
    } else {
      ensureSpace(line_mm);
    }
    painter_.setFont(f);
    painter_.setPen(kInk);
    painter_.drawText(QPointF(left(), y_ + fm.ascent()), line);
    y_ += fm.lineSpacing();
  }
  y_ += mm(1.0);
}

void ReportPainter::keyValueTable(const std::vector<std::pair<QString, QString>>& rows) {
  std::vector<QStringList> table_rows;
  for (const auto& [k, v] : rows) table_rows.push_back({k, v});
  table({}, table_rows, {0.45, 0.55}, false);
}

void ReportPainter::table(const QStringList& header, const std::vector<QStringList>& rows,
                          const std::vector<double>& column_fractions, bool right_align_numbers) {
  const int columns = header.isEmpty() ? (rows.empty() ? 0 : static_cast<int>(rows[0].size()))
                                       : static_cast<int>(header.size());
  if (columns == 0) return;
  std::vector<double> widths;
  for (int c = 0; c < columns; ++c) {
    const double frac = c < static_cast<int>(column_fractions.size())
                            ? column_fractions[static_cast<std::size_t>(c)]
                            : 1.0 / columns;
    widths.push_back(frac * contentWidth());
  }
  const QFont body = font(kBodyPoints), bold = font(kBodyPoints, true);
  const double pad = mm(1.2);
  // One row: its cells wrapped in their column; the row is as tall as its tallest cell.
  auto drawRow = [&](const QStringList& cells, bool is_header, bool shaded) {
    const QFont& f = is_header ? bold : body;
    const QFontMetricsF fm(f, &device_);
    std::vector<QStringList> wrapped;
    int lines = 1;
    for (int c = 0; c < columns; ++c) {
      wrapped.push_back(
          wrapLines(cells.value(c), f, &device_, widths[static_cast<std::size_t>(c)] - 2 * pad));
      lines = std::max(lines, static_cast<int>(wrapped.back().size()));
    }
    const double h = lines * fm.lineSpacing() + 2 * pad * 0.6;
    ensureSpace(h / mm(1.0));
    if (is_header || shaded) {
      painter_.fillRect(QRectF(left(), y_, contentWidth(), h),
                        is_header ? kShade : QColor(249, 250, 251));
    }
    painter_.setFont(f);
    painter_.setPen(kInk);
    double x = left();
    for (int c = 0; c < columns; ++c) {
      const double w = widths[static_cast<std::size_t>(c)];
      const bool right = right_align_numbers && c > 0;
      double ly = y_ + pad * 0.6;
      for (const QString& line : wrapped[static_cast<std::size_t>(c)]) {
        const double tx = right ? x + w - pad - fm.horizontalAdvance(line) : x + pad;
        painter_.drawText(QPointF(tx, ly + fm.ascent()), line);
        ly += fm.lineSpacing();
      }
      x += w;
    }
    y_ += h;
    painter_.setPen(QPen(kRule, mm(0.15)));
    painter_.drawLine(QPointF(left(), y_), QPointF(left() + contentWidth(), y_));
  };
  if (!header.isEmpty()) drawRow(header, true, false);
  bool shaded = false;
  for (const QStringList& r : rows) {
    drawRow(r, false, shaded);
    shaded = !shaded;
  }
  y_ += mm(2.0);
}

void ReportPainter::drawWidget(QWidget* widget, double height_mm, double width_mm) {
  const double w_mm = width_mm > 0.0 ? width_mm : contentWidth_mm();
  ensureSpace(height_mm);
  const QSize size(static_cast<int>(std::lround(mm(w_mm))),
                   static_cast<int>(std::lround(mm(height_mm))));
  if (widget->size() != size) widget->resize(size);
  // Vectors: render() paints the widget and its children through this painter (the PDF's
  // paint engine), so lines stay lines and labels stay text.
  painter_.save();
  widget->render(&painter_,
                 QPoint(static_cast<int>(std::lround(left())), static_cast<int>(std::lround(y_))),
                 QRegion(), QWidget::DrawChildren);
  painter_.restore();
  y_ += size.height() + mm(2.0);
}

void ReportPainter::banner(const QString& chip, const QColor& chip_bg, const QColor& chip_fg,
                           const QColor& band_bg, const QString& headline,
                           const QStringList& lines) {
  const QFont chip_font = font(20.0, true), head_font = font(13.0, true), body = font(kBodyPoints);
  const QFontMetricsF fc(chip_font, &device_), fh(head_font, &device_), fb(body, &device_);
  const double pad = mm(3.0);
  // As wide as the widest level's chip, so every banner's text starts at the same place.
  double chip_w = fc.horizontalAdvance(chip);
  for (const VerdictLevel l : {VerdictLevel::Ok, VerdictLevel::Caution, VerdictLevel::NotOk})
    chip_w = std::max(chip_w, fc.horizontalAdvance(verdictChipText(l)));
  chip_w += 2 * pad;
  const double text_x = left() + pad + chip_w + pad;
  const double text_w = left() + contentWidth() - pad - text_x;
  const QStringList head_lines = wrapLines(headline, head_font, &device_, text_w);
  QStringList body_lines;
  for (const QString& l : lines) body_lines << wrapLines(l, body, &device_, text_w);
  const double text_h =
      head_lines.size() * fh.lineSpacing() + mm(1.5) + body_lines.size() * fb.lineSpacing();
  const double chip_h = fc.height() + mm(3.0);
  const double h = std::max(text_h, chip_h) + 2 * pad;
  ensureSpace(h / mm(1.0));
  painter_.save();
  painter_.fillRect(QRectF(left(), y_, contentWidth(), h), band_bg);
  painter_.fillRect(QRectF(left(), y_, mm(2.0), h), chip_bg);
  const QRectF chip_rect(left() + pad, y_ + pad, chip_w, chip_h);
  painter_.setPen(Qt::NoPen);
  painter_.setBrush(chip_bg);
  painter_.drawRoundedRect(chip_rect, mm(1.2), mm(1.2));
  painter_.setPen(chip_fg);
  painter_.setFont(chip_font);
  painter_.drawText(chip_rect, Qt::AlignCenter, chip);
  painter_.setPen(kInk);
  painter_.setFont(head_font);
  double ty = y_ + pad;
  for (const QString& l : head_lines) {
    painter_.drawText(QPointF(text_x, ty + fh.ascent()), l);
    ty += fh.lineSpacing();
  }
  ty += mm(1.5);
  painter_.setFont(body);
  for (const QString& l : body_lines) {
    painter_.drawText(QPointF(text_x, ty + fb.ascent()), l);
    ty += fb.lineSpacing();
  }
  painter_.restore();
  y_ += h + mm(3.0);
}

}  // namespace kjosim::ui
