#include "ui/run/charts_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedLayout>
#include <QTabBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "engine/control/control_law.h"
#include "ui/run/change_marks.h"
#include "ui/run/overlay_look.h"

namespace kjosim::ui {

namespace {

QString fmt(double v, int decimals) {
  return QLocale().toString(v, 'f', decimals);  // the language's decimal mark, no groups
}

/// "12.3°", "0.123 rad/s": a channel's value with its unit, as the readout prints it.
QString withUnit(const SignalSpec& ch, float value) {
  const QString unit = QString::fromUtf8(ch.display_unit);
  const QString v = fmt(value, ch.decimals);
  if (unit.isEmpty()) return v;
  return unit == QString::fromUtf8("°") ? v + unit : v + " " + unit;
}

QString readoutHint() {
  return ChartsPanel::tr(
      "Hover: read values · drag: zoom · right-drag: pan · wheel: zoom · double-click: whole run");
}

// What the readout prints of each comparison run, after its label.
constexpr Signal kComparedReadout[] = {Signal::Error, Signal::Current};

}  // namespace

QString overlayLineWords(const QString& label) {
  return overlayLook(label).words;
}

ChartsPanel::ChartsPanel(QWidget* parent) : ChartsPanel(defaultCharts(), parent) {}

ChartsPanel::ChartsPanel(std::vector<ChartSpec> charts, QWidget* parent) : QWidget(parent) {
  build(charts);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  layout->addWidget(grid_widget_, 1);

  auto* bar = new QHBoxLayout();
  bar->setSpacing(8);
  readout_ = new QLabel(this);
  readout_->setObjectName("readout");
  readout_->setText(readoutHint());
  // Its own row of two fixed lines, wrapping: at 1024 px one line beside the buttons cut the
  // values; fixed, so a longer readout never moves the charts under the pointer.
  readout_->setWordWrap(true);
  readout_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  readout_->ensurePolished();
  readout_->setFixedHeight(2 * readout_->fontMetrics().lineSpacing() + 2);
  layout->addWidget(readout_);
  startup_box_ = new QCheckBox(tr("Error scale after start-up"), this);
  startup_box_->setChecked(true);
  // Whole when the bar has room, else down to half rather than widen the window in German.
  startup_box_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  startup_box_->setMinimumWidth(startup_box_->sizeHint().width() / 2);
  startup_box_->setToolTip(
      tr("The tracking-error chart fits its scale to the run after the start-up transient\n"
         "(the device's approach when the run starts with one; else until the measured reaching\n"
         "time, else the Ts bound, else 2 s), so a large initial\n"
         "error does not hide the steady tracking. The start is still drawn (clipped).\n"
         "Untick to fit the whole run."));
  bar->addWidget(startup_box_);
  bar->addStretch(1);
  auto* window_label = new QLabel(tr("Window"), this);
  window_box_ = new QDoubleSpinBox(this);
  window_box_->setRange(1.0, 120.0);
  window_box_->setDecimals(0);
  window_box_->setSuffix(" s");
  window_box_->setValue(10.0);
  window_box_->setToolTip(tr("Length of the scrolling window while the run is live"));
  window_label->setBuddy(window_box_);
  follow_button_ = new QPushButton(tr("Follow live"), this);
  follow_button_->setToolTip(tr("Scroll with the run, showing the last window seconds"));
  whole_button_ = new QPushButton(tr("Whole run"), this);
  whole_button_->setToolTip(
      tr("Show the whole run (double-click a chart does the same when paused)"));
  bar->addWidget(window_label);
  bar->addWidget(window_box_);
  bar->addWidget(follow_button_);
  bar->addWidget(whole_button_);
  layout->addLayout(bar);

  connect(window_box_, &QDoubleSpinBox::valueChanged, this, [this](double w) {
    dirty_ = true;
    emit windowChanged(w);
  });
  connect(startup_box_, &QCheckBox::toggled, this, [this] {
    dirty_ = true;
    redraw(false);
  });
  connect(follow_button_, &QPushButton::clicked, this, [this] { setView(View::Follow); });
  connect(whole_button_, &QPushButton::clicked, this, [this] { setView(View::Whole); });
  for (const Built& b : charts_) {
    LiveChart* chart = b.chart;
    connect(chart, &LiveChart::zoomRequested, this, &ChartsPanel::setManualRange);
    connect(chart, &LiveChart::resetViewRequested, this, [this] { setView(View::Whole); });
    connect(chart, &LiveChart::hovered, this, [this](double t_s) { hoverAt(t_s); });
    connect(chart, &LiveChart::hoverLeft, this, [this] { hoverAt(std::nullopt); });
    const ChartId id = b.spec.id;
    connect(chart, &LiveChart::exportRequested, this,
            [this, id] { emit exportChartRequested(id); });
  }
}

void ChartsPanel::buildChart(Built& b) {
  const ChartSpec& spec = b.spec;
  LiveChart* chart = new LiveChart(spec.title, spec.y.title, this);
  b.chart = chart;
  b.markers = std::make_unique<ChartEventMarkers>(chart);
  // Legend order: reference lines, the main run's lines, markers, comparison runs.
  for (const ReferenceLineSpec& l : spec.lines) {
    const double y = l.value == ReferenceLineSpec::Value::Constant ? l.constant : 0.0;
    b.reference_lines.push_back(chart->addHorizontalLine(y, l.name, l.color, l.in_legend));
  }
  std::vector<const TraceSpec*> compared;
  for (const TraceSpec& t : spec.traces) {
    const SignalSpec& ch = signalSpec(t.channel);
    const QString name = t.name.isEmpty() ? signalLabel(t.channel) : t.name;
    const int id = chart->addTrace(name, t.color, t.style, t.width_px);
    b.main_lines.push_back(
        {id, t.channel, ch.regressor_column, t.color, t.percent_of_current_limit});
    if (t.compared) compared.push_back(&t);
  }
  if (compared.size() == 1) {
    for (const Line& l : b.main_lines) {
      if (l.channel == compared.front()->channel) b.renamed_trace = l.trace;
    }
  }
  addSetupTrace(b);
  if (spec.reaching_markers) {
    b.ts_marker = chart->addVerticalMarker(tr("Ts bound"), palette::kBlack, Qt::DashDotLine);
    b.reach_marker = chart->addVerticalMarker(tr("reached"), palette::kGreen, Qt::SolidLine);
  }
  // Comparison lines exist from the start (hidden) so a comparison never rebuilds a chart.
  b.overlay_lines.resize(kMaxOverlays);
  for (auto& lines : b.overlay_lines) {
    for (const TraceSpec* t : compared) {
      const int regressor_column = signalSpec(t->channel).regressor_column;
      // One compared line: the comparison's own colour, as thick as the main run's, named (in
      // the chart that names comparisons: four copies of a name took the charts' height on a
      // small screen). Several: the traces' colours, thinner, unnamed.
      const int id = compared.size() == 1
                         ? chart->addTrace("", palette::kVermillion, Qt::DashLine, 2.0,
                                           spec.names_comparisons, 0)
                         : chart->addTrace("", t->color, Qt::DashLine, 1.5, false, 0);
      lines.push_back({id, t->channel, regressor_column, t->color, t->percent_of_current_limit});
      chart->setTraceVisible(id, false);
    }
  }
  switch (spec.y.fit) {
    case YFit::Fixed:
      if (spec.y.tick_interval > 0.0) chart->setFixedYTicks(0.0, spec.y.tick_interval);
      chart->setYRange(spec.y.fixed_lo, spec.y.fixed_hi);
      break;
    case YFit::Symmetric:
    case YFit::Free:
    case YFit::CurrentLimit:
      break;  // set by redraw() and setCurrentLimit_A()
  }
  // The chart under its title and legend, wrapping (Qt's one-row legend elided names).
  b.frame = new QWidget(this);
  b.frame->setObjectName("chartFrame");
  b.frame->setAutoFillBackground(true);
  b.frame->setStyleSheet("QWidget#chartFrame { background: white; }");
  auto* v = new QVBoxLayout(b.frame);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(0);
  chart->setParent(b.frame);
  b.legend = new ChartLegend(chart->chart(), b.frame);
  if (!spec.legend_tooltip.isEmpty()) b.legend->setToolTip(spec.legend_tooltip);
  v->addWidget(b.legend);
  v->addWidget(chart, 1);
}

void ChartsPanel::build(const std::vector<ChartSpec>& charts) {
  charts_.reserve(charts.size());
  for (const ChartSpec& spec : charts) {
    charts_.emplace_back(spec);
    buildChart(charts_.back());
  }
  grid_widget_ = new QWidget(this);
  grid_ = new QGridLayout(grid_widget_);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setSpacing(4);
  layoutGrid();
  applyCurrentLimit();
  setRegressorSize(4);
}

std::size_t ChartsPanel::indexOf(ChartId id) const {
  for (std::size_t i = 0; i < charts_.size(); ++i) {
    if (charts_[i].spec.id == id) return i;
  }
  Q_ASSERT_X(false, "ChartsPanel", "no chart with this id");
  return 0;
}

bool ChartsPanel::hasChart(ChartId id) const {
  return std::any_of(charts_.begin(), charts_.end(),
                     [id](const Built& b) { return b.spec.id == id; });
}

bool ChartsPanel::lineVisible(const Line& line) const {
  return line.regressor_column < 0 ||
         static_cast<std::size_t>(line.regressor_column) < regressor_size_;
}

void ChartsPanel::setMainHistory(const RunHistory* history, const QString& label) {
  main_ = history;
  main_label_ = label;
  dirty_ = true;
  readout_->setText(readoutHint());  // the values read were of the run before
  readout_->setToolTip({});
}

void ChartsPanel::setOverlays(const QList<Overlay>& overlays) {
  overlays_ = overlays.mid(0, kMaxOverlays);
  for (Built& b : charts_) {
    for (int o = 0; o < kMaxOverlays; ++o) {
      const bool used = o < overlays_.size();
      const OverlayLook look = used ? overlayLook(overlays_[o].label) : OverlayLook{};
      const std::vector<Line>& lines = b.overlay_lines[static_cast<std::size_t>(o)];
      const bool own_colour = lines.size() == 1;
      for (const Line& l : lines) {
        if (used) b.chart->setTracePen(l.trace, own_colour ? look.color : l.color, look.style);
        b.chart->setTraceVisible(l.trace, used && lineVisible(l));
        if (used && own_colour)
          b.chart->setTraceName(l.trace, overlayDisplayName(overlays_[o].label));
        if (!used) b.chart->setTracePoints(l.trace, {});
      }
    }
    // The main run needs a name in the legend as soon as it is compared with something.
    if (b.renamed_trace >= 0) {
      QString own;  // the table's name of the line
      for (const TraceSpec& t : b.spec.traces) {
        if (t.compared) own = t.name.isEmpty() ? signalLabel(t.channel) : t.name;
      }
      b.chart->setTraceName(b.renamed_trace, overlays_.isEmpty() ? own : main_label_);
    }
  }
  refreshLegends();
  dirty_ = true;
}

void ChartsPanel::setRegressorSize(std::size_t columns) {
  regressor_size_ = std::clamp<std::size_t>(columns, 4, 5);
  for (Built& b : charts_) {
    if (!b.spec.y.title_extended.isEmpty()) {
      b.chart->yAxis()->setTitleText(regressor_size_ == 5 ? b.spec.y.title_extended
                                                          : b.spec.y.title);
    }
    for (const Line& l : b.main_lines) {
      if (l.regressor_column >= 0) b.chart->setTraceVisible(l.trace, lineVisible(l));
    }
    for (int o = 0; o < kMaxOverlays; ++o) {
      for (const Line& l : b.overlay_lines[static_cast<std::size_t>(o)]) {
        if (l.regressor_column >= 0)
          b.chart->setTraceVisible(l.trace, lineVisible(l) && o < overlays_.size());
      }
    }
  }
  refreshLegends();
  dirty_ = true;
}

void ChartsPanel::setCurrentLimit_A(double i_max_A) {
  i_max_A_ = i_max_A;
  applyCurrentLimit();
  refreshLegends();
  dirty_ = true;
}

void ChartsPanel::applyCurrentLimit() {
  using Value = ReferenceLineSpec::Value;
  const QString limit = QString::fromStdString(formatNumber(i_max_A_));
  for (Built& b : charts_) {
    for (std::size_t k = 0; k < b.spec.lines.size(); ++k) {
      const ReferenceLineSpec& l = b.spec.lines[k];
      if (l.value == Value::Constant) continue;
      b.chart->setHorizontalLine(b.reference_lines[k],
                                 l.value == Value::PlusCurrentLimit ? i_max_A_ : -i_max_A_);
      if (l.name.contains("%1")) b.reference_lines[k]->setName(l.name.arg(limit));
    }
    if (b.spec.y.fit == YFit::CurrentLimit) {
      const double top = std::ceil(i_max_A_ * 1.15);
      b.chart->setYRange(-top, top);
    }
  }
}

double ChartsPanel::startupEnd_s() const {
  if (approach_end_s_) return *approach_end_s_;  // the verdict's start-up too (model.md §9.2)
  if (reached_s_) return *reached_s_;
  if (ts_bound_s_ && *ts_bound_s_ > 0.0) return *ts_bound_s_;
  return 2.0;
}

void ChartsPanel::setApproach(std::optional<double> end_s) {
  if (end_s == approach_end_s_) return;
  approach_end_s_ = end_s;
  for (Built& b : charts_) {
    b.chart->setBand(end_s ? std::optional<std::pair<double, double>>({0.0, *end_s}) : std::nullopt,
                     tr("approach"));
  }
  dirty_ = true;
}

bool ChartsPanel::errorScaleAfterStartup() const {
  return startup_box_->isChecked();
}

void ChartsPanel::setErrorScaleAfterStartup(bool on) {
  startup_box_->setChecked(on);
}

void ChartsPanel::setSurfaceMarkers(std::optional<double> ts_bound_s,
                                    std::optional<double> reached_s) {
  if (ts_bound_s != ts_bound_s_ || reached_s != reached_s_) dirty_ = true;
  ts_bound_s_ = ts_bound_s;
  reached_s_ = reached_s;
  for (Built& b : charts_) {
    if (!b.spec.reaching_markers) continue;
    b.chart->setVerticalMarker(
        b.ts_marker, ts_bound_s,
        ts_bound_s ? tr("Ts bound %1 s").arg(fmt(*ts_bound_s, 2)) : tr("Ts bound"));
    b.chart->setVerticalMarker(
        b.reach_marker, reached_s,
        reached_s ? tr("reached %1 s").arg(fmt(*reached_s, 2)) : tr("reached"));
    b.legend->refresh();
  }
}

void ChartsPanel::refreshLegends() {
  for (const Built& b : charts_) {
    if (b.legend) b.legend->refresh();
  }
}
void ChartsPanel::setRunEvents(const std::vector<ControllerChange>& changes,
                               std::optional<double> stop_s, const std::vector<PushSpan>& pushes) {
  const QList<ChartEvent> events = runEventMarks(changes, stop_s, pushes);
  if (stop_s != stop_s_) {
    stop_s_ = stop_s;
    dirty_ = true;
  }
  for (Built& b : charts_) b.markers->setEvents(events);
}

void ChartsPanel::setView(View view) {
  dirty_ = true;
  if (view_ == view) return;
  view_ = view;
  emit viewChanged(view);
}

void ChartsPanel::setWindow_s(double window_s) {
  window_box_->setValue(window_s);
}
double ChartsPanel::window_s() const {
  return window_box_->value();
}

void ChartsPanel::setManualRange(double t0_s, double t1_s) {
  if (!(t1_s - t0_s > 1e-4)) return;
  manual_t0_s_ = t0_s;
  manual_t1_s_ = t1_s;
  if (view_ != View::Manual) {
    view_ = View::Manual;
    emit viewChanged(view_);
  }
  dirty_ = true;
  redraw(false);
}

double ChartsPanel::dataEnd_s() const {
  double end = main_ && !main_->empty() ? main_->endTime_s() : 0.0;
  if (!next_reference_.isEmpty()) end = std::max(end, next_reference_.back().x());
  for (const Overlay& o : overlays_) {
    if (o.history && !o.history->empty()) end = std::max(end, o.history->endTime_s());
  }
  return end;
}

std::pair<double, double> ChartsPanel::xRange() const {
  const double window = window_box_->value();
  // After an emergency stop the automatic views run a little past it (4 % of the span, at least
  // 50 ms): the drop to 0 A and the STOP line sit inside the plot.
  auto past_stop = [&](double end, double span) {
    return stop_s_ ? std::max(end, *stop_s_ + std::max(0.04 * span, 0.05)) : end;
  };
  switch (view_) {
    case View::Manual:
      return {manual_t0_s_, manual_t1_s_};
    case View::Whole: {
      const double end = dataEnd_s();
      return {0.0, end > 1e-3 ? past_stop(end, end) : window};
    }
    case View::Follow:
      break;
  }
  // Before a run: the whole next run's θd.
  if ((!main_ || main_->empty()) && !next_reference_.isEmpty())
    return {0.0, std::max(1.0, next_reference_.back().x())};
  const double end = past_stop(main_ && !main_->empty() ? main_->endTime_s() : 0.0, window);
  if (end <= window) return {0.0, window};
  return {end - window, end};
}

bool ChartsPanel::redraw(bool new_rows) {
  if (!dirty_ && !new_rows) return false;
  dirty_ = false;
  if (!main_ || main_->empty()) readout_->setText(readoutHint());  // a reset run's values went
  // Not a structured binding: the lambda below captures x1, which C++17 does not allow for a
  // binding (GCC accepts it as an extension, clang refuses it).
  const std::pair<double, double> x_range = xRange();
  const double x0 = x_range.first;
  const double x1 = x_range.second;
  // About two points (min, max) per two pixel columns of the widest chart: the envelope of a
  // chattering current survives, and a frame stays a few milliseconds.
  int columns = 25;
  for (const Built& b : charts_) columns = std::max(columns, b.chart->plotColumns() / 2);
  unsigned mask = 0;
  for (const Built& b : charts_) {
    for (const Line& l : b.main_lines) {
      if (lineVisible(l)) mask |= channelBit(l.channel);
    }
  }
  // One pass over the rows for all channels of a run.
  auto main_points = main_ ? main_->decimateChannels(mask, x0, x1, columns)
                           : std::array<QList<QPointF>, kChannelCount>{};
  std::vector<std::array<QList<QPointF>, kChannelCount>> overlay_points;
  for (const Overlay& o : overlays_) {
    overlay_points.push_back(o.history ? o.history->decimateChannels(mask, x0, x1, columns)
                                       : std::array<QList<QPointF>, kChannelCount>{});
  }
  for (Built& b : charts_) {
    LiveChart* chart = b.chart;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    // The error chart's scale may leave out the start-up transient (still drawn, clipped),
    // unless the view holds nothing else.
    const double fit_from =
        b.spec.y.fit_after_startup && startup_box_->isChecked() && startupEnd_s() < x1
            ? std::max(x0, startupEnd_s())
            : x0;
    auto feed = [&](std::array<QList<QPointF>, kChannelCount>& points, const Line& line,
                    bool visible) {
      if (!visible) {
        if (chart->tracePointCount(line.trace) > 0) chart->setTracePoints(line.trace, {});
        return;
      }
      QList<QPointF> pts = points[static_cast<std::size_t>(channelIndex(line.channel))];
      if (line.percent) {
        const double per_A = i_max_A_ > 0.0 ? 100.0 / i_max_A_ : 0.0;
        for (QPointF& p : pts) p.setY(std::abs(p.y()) * per_A);  // a copy: the A chart shares them
      }
      for (const QPointF& p : pts) {
        if (p.x() >= fit_from && p.x() <= x1) {
          lo = std::min(lo, p.y());
          hi = std::max(hi, p.y());
        }
      }
      chart->setTracePoints(line.trace, std::move(pts));  // implicitly shared unless a percent
    };
    for (const Line& l : b.main_lines) feed(main_points, l, main_ && lineVisible(l));
    for (int o = 0; o < overlays_.size(); ++o) {
      for (const Line& l : b.overlay_lines[static_cast<std::size_t>(o)]) {
        feed(overlay_points[static_cast<std::size_t>(o)], l, lineVisible(l));
      }
    }
    chart->setXRange(x0, x1);
    b.markers->reposition();
    if (b.spec.y.fit == YFit::Symmetric) chart->fitY(lo, hi, true, b.spec.y.min_span);
    if (b.spec.y.fit == YFit::Free) chart->fitY(lo, hi, false, b.spec.y.min_span);
  }
  return true;
}

int ChartsPanel::mainPointCount(ChartId id) const {
  const Built& b = charts_[indexOf(id)];
  int n = 0;
  for (const Line& l : b.main_lines) n = std::max(n, b.chart->tracePointCount(l.trace));
  return n;
}

int ChartsPanel::overlayPointCount(ChartId id, int overlay) const {
  const Built& b = charts_[indexOf(id)];
  int n = 0;
  for (const Line& l : b.overlay_lines[static_cast<std::size_t>(overlay)])
    n = std::max(n, b.chart->tracePointCount(l.trace));
  return n;
}

QString ChartsPanel::readoutText() const {
  return readout_->text();
}

void ChartsPanel::showReadout(double t_s) {
  for (const Built& b : charts_) b.chart->setCursorTime(t_s);
  if (!main_ || main_->empty()) {
    readout_->setText(tr("t = %1 s").arg(fmt(t_s, 3)));
    return;
  }
  const auto v = main_->valueAt(t_s);
  if (!v) return;
  const ChannelValues& x = v->values;
  // Every channel the charts draw, in chart order: "θd 12.3°   θ 11.9°   ...   ψ̂ 0.1 0.2 ...".
  QString text = tr("t = %1 s").arg(fmt(v->t_s, 3));
  for (const Built& b : charts_) {
    if (!shown(b)) continue;
    if (!b.spec.readout_group.isEmpty()) text += "   " + b.spec.readout_group;
    for (const Line& l : b.main_lines) {
      if (!lineVisible(l)) continue;
      const SignalSpec& ch = signalSpec(l.channel);
      const float value = x[static_cast<std::size_t>(channelIndex(l.channel))];
      if (l.percent) {
        const double percent = i_max_A_ > 0.0 ? std::abs(value) * 100.0 / i_max_A_ : 0.0;
        text += tr("   effort %1 %").arg(fmt(percent, 0));
      } else if (b.spec.readout_group.isEmpty()) {
        text += "   " + QString::fromUtf8(ch.symbol) + " " + withUnit(ch, value);
      } else {
        text += " " + fmt(value, ch.decimals);
      }
    }
  }
  if (!v->exact) text += tr("  (overview)");
  for (const Overlay& o : overlays_) {
    if (const auto w = o.history ? o.history->valueAt(t_s) : std::nullopt) {
      QStringList parts;
      for (Signal c : kComparedReadout) {
        const SignalSpec& ch = signalSpec(c);
        parts << QString::fromUtf8(ch.symbol) + " " +
                     withUnit(ch, w->values[static_cast<std::size_t>(channelIndex(c))]);
      }
      text += QString::fromUtf8("   │ %1: ").arg(overlayDisplayName(o.label)) + parts.join(", ");
    }
  }
  readout_->setText(text);
  readout_->setToolTip(text);
}

}  // namespace kjosim::ui
