// The page layout of the clinic report (report.h): an A4 portrait page cursor over a QPainter on a
// QPdfWriter. Every drawing call places its block at the cursor, below the previous one, and
// starts a new page first when the block would not fit above the footer band, so a section never
// draws over the footer or off the page. Text is drawn as text (searchable: pdftotext finds it),
// widgets and charts as vectors (QWidget::render onto the PDF painter, never a pixmap).
//
// Lengths are in millimetres of paper (mm()); fonts in points. The painter's device units are
// the writer's dots (resolution() dpi), the same as the screen's logical dpi, so a widget rendered
// at its own pixel size lays its text out as on screen (drawWidget()).
//
// A report is laid out twice (report.cpp): once to count the pages, once for real with the
// footer's "page n of m". A section (ReportSection::draw) must therefore draw the same thing each
// time it is called: no clocks, no randomness.
//
// UI thread only (widgets are rendered).
#pragma once

#include <QCoreApplication>
#include <QFont>
#include <QPainter>
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

class QPagedPaintDevice;
class QWidget;

namespace kjosim::ui {

/// What the footer of each page says (besides "page n of m").
struct ReportFooter {
  QString note = QCoreApplication::translate("kjosim::ui::ReportPainter",
                                             "Simulation \u2014 not a clinical guarantee");
  QString fingerprint;  // e.g. "session SHA-256 3f2a…9b1c"
};

class ReportPainter {
 public:
  /// Paper (A4 portrait) and margins, mm.
  static constexpr double kPageWidth_mm = 210.0, kPageHeight_mm = 297.0;
  static constexpr double kMarginLeft_mm = 18.0, kMarginRight_mm = 18.0;
  static constexpr double kMarginTop_mm = 16.0, kMarginBottom_mm = 20.0;  // the footer sits here

  /// Draws on `device` (a QPdfWriter: newPage() is called on it) through `painter`, which must
  /// be active on it. page_count: the total for "page n of m" (0 while counting: "page n").
  ReportPainter(QPagedPaintDevice& device, QPainter& painter, ReportFooter footer, int page_count);
  /// Draws the footer of the last page. Call once, before ending the painter.
  void finish();

  // --- drawing at the cursor -----------------------------------------------------------------
  /// A section heading (bold, larger); kept together with the next `keep_with_mm` of content.
  void heading(const QString& text, double keep_with_mm = 30.0);
  /// A smaller heading inside a section.
  void subheading(const QString& text, double keep_with_mm = 20.0);
  /// Wrapped text over the content width. point_size 0: the body size.
  void paragraph(const QString& text, double point_size = 0.0, bool bold = false,
                 const QColor& color = QColor(26, 26, 26));
  /// Two columns: label, value (with its unit); the rows split across pages where needed.
  void keyValueTable(const std::vector<std::pair<QString, QString>>& rows);
  /// A table with a bold header row; column widths as fractions of the content width (empty:
  /// equal). Columns after the first are right-aligned when right_align_numbers.
  void table(const QStringList& header, const std::vector<QStringList>& rows,
             const std::vector<double>& column_fractions = {}, bool right_align_numbers = true);
  /// Renders `widget` (a chart, a preview) as vectors at width_mm x height_mm (0: the content
  /// width), at the cursor. The widget is resized to that size in device pixels first (so its
  /// text keeps its on-screen point size) and must be laid out already (shown, offscreen).
  void drawWidget(QWidget* widget, double height_mm, double width_mm = 0.0);
  /// A filled, coloured band with a chip word and text beside it (the verdict block).
  void banner(const QString& chip, const QColor& chip_bg, const QColor& chip_fg,
              const QColor& band_bg, const QString& headline, const QStringList& lines);
  /// Monospaced small text, wrapped at the content width (the session appendix). Split across
  /// pages, the next page gets at least kMinTailLines of it; trailing empty lines are left out.
  void monospace(const QString& text, double point_size = 6.5);
  static constexpr int kMinTailLines = 6;
  /// Vertical space.
  void space(double mm_amount);

  // --- page control --------------------------------------------------------------------------
  /// Starts a new page unless `height_mm` still fits below the cursor.
  void ensureSpace(double height_mm);
  void newPage();
  /// Pages begun so far (1 after construction).
  int pageNumber() const { return page_; }

  // --- for sections that draw themselves -----------------------------------------------------
  /// The painter (device units) and the geometry of the content area, for custom drawing:
  /// reserve the height with ensureSpace(), draw at (left(), y()), then advance(height).
  QPainter& painter() { return painter_; }
  double mm(double millimetres) const;  // millimetres -> device units
  double left() const;                  // device units
  double y() const { return y_; }       // device units, the cursor
  double contentWidth() const;          // device units
  double contentWidth_mm() const { return kPageWidth_mm - kMarginLeft_mm - kMarginRight_mm; }
  /// Space left above the footer, mm.
  double remaining_mm() const;
  void advance(double device_units) { y_ += device_units; }
  QFont font(double point_size, bool bold = false) const;
  static constexpr double kBodyPoints = 9.5;

 private:
  void drawFooter();
  double bottom() const;  // device units: the lowest y content may reach
  QPagedPaintDevice& device_;
  QPainter& painter_;
  ReportFooter footer_;
  int page_count_ = 0;
  int page_ = 1;
  double y_ = 0.0;
};

/// A titled part of the report drawn by someone else (the rehearsal and tuning sections):
/// draw() is called twice per report (counting pass, then the real one) and must draw the same
/// both times. The title is drawn by the report as a heading before draw() is called.
struct ReportSection {
  QString title;
  std::function<void(ReportPainter&)> draw;
};

}  // namespace kjosim::ui
