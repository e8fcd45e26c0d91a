#include "ui/tune/tune_tables.h"

#include <QCoreApplication>
#include <QEvent>
#include <QHeaderView>
#include <QResizeEvent>
#include <QStringList>
#include <QTableWidget>
#include <QTimer>
#include <cmath>

#include "ui/run/compare.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/tune/tune_text.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/qt_text.h"

namespace kjosim::ui {

namespace {

QString number(double v) {
  return localNumber(v, 'g', 4);
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignLeft) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  item->setTextAlignment(align | Qt::AlignVCenter);
  item->setToolTip(text);
  return item;
}

void setHeader(QTableWidget* t, const QStringList& columns) {
  t->clear();
  t->setColumnCount(static_cast<int>(columns.size()));
  t->setHorizontalHeaderLabels(columns);
}

void finish(QTableWidget* t) {
  t->resizeColumnsToContents();
  // The first column (the words) takes what the numbers leave and wraps.
  t->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int c = 1; c < t->columnCount(); ++c)
    t->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  t->resizeRowsToContents();
  fitTuneTable(t, t->rowCount());
}

/// Rows follow the width the layout gives the table: the wrapped words get their lines (rows
/// sized before the table had its width were one line high and elided the check names).
class FitRowsOnResize : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    auto* t = static_cast<QTableWidget*>(watched);
    const auto* resize =
        event->type() == QEvent::Resize ? static_cast<QResizeEvent*>(event) : nullptr;
    // After the table has handled it (its header stretches then), and only for a new width:
    // the height this sets comes back as a resize of the same width.
    if (resize && resize->size().width() != resize->oldSize().width()) {
      QTimer::singleShot(0, t, [t] {
        t->resizeRowsToContents();
        fitTuneTable(t, t->rowCount());
      });
    }
    return false;
  }
};

QString verdictWord(VerdictLevel level) {
  static const char* words[] = {QT_TRANSLATE_NOOP("TuneTables", "OK"),
                                QT_TRANSLATE_NOOP("TuneTables", "caution"),
                                QT_TRANSLATE_NOOP("TuneTables", "not OK")};
  return QCoreApplication::translate("TuneTables", words[static_cast<int>(level)]);
}

}  // namespace

QTableWidget* makeTuneTable(QWidget* parent, const QString& object_name) {
  auto* t = new QTableWidget(parent);
  t->setObjectName(object_name);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionMode(QAbstractItemView::NoSelection);
  t->setFocusPolicy(Qt::NoFocus);
  t->verticalHeader()->hide();
  t->setWordWrap(true);
  t->setTextElideMode(Qt::ElideNone);
  t->installEventFilter(new FitRowsOnResize(t));
  t->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  t->setSizeAdjustPolicy(QAbstractScrollArea::AdjustIgnored);
  fitTuneTable(t, 0);
  return t;
}

void fitTuneTable(QTableWidget* t, int rows) {
  int h = t->horizontalHeader()->isVisible() || t->columnCount() > 0
              ? t->horizontalHeader()->sizeHint().height()
              : 0;
  for (int r = 0; r < rows && r < t->rowCount(); ++r) h += t->rowHeight(r);
  t->setFixedHeight(h + 2 * t->frameWidth() + 2);
  t->setVisible(rows > 0);
}

QString constraintValueText(double value, const std::string& unit) {
  if (unit == "level") {
    const int level = static_cast<int>(std::lround(value));
    if (level >= 0 && level <= 2) return verdictWord(static_cast<VerdictLevel>(level));
  }
  if (unit == "deg") return number(value) + QString::fromUtf8("°");
  if (unit == "runs")
    return QCoreApplication::translate("TuneTables", "%1 runs").arg(number(value));
  const QString u = prettyUnit(unit);
  return u.isEmpty() ? number(value) : number(value) + " " + u;
}

void fillGainsTable(QTableWidget* t, const ControllerParams& before, const TuneResult& r) {
  setHeader(t, {QCoreApplication::translate("TuneTables", "Parameter"),
                QCoreApplication::translate("TuneTables", "before"),
                QCoreApplication::translate("TuneTables", "tuned")});
  std::vector<std::pair<QString, std::pair<QString, QString>>> rows;
  for (const TuneParameter& p : r.box) {
    double b = 0.0, a = 0.0;
    std::string unit;
    if (!controllerNumber(before, p.key, &b, &unit) || !controllerNumber(r.after, p.key, &a))
      continue;
    const QString u = prettyUnit(unit);
    auto text = [&](double v) { return u.isEmpty() ? number(v) : number(v) + " " + u; };
    rows.push_back({fieldLabel(qs(p.key)), {text(b), text(a)}});
  }
  if (before.switching != r.after.switching || before.phi != r.after.phi) {
    rows.push_back({QCoreApplication::translate("TuneTables", "Switching function"),
                    {controllerLabel(before), controllerLabel(r.after)}});
  }
  t->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const auto& [name, values] = rows[static_cast<std::size_t>(i)];
    t->setItem(i, 0, cell(name));
    t->setItem(i, 1, cell(values.first, Qt::AlignRight));
    t->setItem(i, 2, cell(values.second, Qt::AlignRight));
  }
  finish(t);
}

void fillFiguresTable(QTableWidget* t, const Scenario& base, const TuneOptions& options,
                      const TuneResult& r) {
  setHeader(t, {QCoreApplication::translate("TuneTables", "Nominal run"),
                QCoreApplication::translate("TuneTables", "before"),
                QCoreApplication::translate("TuneTables", "tuned")});
  const double startup_s = base.profile.clinical.startup_s;
  const double rms_after_s = options.rms_after_s >= 0.0 ? options.rms_after_s : startup_s;
  const TuneRunFigures& b = r.before_figures;
  const TuneRunFigures& a = r.after_figures;
  struct Row {
    QString name;
    QString before, after;
  };
  auto both = [](const TuneRunFigures& f, const QString& text) {
    if (!f.ran) return QString::fromUtf8("\u2014");
    return f.aborted ? QCoreApplication::translate("TuneTables", "aborted") : text;
  };
  const QString deg = QString::fromUtf8("°");
  std::vector<Row> rows = {
      {QCoreApplication::translate("TuneTables", "RMS error after %1 s").arg(number(rms_after_s)),
       both(b, number(b.rms_error_deg) + deg), both(a, number(a.rms_error_deg) + deg)},
      {QCoreApplication::translate("TuneTables", "Max error after %1 s").arg(number(startup_s)),
       both(b, number(b.max_error_deg) + deg), both(a, number(a.max_error_deg) + deg)},
      {QCoreApplication::translate("TuneTables", "Peak current after %1 s")
           .arg(number(options.current_after_s)),
       both(b, number(b.peak_current_A) + " A"), both(a, number(a.peak_current_A) + " A")},
      {QCoreApplication::translate("TuneTables", "Chattering (change of current)"),
       both(b, number(b.chattering_A_per_s) + " A/s"),
       both(a, number(a.chattering_A_per_s) + " A/s")},
      {QCoreApplication::translate("TuneTables", "Run verdict"), both(b, verdictWord(b.verdict)),
       both(a, verdictWord(a.verdict))},
  };
  t->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    const Row& row = rows[static_cast<std::size_t>(i)];
    t->setItem(i, 0, cell(row.name));
    t->setItem(i, 1, cell(row.before, Qt::AlignRight));
    t->setItem(i, 2, cell(row.after, Qt::AlignRight));
  }
  if (!b.verdict_summary.empty())
    t->item(4, 1)->setToolTip(prettyMessage(tuneText(b.verdict_summary)));
  if (!a.verdict_summary.empty())
    t->item(4, 2)->setToolTip(prettyMessage(tuneText(a.verdict_summary)));
  finish(t);
}

void fillConstraintTable(QTableWidget* t, const TuneResult& r) {
  setHeader(t, {QCoreApplication::translate("TuneTables", "Check"),
                QCoreApplication::translate("TuneTables", "value"),
                QCoreApplication::translate("TuneTables", "limit"),
                QCoreApplication::translate("TuneTables", "margin"),
                QCoreApplication::translate("TuneTables", "ok")});
  t->horizontalHeaderItem(3)->setToolTip(QCoreApplication::translate(
      "TuneTables",
      "Headroom: (limit − value) / limit, as a share of the limit; negative when broken"));
  t->setRowCount(static_cast<int>(r.constraints.size()));
  for (int i = 0; i < static_cast<int>(r.constraints.size()); ++i) {
    const TuneConstraint& c = r.constraints[static_cast<std::size_t>(i)];
    t->setItem(i, 0, cell(prettyMessage(tuneText(c.name))));
    t->setItem(i, 1, cell(constraintValueText(c.value, c.unit), Qt::AlignRight));
    t->setItem(i, 2, cell(constraintValueText(c.limit, c.unit), Qt::AlignRight));
    // A limit of 0 (no aborted run, verdict OK) has no headroom to speak of.
    const double pct = c.limit != 0.0 ? 100.0 * c.margin : NAN;
    t->setItem(i, 3,
               cell(std::isfinite(pct) ? QString("%1%2 %")
                                             .arg(pct >= 0 ? "+" : QString::fromUtf8("\u2212"))
                                             .arg(localNumber(std::fabs(pct), 'f', 0))
                                       : QString::fromUtf8("\u2014"),
                    Qt::AlignRight));
    auto* ok =
        cell(c.ok ? QString::fromUtf8("\u2714") : QString::fromUtf8("\u2716"), Qt::AlignCenter);
    ok->setForeground(c.ok ? QColor(0, 120, 90) : QColor(180, 60, 0));
    ok->setToolTip(c.ok ? QCoreApplication::translate("TuneTables", "holds")
                        : QCoreApplication::translate("TuneTables", "broken"));
    t->setItem(i, 4, ok);
  }
  finish(t);
}

QString idleResultStyle() {
  return "QFrame#tuneResult { background: #F4F6F8; border: 1px solid #C9CFD6;"
         " border-left: 6px solid #C9CFD6; border-radius: 4px; }"
         " QLabel { color: #3A4148; background: transparent; border: none; }"
         " QLabel#verdictChip { background: #E4E7EB; color: #3A4148; border-radius: 4px;"
         " padding: 2px 6px; }";
}

}  // namespace kjosim::ui
