#include "ui/widgets/chart_legend.h"

#include <QAreaSeries>
#include <QChart>
#include <QFontMetrics>
#include <QLegend>
#include <QLegendMarker>
#include <QResizeEvent>
#include <QScatterSeries>
#include <QTextBoundaryFinder>
#include <QXYSeries>
#include <algorithm>

namespace kjosim::ui {

namespace {
/// A short stroke drawn in text, in the line's dash pattern.
QString swatch(Qt::PenStyle style) {
  switch (style) {
    case Qt::DashLine:
      return QString::fromUtf8("╍╍");
    case Qt::DotLine:
      return QString::fromUtf8("┈┈");
    case Qt::DashDotLine:
    case Qt::DashDotDotLine:
      return QString::fromUtf8("━·");
    default:
      return QString::fromUtf8("━━");
  }
}
/// Escaped, with non-breaking spaces and hyphens, and a word joiner (U+2060) at every other
/// place a line may break: the lines may break only outside it. "pseudo-sign" broke at its
/// hyphen, "−τg/km" after the slash (Qt's rich text ignores white-space:nowrap).
QString unbreakable(const QString& text) {
  QString t = text;
  t.replace(' ', QChar(0x00A0));
  t.replace('-', QChar(0x2011));
  QString joined;
  QTextBoundaryFinder breaks(QTextBoundaryFinder::Line, t);
  qsizetype from = 0;
  for (qsizetype at = breaks.toNextBoundary(); at > 0; at = breaks.toNextBoundary()) {
    joined += t.mid(from, at - from).toHtmlEscaped();
    if (at < t.size()) joined += QChar(0x2060);
    from = at;
  }
  joined.replace(QChar(0x00A0), "&nbsp;");
  return joined;
}

/// Room kept beside the chart's name inside the label's contents, px (none: the name may fill it).
constexpr int kTitleSlack_px = 0;

}  // namespace

ChartLegend::ChartLegend(QChart* chart, QWidget* parent) : QLabel(parent), chart_(chart) {
  setObjectName("chartLegend");
  setWordWrap(true);
  setTextFormat(Qt::RichText);
  setAlignment(Qt::AlignHCenter | Qt::AlignTop);
  setStyleSheet(
      "QLabel#chartLegend { background: white; font-size: 8pt; padding: 2px 4px 0 4px; }");
  chart_->legend()->setVisible(false);
  // The chart's title leads the legend (one block above the plot): on a 700 px screen a title
  // row plus a legend row left too little height for the y tick labels.
  title_ = chart_->title();
  chart_->setTitle(QString());
  refresh();
}

void ChartLegend::refresh() {
  chart_->legend()->setVisible(false);
  // A title set on the chart since (a stale note, the preview's approach) moves up here too:
  // drawn in the chart as well, it took the plot ~25 px at 1024x700 and read twice.
  if (!chart_->title().isEmpty()) {
    title_ = chart_->title();
    chart_->setTitle(QString());
  }
  QStringList entries, html;
  QList<QColor> colors;
  for (QLegendMarker* m : chart_->legend()->markers()) {
    // LiveChart marks its series "inLegend" (a hidden QLegend reports its markers invisible).
    const QVariant in_legend = m->series() ? m->series()->property("inLegend") : QVariant();
    const bool shown = in_legend.isValid() ? in_legend.toBool() : m->isVisible();
    if (!shown || m->label().isEmpty()) continue;
    if (m->series() && !m->series()->isVisible()) continue;
    const auto* xy = qobject_cast<const QXYSeries*>(m->series());
    QPen pen = xy ? xy->pen() : m->pen();
    QString mark = swatch(pen.style());
    if (const auto* dots = qobject_cast<const QScatterSeries*>(m->series())) {
      const bool hollow = dots->color() == QColor(Qt::white);  // e.g. the waypoint handles
      mark = QString::fromUtf8(hollow ? "○" : "●");
      pen.setColor(hollow ? dots->borderColor() : dots->color());
    } else if (const auto* area = qobject_cast<const QAreaSeries*>(m->series())) {
      mark = QString::fromUtf8("■");
      QColor fill = area->brush().color();
      fill.setAlpha(255);
      pen.setColor(fill.lighter(130));
    }
    entries << m->label();
    // No break inside an entry ("pseudo-sign" broke at its hyphen): only between entries.
    html << QString(
                "<span style=\"white-space:nowrap\"><span style=\"color:%1\">%2</span>"
                "&#x2060;%3</span>")
                .arg(pen.color().name(), unbreakable(mark + ' '), unbreakable(m->label()));
    colors << pen.color();
  }
  // The title counts too: a stale note set on an unchanged legend was kept but never shown.
  if (entries == entries_ && html == entry_html_ && title_ == shown_title_) return;
  shown_title_ = title_;
  entries_ = entries;
  colors_ = colors;
  entry_html_ = html;
  render();
}

void ChartLegend::render() {
  // The chart's name stays on one line; a note after it ("  (previous setup — press Start)")
  // may wrap onto the next: unbroken, it was the legend's minimum width and widened a 1024 px
  // window by 40 to 210 px once the setup changed after a run. A name wider than the label
  // (a longer language's) is cut with "…", whole in the tooltip: wrapped, its extra line made
  // every chart row taller than a 700 px window has room for.
  const qsizetype note_at = title_.indexOf("  (");
  const QString name = note_at < 0 ? title_ : title_.left(note_at);
  const QString note = note_at < 0 ? QString() : title_.mid(note_at + 2);
  QFont bold = font();
  bold.setBold(true);
  const int room_px = contentsRect().width() - kTitleSlack_px;
  name_px_ = QFontMetrics(bold).horizontalAdvance(name);
  const QString shown_name =
      room_px > 0 ? QFontMetrics(bold).elidedText(name, Qt::ElideRight, room_px) : name;
  elided_ = shown_name != name;
  // The tooltip leads with the whole name while it is cut (the chart's own help follows).
  QString tip = toolTip();
  if (!tip_prefix_.isEmpty() && tip.startsWith(tip_prefix_)) tip = tip.mid(tip_prefix_.size());
  tip_prefix_ = elided_ ? name + (tip.isEmpty() ? QString() : QStringLiteral("\n\n")) : QString();
  setToolTip(tip_prefix_ + tip);
  const QString title =
      title_.isEmpty()
          ? QString()
          : "<b><span style=\"white-space:nowrap\">" + unbreakable(shown_name) + "</span>" +
                (note.isEmpty() ? QString() : " " + note.toHtmlEscaped()) + "</b>&nbsp; &nbsp;";
  setText(title + entry_html_.join(" &nbsp; "));
}

QSize ChartLegend::minimumSizeHint() const {
  const QSize hint = QLabel::minimumSizeHint();
  // As narrow as the widest entry and a few letters of the name allow: the name is cut to the
  // width it gets (render), so its length never widens the window.
  const int margins_px = width() - contentsRect().width();  // the style sheet's padding
  const int least_px = std::max(widestEntry_px(), fontMetrics().horizontalAdvance("Wwww…")) +
                       kTitleSlack_px + std::max(0, margins_px);
  const int w = std::min(hint.width(), least_px);
  if (width() <= 0) return {w, hint.height()};
  return {w, std::max(hint.height(), heightForWidth(width()))};
}

void ChartLegend::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  // The name cut to the new width, when it is cut or would be (else the text stays as set).
  if (event->oldSize().width() != width() &&
      (elided_ || name_px_ > contentsRect().width() - kTitleSlack_px))
    render();
  // A new width may wrap onto another number of lines: the layout asks the minimum again.
  const int wrapped = heightForWidth(width());
  if (wrapped != wrapped_height_px_) {
    wrapped_height_px_ = wrapped;
    updateGeometry();
  }
}

int ChartLegend::widestEntry_px() const {
  const QFontMetrics fm(font());
  int widest = 0;
  for (const QString& e : entries_)
    widest = std::max(widest, fm.horizontalAdvance(QString::fromUtf8("━━ ") + e));
  return widest;
}

}  // namespace kjosim::ui
