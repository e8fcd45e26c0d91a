#include "kjosim/ui/charts_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace kjosim::ui {

namespace {

// A comparison run's look depends on what it is, not on the order it was added (issue 8 item
// 15): the colour names the controller, the dash the switching function. The main run is blue;
// green is kept for the "reached" marker and orange for the Ts bound, so no overlay uses them.
struct OverlayLook {
  QColor color;
  Qt::PenStyle style;
};
OverlayLook overlayLook(const QString& label) {
  // label = controllerLabel(): "ITSMC, sign" / "FFOASMC, pseudo-sign, ext."
  const QString type = label.section(", ", 0, 0);
  const QString switching = label.section(", ", 1, 1);
  OverlayLook look{palette::kVermillion, Qt::DashLine};
  if (type == "ITSMC") look.color = palette::kPurple;
  if (type == "ISMC") look.color = palette::kSkyBlue;
  if (switching == "sign") look.style = Qt::DotLine;
  if (switching == "sat") look.style = Qt::DashDotLine;
  if (switching == "tanh") look.style = Qt::DashDotDotLine;
  return look;
}
const std::array<QColor, 5> kPsiColors = {palette::kBlue, palette::kOrange, palette::kGreen,
                                          palette::kPurple, palette::kSkyBlue};
// What each estimate converges to (SPEC §2); the units are on the axis.
const std::array<QString, 5> kPsiNames = {
    QString::fromUtf8("ψ̂₁ B/km"), QString::fromUtf8("ψ̂₂ −τg/km"), QString::fromUtf8("ψ̂₃ A/km"),
    QString::fromUtf8("ψ̂₄ −τk/km"), QString::fromUtf8("ψ̂₅ M − M̄")};

QString fmt(double v, int decimals) {
  return QString::number(v, 'f', decimals);
}

}  // namespace

ChartsPanel::ChartsPanel(QWidget* parent) : QWidget(parent) {
  charts_[0] = new LiveChart("Knee angle", QString::fromUtf8("θ [°]"), this);
  charts_[1] = new LiveChart(QString::fromUtf8("Tracking error  e = θd − θ"),
                             QString::fromUtf8("e [°]"), this);
  charts_[2] = new LiveChart("Sliding surface s", "s [rad/s]", this);
  charts_[3] = new LiveChart("Motor current i", "i [A]", this);
  charts_[4] = new LiveChart(QString::fromUtf8("Adaptive estimates ψ̂"), QString(), this);

  for (int c = 0; c < kChartCount; ++c)
    event_markers_[c] = std::make_unique<ChartEventMarkers>(charts_[c]);
  LiveChart* angle = charts_[0];
  stop_low_ =
      angle->addHorizontalLine(0.0, QString::fromUtf8("stops 0°, 120°"), palette::kGrey, false);
  stop_high_ = angle->addHorizontalLine(120.0, "", palette::kGrey, false);
  main_lines_[0].push_back(
      {angle->addTrace(QString::fromUtf8("θd desired"), palette::kBlack, Qt::DashLine, 1.3),
       Channel::AngleRef_deg});
  main_lines_[0].push_back(
      {angle->addTrace(QString::fromUtf8("θ knee"), palette::kBlue, Qt::SolidLine, 2.0),
       Channel::Angle_deg});
  angle->setFixedYTicks(0.0, 30.0);  // 0, 30, ... 120 degrees
  angle->setYRange(-5.0, 125.0);

  main_lines_[1].push_back({charts_[1]->addTrace("e", palette::kBlue), Channel::Error_deg});
  main_lines_[2].push_back({charts_[2]->addTrace("s", palette::kBlue), Channel::Surface_rad_s});
  ts_marker_ = charts_[2]->addVerticalMarker("Ts bound", palette::kOrange, Qt::DashLine);
  reach_marker_ = charts_[2]->addVerticalMarker("reached", palette::kGreen, Qt::SolidLine);

  LiveChart* current = charts_[3];
  i_max_pos_ =
      current->addHorizontalLine(i_max_A_, QString::fromUtf8("±i_max"), palette::kVermillion, true);
  i_max_neg_ = current->addHorizontalLine(-i_max_A_, "", palette::kVermillion, false);
  main_lines_[3].push_back({current->addTrace("i", palette::kBlue), Channel::Current_A});

  for (int j = 0; j < 5; ++j) {
    main_lines_[4].push_back({charts_[4]->addTrace(kPsiNames[j], kPsiColors[j]),
                              static_cast<Channel>(static_cast<int>(Channel::Psi1) + j)});
  }

  // Overlay series exist from the start (hidden) so a comparison never rebuilds a chart.
  for (int c = 0; c < kChartCount; ++c) {
    overlay_lines_[c].resize(kMaxOverlays);
    for (int o = 0; o < kMaxOverlays; ++o) {
      if (c == 4) {
        for (int j = 0; j < 5; ++j) {
          const int s = charts_[c]->addTrace("", kPsiColors[j], Qt::DashLine, 1.5, false, 0);
          overlay_lines_[c][o].push_back(
              {s, static_cast<Channel>(static_cast<int>(Channel::Psi1) + j)});
        }
      } else {
        const Channel ch = c == 0 ? Channel::Angle_deg : main_lines_[c].back().channel;
        // Named in the angle chart's legend only: a comparison has the same colour and dash in
        // every chart, and four copies of its name took the charts' height on a small screen.
        const int s = charts_[c]->addTrace("", palette::kVermillion, Qt::DashLine, 2.0, c == 0, 0);
        overlay_lines_[c][o].push_back({s, ch});
      }
      for (const Line& l : overlay_lines_[c][o]) charts_[c]->setTraceVisible(l.trace, false);
    }
  }
  // Each chart under its title and legend, wrapping (Qt's one-row legend elided names).
  std::array<QWidget*, kChartCount> frames{};
  for (int c = 0; c < kChartCount; ++c) {
    frames[c] = new QWidget(this);
    frames[c]->setObjectName("chartFrame");
    frames[c]->setAutoFillBackground(true);
    frames[c]->setStyleSheet("QWidget#chartFrame { background: white; }");
    auto* v = new QVBoxLayout(frames[c]);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(0);
    charts_[c]->setParent(frames[c]);
    legends_[c] = new ChartLegend(charts_[c]->chart(), frames[c]);
    v->addWidget(legends_[c]);
    v->addWidget(charts_[c], 1);
  }
  legends_[4]->setToolTip(QString::fromUtf8(
      "ψ̂ (\"psi hat\") are the controller's running estimates of what it does not know about\n"
      "the leg and the orthosis -- friction, gravity and the patient's own torque, each divided\n"
      "by the motor's torque constant, so in amperes. The controller learns them during the run\n"
      "and uses them to add the current these effects need. They need not settle at the true\n"
      "values for the knee to track well."));
  // One time axis for all: its title under the bottom chart, the others say "5 s" (their
  // title rows were cut off on a 700 px screen).
  for (int c = 0; c < 4; ++c) charts_[c]->setCompactTimeAxis();
  setRegressorSize(4);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  grid_widget_ = new QWidget(this);
  grid_ = new QGridLayout(grid_widget_);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setSpacing(4);
  grid_->addWidget(frames[0], 0, 0);
  grid_->addWidget(frames[1], 0, 1);
  grid_->addWidget(frames[2], 1, 0);
  grid_->addWidget(frames[3], 1, 1);
  grid_->addWidget(frames[4], 2, 0);
  for (int r = 0; r < 3; ++r) grid_->setRowStretch(r, 1);
  for (int c = 0; c < 2; ++c) grid_->setColumnStretch(c, 1);
  layout->addWidget(grid_widget_, 1);

  auto* bar = new QHBoxLayout();
  bar->setSpacing(8);
  readout_ = new QLabel(this);
  readout_->setObjectName("readout");
  readout_->setText(QString::fromUtf8(
      "Hover: read values · drag: zoom · right-drag: pan · wheel: zoom · double-click: whole run"));
  // Its own row of two fixed lines, wrapping: at 1024 px one line beside the buttons cut the
  // values; fixed, so a longer readout never moves the charts under the pointer.
  readout_->setWordWrap(true);
  readout_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  readout_->ensurePolished();
  readout_->setFixedHeight(2 * readout_->fontMetrics().lineSpacing() + 2);
  layout->addWidget(readout_);
  startup_box_ = new QCheckBox("Error scale after start-up", this);
  startup_box_->setChecked(true);
  startup_box_->setToolTip(
      "The tracking-error chart fits its scale to the run after the start-up transient\n"
      "(until the measured reaching time, else the Ts bound, else 2 s), so a large initial\n"
      "error does not hide the steady tracking. The start is still drawn (clipped).\n"
      "Untick to fit the whole run.");
  bar->addWidget(startup_box_);
  bar->addStretch(1);
  auto* window_label = new QLabel("Window", this);
  window_box_ = new QDoubleSpinBox(this);
  window_box_->setRange(1.0, 120.0);
  window_box_->setDecimals(0);
  window_box_->setSuffix(" s");
  window_box_->setValue(10.0);
  window_box_->setToolTip("Length of the scrolling window while the run is live");
  window_label->setBuddy(window_box_);
  follow_button_ = new QPushButton("Follow live", this);
  follow_button_->setToolTip("Scroll with the run, showing the last window seconds");
  whole_button_ = new QPushButton("Whole run", this);
  whole_button_->setToolTip("Show the whole run (double-click a chart does the same when paused)");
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
  for (int c = 0; c < kChartCount; ++c) {
    LiveChart* chart = charts_[c];
    connect(chart, &LiveChart::zoomRequested, this, &ChartsPanel::setManualRange);
    connect(chart, &LiveChart::resetViewRequested, this, [this] { setView(View::Whole); });
    connect(chart, &LiveChart::hovered, this, &ChartsPanel::showReadout);
    connect(chart, &LiveChart::hoverLeft, this, [this] {
      for (LiveChart* ch : charts_) ch->setCursorTime(std::nullopt);
    });
    connect(chart, &LiveChart::exportRequested, this,
            [this, c] { emit exportChartRequested(static_cast<ChartId>(c)); });
  }
}

void ChartsPanel::setSideWidget(QWidget* widget) {
  // In a scroll area so its height never squeezes the charts on a small screen.
  auto* scroll = new QScrollArea(grid_widget_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(widget);
  scroll->setMinimumSize(260, 120);
  grid_->addWidget(scroll, 2, 1);
}

void ChartsPanel::setMainHistory(const RunHistory* history, const QString& label) {
  main_ = history;
  main_label_ = label;
  dirty_ = true;
}

void ChartsPanel::setOverlays(const QList<Overlay>& overlays) {
  overlays_ = overlays.mid(0, kMaxOverlays);
  for (int c = 0; c < kChartCount; ++c) {
    for (int o = 0; o < kMaxOverlays; ++o) {
      const bool used = o < overlays_.size();
      const OverlayLook look = used ? overlayLook(overlays_[o].label) : OverlayLook{};
      for (std::size_t j = 0; j < overlay_lines_[c][o].size(); ++j) {
        const Line& l = overlay_lines_[c][o][j];
        const bool psi_used = c != 4 || j < regressor_size_;
        if (used) charts_[c]->setTracePen(l.trace, c == 4 ? kPsiColors[j] : look.color, look.style);
        charts_[c]->setTraceVisible(l.trace, used && psi_used);
        if (used && c != 4) charts_[c]->setTraceName(l.trace, overlays_[o].label);
        if (!used) charts_[c]->setTracePoints(l.trace, {});
      }
    }
  }
  // The main run needs a name in the legend as soon as it is compared with something.
  charts_[1]->setTraceName(main_lines_[1][0].trace, overlays_.isEmpty() ? "e" : main_label_);
  charts_[2]->setTraceName(main_lines_[2][0].trace, overlays_.isEmpty() ? "s" : main_label_);
  charts_[3]->setTraceName(main_lines_[3][0].trace, overlays_.isEmpty() ? "i" : main_label_);
  charts_[0]->setTraceName(main_lines_[0][1].trace,
                           overlays_.isEmpty() ? QString::fromUtf8("θ knee") : main_label_);
  refreshLegends();
  dirty_ = true;
}

void ChartsPanel::setRegressorSize(std::size_t columns) {
  regressor_size_ = std::clamp<std::size_t>(columns, 4, 5);
  charts_[4]->yAxis()->setTitleText(regressor_size_ == 5
                                        ? QString::fromUtf8("ψ̂ [A; ψ̂₁ A·s/rad; ψ̂₅ A·s²/rad]")
                                        : QString::fromUtf8("ψ̂ [A; ψ̂₁ A·s/rad]"));
  charts_[4]->setTraceVisible(main_lines_[4][4].trace, regressor_size_ == 5);
  for (int o = 0; o < kMaxOverlays; ++o) {
    charts_[4]->setTraceVisible(overlay_lines_[4][o][4].trace,
                                regressor_size_ == 5 && o < overlays_.size());
  }
  refreshLegends();
  dirty_ = true;
}

void ChartsPanel::setCurrentLimit_A(double i_max_A) {
  i_max_A_ = i_max_A;
  charts_[3]->setHorizontalLine(i_max_pos_, i_max_A);
  charts_[3]->setHorizontalLine(i_max_neg_, -i_max_A);
  i_max_pos_->setName(QString::fromUtf8("±i_max = %1 A").arg(formatNumber(i_max_A).c_str()));
  const double top = std::ceil(i_max_A * 1.15);
  charts_[3]->setYRange(-top, top);
  refreshLegends();
  dirty_ = true;
}

double ChartsPanel::startupEnd_s() const {
  if (reached_s_) return *reached_s_;
  if (ts_bound_s_ && *ts_bound_s_ > 0.0) return *ts_bound_s_;
  return 2.0;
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
  charts_[2]->setVerticalMarker(
      ts_marker_, ts_bound_s,
      ts_bound_s ? QString("Ts bound %1 s").arg(fmt(*ts_bound_s, 2)) : "Ts bound");
  charts_[2]->setVerticalMarker(
      reach_marker_, reached_s,
      reached_s ? QString("reached %1 s").arg(fmt(*reached_s, 2)) : "reached");
  legends_[2]->refresh();
}

void ChartsPanel::refreshLegends() {
  for (ChartLegend* l : legends_) {
    if (l) l->refresh();
  }
}

void ChartsPanel::setRunEvents(const std::vector<ControllerChange>& changes,
                               std::optional<double> stop_s) {
  QList<ChartEvent> events;
  for (const ControllerChange& c : changes) {
    const QString name = QString::fromStdString(c.name),
                  value = QString::fromStdString(c.valueText());
    events.append({ChartEvent::Kind::Change, c.t_s, name + " " + value,
                   QString("%1 = %2 from t = %3 s (applied during the run)")
                       .arg(name, value, fmt(c.t_s, 3))});
  }
  if (stop_s) {
    events.append(
        {ChartEvent::Kind::Stop, *stop_s, "STOP",
         QString("Emergency stop at t = %1 s: motor current set to 0 A").arg(fmt(*stop_s, 3))});
  }
  if (stop_s != stop_s_) {
    stop_s_ = stop_s;
    dirty_ = true;
  }
  for (auto& m : event_markers_) m->setEvents(events);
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
  const double end = past_stop(main_ && !main_->empty() ? main_->endTime_s() : 0.0, window);
  if (end <= window) return {0.0, window};
  return {end - window, end};
}

bool ChartsPanel::redraw(bool new_rows) {
  if (!dirty_ && !new_rows) return false;
  dirty_ = false;
  const auto [x0, x1] = xRange();
  // About two points (min, max) per two pixel columns of the widest chart: the envelope of a
  // chattering current survives, and a frame stays a few milliseconds.
  int columns = 25;
  for (LiveChart* chart : charts_) columns = std::max(columns, chart->plotColumns() / 2);
  unsigned mask = 0;
  for (int c = 0; c < kChartCount; ++c) {
    for (std::size_t j = 0; j < main_lines_[c].size(); ++j) {
      if (c != 4 || j < regressor_size_) mask |= 1u << static_cast<int>(main_lines_[c][j].channel);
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
  for (int c = 0; c < kChartCount; ++c) {
    LiveChart* chart = charts_[c];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    // The error chart's scale may leave out the start-up transient (still drawn, clipped),
    // unless the view holds nothing else.
    const double fit_from = c == 1 && startup_box_->isChecked() && startupEnd_s() < x1
                                ? std::max(x0, startupEnd_s())
                                : x0;
    auto feed = [&](std::array<QList<QPointF>, kChannelCount>& points, const Line& line,
                    bool visible) {
      if (!visible) {
        if (chart->tracePointCount(line.trace) > 0) chart->setTracePoints(line.trace, {});
        return;
      }
      QList<QPointF>& pts = points[static_cast<int>(line.channel)];
      for (const QPointF& p : pts) {
        if (p.x() >= fit_from && p.x() <= x1) {
          lo = std::min(lo, p.y());
          hi = std::max(hi, p.y());
        }
      }
      chart->setTracePoints(line.trace, pts);  // implicitly shared: no copy of the points
    };
    for (std::size_t j = 0; j < main_lines_[c].size(); ++j) {
      feed(main_points, main_lines_[c][j], main_ && (c != 4 || j < regressor_size_));
    }
    for (int o = 0; o < overlays_.size(); ++o) {
      for (std::size_t j = 0; j < overlay_lines_[c][o].size(); ++j) {
        feed(overlay_points[static_cast<std::size_t>(o)], overlay_lines_[c][o][j],
             c != 4 || j < regressor_size_);
      }
    }
    chart->setXRange(x0, x1);
    event_markers_[c]->reposition();
    if (c == 1) chart->fitY(lo, hi, true, 1.0);
    if (c == 2) chart->fitY(lo, hi, true, 0.05);
    if (c == 4) chart->fitY(lo, hi, false, 0.5);
  }
  return true;
}

int ChartsPanel::mainPointCount(ChartId id) const {
  int n = 0;
  for (const Line& l : main_lines_[static_cast<int>(id)])
    n = std::max(n, chart(id)->tracePointCount(l.trace));
  return n;
}

int ChartsPanel::overlayPointCount(ChartId id, int overlay) const {
  int n = 0;
  for (const Line& l : overlay_lines_[static_cast<int>(id)][overlay])
    n = std::max(n, chart(id)->tracePointCount(l.trace));
  return n;
}

QString ChartsPanel::readoutText() const {
  return readout_->text();
}

void ChartsPanel::showReadout(double t_s) {
  for (LiveChart* ch : charts_) ch->setCursorTime(t_s);
  if (!main_ || main_->empty()) {
    readout_->setText(QString("t = %1 s").arg(fmt(t_s, 3)));
    return;
  }
  const auto v = main_->valueAt(t_s);
  if (!v) return;
  const auto& x = v->values;
  QString text = QString::fromUtf8("t = %1 s   θd %2°   θ %3°   e %4°   s %5 rad/s   i %6 A   ψ̂")
                     .arg(fmt(v->t_s, 3), fmt(x[0], 1), fmt(x[1], 1), fmt(x[2], 2), fmt(x[3], 3),
                          fmt(x[4], 2));
  for (std::size_t j = 0; j < regressor_size_; ++j) text += " " + fmt(x[5 + j], 3);
  if (!v->exact) text += "  (overview)";
  for (const Overlay& o : overlays_) {
    if (const auto w = o.history ? o.history->valueAt(t_s) : std::nullopt) {
      text += QString::fromUtf8("   │ %1: e %2°, i %3 A")
                  .arg(o.label, fmt(w->values[2], 2), fmt(w->values[4], 2));
    }
  }
  readout_->setText(text);
  readout_->setToolTip(text);
}

}  // namespace kjosim::ui
