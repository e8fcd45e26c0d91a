#include "ui/setup/trajectory_panel.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ui/setup/field_form.h"
#include "ui/setup/profile_store.h"
#include "ui/setup/run_reference.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/live_chart.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
constexpr double kMinGap_s = 0.05;  // dragged waypoints keep this far from their neighbours

bool parseCell(const QTableWidgetItem* item, double* out) {
  if (!item) return false;
  QString t = item->text().trimmed();
  t.replace(',', '.');
  bool ok = false;
  *out = t.toDouble(&ok);
  return ok && std::isfinite(*out);
}
}  // namespace

// ---------------------------------------------------------------------------------------------
TrajectoryPanel::TrajectoryPanel(const ProfileDirs& dirs, QWidget* parent)
    : QWidget(parent), dirs_(dirs) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(8, 8, 8, 8);
  outer->setSpacing(6);

  auto* title = new QLabel(tr("Exercise"), this);
  title->setObjectName("panelTitle");
  outer->addWidget(title);
  auto* files = new QHBoxLayout();
  examples_ = new QToolButton(this);
  examples_->setObjectName("exerciseExamples");
  examples_->setText(tr("Examples"));
  examples_->setPopupMode(QToolButton::InstantPopup);
  examples_->setToolTip(tr("Bundled example exercises"));
  auto* menu = new QMenu(examples_);
  for (const BundledTrajectory& t : bundledTrajectories(dirs_)) {
    menu->addAction(t.name, this, [this, path = t.path] {
      const QString err = loadFile(path);
      emit message(err.isEmpty() ? tr("Loaded %1").arg(path) : err);
    });
  }
  examples_->setMenu(menu);
  open_ = new QPushButton(tr("Open…"), this);
  open_->setToolTip(tr("Load a trajectory JSON file, or import a CSV recording (t_s, theta_deg)"));
  import_ = new QPushButton(tr("Import CSV…"), this);
  import_->setToolTip(tr("Import a recorded knee angle: columns t_s and theta_deg (or theta_rad)"));
  save_ = new QPushButton(tr("Save as…"), this);
  save_->setToolTip(tr("Save this exercise as a trajectory JSON file"));
  files->addWidget(examples_);
  files->addWidget(open_);
  files->addWidget(import_);
  files->addWidget(save_);
  files->addStretch(1);
  outer->addLayout(files);

  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->setChildrenCollapsible(false);
  // Upper part: the form (scrolling) and the waypoint table under it, outside the scroll area
  // (inside, the area sized its content by the table's size hint and cut the table).
  auto* upper = new QWidget(splitter);
  auto* upper_layout = new QVBoxLayout(upper);
  upper_layout->setContentsMargins(0, 0, 0, 0);
  auto* top = new QWidget(upper);
  auto* top_layout = new QVBoxLayout(top);
  top_layout->setContentsMargins(0, 0, 0, 0);
  form_ = new FieldForm(top);
  FieldForm::Options options;
  options.hidden = {"description", "csv_file", "samples"};
  options.context = "trajectory.";
  form_->build(TrajectorySpec{}, options);
  top_layout->addWidget(form_);

  // The table and its buttons side by side: at 1024x700 a caption row and a button row under
  // the table left it one visible row and the buttons out of view (issue 23 item 8).
  waypoint_box_ = new QWidget(upper);
  auto* wp = new QHBoxLayout(waypoint_box_);
  wp->setContentsMargins(0, 0, 0, 0);
  table_ = new QTableWidget(0, 2, waypoint_box_);
  table_->setObjectName("waypointTable");
  table_->setHorizontalHeaderLabels({"t [s]", QString::fromUtf8("θ [°]")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->setDefaultSectionSize(24);
  table_->setToolTip(
      tr("Waypoints: time and knee angle of each point (minimum-jerk moves, at rest at each "
         "point); the first time must be 0"));
  // Room for the header and three rows: the table scrolls beyond them.
  table_->ensurePolished();
  table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() + 3 * 24 +
                           2 * table_->frameWidth() + 2);
  wp->addWidget(table_, 1);
  auto* wp_side = new QVBoxLayout();
  add_row_ = new QPushButton(tr("Add point"), waypoint_box_);
  remove_row_ = new QPushButton(tr("Remove point"), waypoint_box_);
  add_row_->setObjectName("addWaypoint");
  remove_row_->setObjectName("removeWaypoint");
  wp_side->addWidget(add_row_);
  wp_side->addWidget(remove_row_);
  // The caption ("minimum-jerk moves, at rest at each point") is the table's tooltip: wrapped
  // beside the buttons its minimum height took the table's rows (the type reads "min. jerk").
  wp_side->addStretch(1);
  wp->addLayout(wp_side);
  csv_info_ = new QLabel(top);
  csv_info_->setWordWrap(true);
  top_layout->addWidget(csv_info_);
  top_layout->addStretch(1);
  auto* scroll = form_scroll_ = new QScrollArea(upper);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(top);
  upper_layout->addWidget(scroll, 1);
  upper_layout->addWidget(waypoint_box_);

  auto* bottom = new QWidget(splitter);
  auto* bottom_layout = new QVBoxLayout(bottom);
  bottom_layout->setContentsMargins(0, 0, 0, 0);
  preview_ = new TrajectoryPreview(bottom);
  preview_legend_ = new ChartLegend(preview_->chart(), bottom);  // title + legend, wrapping
  // Two lines reserved: "limit broken" coming and going must not move the preview (item 4).
  preview_legend_->ensurePolished();
  preview_legend_->setFixedHeight(2 * preview_legend_->fontMetrics().lineSpacing() + 6);
  bottom_layout->addWidget(preview_legend_);
  bottom_layout->addWidget(preview_, 1);
  messages_ = new QLabel(bottom);
  messages_->setObjectName("limitMessages");
  messages_->setWordWrap(true);
  messages_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  messages_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  // A fixed height (scrolling when longer): messages that came and went while a waypoint was
  // dragged resized the preview under the pointer (issue 8 item 4).
  auto* message_scroll = new QScrollArea(bottom);
  message_scroll->setWidgetResizable(true);
  message_scroll->setFrameShape(QFrame::NoFrame);
  message_scroll->setWidget(messages_);
  messages_->ensurePolished();
  message_scroll->setFixedHeight(2 * messages_->fontMetrics().lineSpacing() + 12);
  bottom_layout->addWidget(message_scroll);
  splitter->addWidget(upper);
  splitter->addWidget(bottom);
  splitter->setStretchFactor(0, 2);
  splitter->setStretchFactor(1, 3);
  splitter->setSizes({300, 450});  // the form scrolls; the preview keeps room for its labels
  outer->addWidget(splitter, 1);

  connect(form_, &FieldForm::edited, this, &TrajectoryPanel::onEdited);
  connect(table_, &QTableWidget::itemChanged, this, &TrajectoryPanel::onTableEdited);
  connect(preview_, &TrajectoryPreview::handleMoved, this, &TrajectoryPanel::onHandleMoved);
  connect(add_row_, &QPushButton::clicked, this, [this] {
    QStringList ignored;
    auto rows = tableWaypoints(&ignored);
    const double t = rows.empty() ? 0.0 : rows.back()[0] + 2.0;
    const double a = rows.empty() ? 45.0 : rows.back()[1];
    rows.push_back({t, a});
    rebuildTable(rows);
    onTableEdited();
  });
  connect(remove_row_, &QPushButton::clicked, this, [this] {
    const int r = table_->currentRow() >= 0 ? table_->currentRow() : table_->rowCount() - 1;
    if (table_->rowCount() <= 2 || r < 0) return;
    table_->removeRow(r);
    onTableEdited();
  });
  connect(open_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open trajectory"), QString(),
                                                      tr("Trajectories (*.json *.csv)"));
    if (path.isEmpty()) return;
    const QString err = loadFile(path);
    emit message(err.isEmpty() ? tr("Loaded %1").arg(path) : err);
  });
  connect(import_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import knee-angle CSV"), QString(),
                                                      tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    const QString err = loadFile(path);
    emit message(err.isEmpty() ? tr("Imported %1").arg(path) : err);
  });
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save trajectory"),
                                                      QString::fromStdString(spec().name) + ".json",
                                                      tr("Trajectory JSON (*.json)"));
    if (path.isEmpty()) return;
    const QString err = saveFile(path);
    emit message(err.isEmpty() ? tr("Saved %1").arg(path) : err);
  });

  setSpec(TrajectorySpec{});
}

TrajectorySpec TrajectoryPanel::spec() const {
  TrajectorySpec s = base_;
  form_->read(s);
  QStringList ignored;
  s.waypoints = tableWaypoints(&ignored);
  return s;
}

QStringList TrajectoryPanel::problems() const {
  TrajectorySpec s = base_;
  QStringList out = form_->read(s);
  if (s.type == TrajectoryType::Waypoints) tableWaypoints(&out);
  return out;
}

void TrajectoryPanel::setSpec(const TrajectorySpec& spec) {
  base_ = spec;
  form_->setValues(spec);
  form_->setResetValues(spec);
  rebuildTable(spec.waypoints);
  updateTypeRows();
  updatePreview();
  emit changed();
}

void TrajectoryPanel::restoreSpec(const TrajectorySpec& spec) {
  base_ = spec;
  form_->setValues(spec);
  rebuildTable(spec.waypoints);
  updateTypeRows();
  updatePreview();
  emit changed();
}

void TrajectoryPanel::setRunStart(std::optional<double> approach_s, double rest_angle_deg) {
  if (approach_s == approach_s_ && rest_angle_deg == rest_angle_deg_) return;
  approach_s_ = approach_s;
  rest_angle_deg_ = rest_angle_deg;
  updatePreview();
}

void TrajectoryPanel::setCheckContext(const MotionLimits& limits, double duration_s,
                                      bool continuous) {
  if (limits.max_velocity_deg_s == limits_.max_velocity_deg_s &&
      limits.max_acceleration_deg_s2 == limits_.max_acceleration_deg_s2 &&
      duration_s == duration_s_ && continuous == continuous_) {
    return;
  }
  limits_ = limits;
  duration_s_ = duration_s;
  continuous_ = continuous;
  updatePreview();
}

void TrajectoryPanel::setExternalProblems(const FieldProblems& problems) {
  QStringList lines;
  for (const FieldProblem& p : problems) lines << QString::fromStdString(p.str());
  if (lines == external_problems_) return;
  external_problems_ = lines;
  updatePreview();
}

void TrajectoryPanel::setEditable(bool editable) {
  form_->setEditable(editable);
  table_->setEnabled(editable);
  for (QWidget* w :
       std::initializer_list<QWidget*>{add_row_, remove_row_, examples_, open_, import_}) {
    w->setEnabled(editable);
  }
  preview_->setEnabled(editable);
}

void TrajectoryPanel::onEdited() {
  updateTypeRows();
  updatePreview();
  emit changed();
}

void TrajectoryPanel::onTableEdited() {
  if (filling_table_) return;
  updatePreview();
  emit changed();
}

void TrajectoryPanel::rebuildTable(const std::vector<std::vector<double>>& waypoints) {
  filling_table_ = true;
  table_->setRowCount(static_cast<int>(waypoints.size()));
  for (int r = 0; r < static_cast<int>(waypoints.size()); ++r) {
    for (int c = 0; c < 2; ++c) {
      const double v = c < static_cast<int>(waypoints[r].size()) ? waypoints[r][c] : 0.0;
      table_->setItem(r, c, new QTableWidgetItem(QString::fromStdString(formatNumber(v))));
    }
  }
  filling_table_ = false;
}

std::vector<std::vector<double>> TrajectoryPanel::tableWaypoints(QStringList* problems) const {
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < table_->rowCount(); ++r) {
    double t = 0.0, a = 0.0;
    const bool t_ok = parseCell(table_->item(r, 0), &t);
    const bool a_ok = parseCell(table_->item(r, 1), &a);
    QString problem;
    if (!t_ok || !a_ok) {
      problem = "must be numbers";
    } else if (a < 0.0 || a > 120.0) {
      problem = QString::fromUtf8("angle must be from 0 to 120° (got %1)").arg(a);
    } else if (r == 0 && t != 0.0) {
      problem = "the first time must be 0 s";
    } else if (r > 0 && !rows.empty() && t <= rows.back()[0]) {
      problem = "times must increase from row to row";
    }
    for (int c = 0; c < 2; ++c) {
      if (QTableWidgetItem* item = table_->item(r, c)) {
        const QBrush want = problem.isEmpty() ? QBrush() : QBrush(QColor(255, 228, 214));
        if (item->background() != want) {
          const_cast<TrajectoryPanel*>(this)->filling_table_ = true;
          item->setBackground(want);
          item->setToolTip(problem);
          const_cast<TrajectoryPanel*>(this)->filling_table_ = false;
        }
      }
    }
    if (!problem.isEmpty()) *problems << QString("waypoints: row %1: %2").arg(r + 1).arg(problem);
    if (t_ok && a_ok) rows.push_back({t, a});
  }
  if (table_->rowCount() < 2) *problems << "waypoints: at least 2 points are needed";
  return rows;
}

void TrajectoryPanel::onHandleMoved(int index, double t_s, double angle_deg) {
  if (index < 0 || index >= table_->rowCount()) return;
  QStringList ignored;
  const auto rows = tableWaypoints(&ignored);
  if (static_cast<int>(rows.size()) != table_->rowCount()) return;  // fix the table first
  double t = index == 0 ? 0.0 : t_s;
  if (index > 0) t = std::max(t, rows[index - 1][0] + kMinGap_s);
  if (index + 1 < static_cast<int>(rows.size())) t = std::min(t, rows[index + 1][0] - kMinGap_s);
  t = std::round(t * 100.0) / 100.0;
  const double a = std::round(std::clamp(angle_deg, 0.0, 120.0) * 10.0) / 10.0;
  filling_table_ = true;
  table_->item(index, 0)->setText(QString::fromStdString(formatNumber(t)));
  table_->item(index, 1)->setText(QString::fromStdString(formatNumber(a)));
  filling_table_ = false;
  onTableEdited();
}

void TrajectoryPanel::updateTypeRows() {
  const QString type = form_->text("type");
  form_->showOnlyMode("", type);
  waypoint_box_->setVisible(type == "waypoints");
  csv_info_->setVisible(type == "csv");
  // With waypoints the form (name, type, repeat) is no taller than its rows, so the table gets
  // the rest; at 1024x700 the form scrolls rather than the table. Other types scroll their
  // longer forms as before.
  form_scroll_->setMaximumHeight(type == "waypoints" ? form_->sizeHint().height()
                                                     : QWIDGETSIZE_MAX);
  if (type == "csv") {
    const auto& s = base_.samples;
    csv_info_->setText(
        s.empty() ? tr("No recording loaded: use Import CSV.")
                  : tr("Recording: %1 samples over %L2 s%3, interpolated by a "
                       "clamped cubic spline.")
                        .arg(s.size())
                        .arg(s.back()[0], 0, 'f', 2)
                        .arg(base_.csv_file.empty()
                                 ? QString()
                                 : tr(" from %1").arg(QString::fromStdString(base_.csv_file))));
  }
}

void TrajectoryPanel::updatePreview() {
  const TrajectorySpec s = spec();
  const QStringList field_problems = problems();
  QStringList lines;
  std::unique_ptr<Trajectory> tr;
  if (field_problems.isEmpty()) {
    try {
      tr = makeTrajectory(s);
    } catch (const std::invalid_argument& e) {
      lines << QString::fromStdString(e.what());
    }
  } else {
    lines << field_problems;
  }
  double window_s = duration_s_;
  QList<QPointF> marks;
  violation_messages_.clear();
  if (tr) {
    const double span = tr->span_s();
    if (continuous_) window_s = tr->periodic() ? std::max(20.0, 2.0 * span) : span + 2.0;
    window_s = std::clamp(window_s, 1.0, 3600.0);
    const double check_s = continuous_ ? std::numeric_limits<double>::infinity() : duration_s_;
    for (const LimitViolation& v : checkLimits(*tr, limits_, check_s, 1e-3)) {
      violation_messages_ << QString::fromStdString(v.message);
    }
    std::vector<LimitViolation> all = findViolations(*tr, limits_, check_s, 1e-3, 20000);
    // A periodic exercise repeats its violations every period within the preview.
    std::vector<double> times;
    for (const auto& v : all) times.push_back(v.t_s);
    if (tr->periodic() && span > 0.0) {
      const std::size_t base = times.size();
      for (double k = 1.0; k * span < window_s && times.size() < 200000; k += 1.0) {
        for (std::size_t i = 0; i < base; ++i) times.push_back(times[i] + k * span);
      }
    }
    const std::size_t stride =
        std::max<std::size_t>(1, times.size() / 400);  // keep the chart light
    for (std::size_t i = 0; i < times.size(); i += stride) {
      if (times[i] <= window_s)
        marks.append(QPointF(times[i], tr->sample(times[i]).angle_rad * kRadToDeg));
    }
  }
  for (const QString& m : violation_messages_) lines << m;
  for (const QString& e : external_problems_) {
    if (!lines.contains(e)) lines << e;
  }
  lines.removeDuplicates();
  // Drawn on the run's clock: the approach first (shaded), the exercise after it.
  preview_->setApproach(approach_s_);
  std::unique_ptr<Trajectory> run_reference;
  if (tr && approach_s_) {
    Scenario sc;
    sc.trajectory = s;
    sc.run.start = StartMode::Approach;
    sc.run.approach_s = *approach_s_;
    sc.profile.patient.rest_angle_deg = rest_angle_deg_;
    run_reference = runReference(sc);
    if (continuous_) window_s += *approach_s_;  // a fixed run's duration holds the approach
  }
  preview_->showTrajectory(run_reference ? run_reference.get() : tr.get(), window_s, marks);
  QList<QPointF> handles;
  if (s.type == TrajectoryType::Waypoints) {
    for (const auto& w : s.waypoints) {
      if (w.size() >= 2) handles.append(QPointF(w[0], w[1]));
    }
  }
  preview_->setHandles(handles);
  preview_legend_->refresh();
  if (lines.isEmpty()) {
    messages_->setProperty("ok", true);
    messages_->setText(
        TrajectoryPanel::tr("✓ Inside 0–120° and the patient's limits (%L1 °/s, %L2 °/s²).")
            .arg(limits_.max_velocity_deg_s)
            .arg(limits_.max_acceleration_deg_s2));
  } else {
    messages_->setProperty("ok", false);
    QString html = TrajectoryPanel::tr("<b>This exercise cannot be run:</b>");
    for (const QString& l : lines)
      html += QString::fromUtf8("<br>⚠ ") + prettyMessage(l).toHtmlEscaped();
    messages_->setText(html);
  }
  messages_->style()->unpolish(messages_);
  messages_->style()->polish(messages_);
}

QString TrajectoryPanel::loadFile(const QString& path) {
  Problems problems;
  const auto loaded = loadTrajectory(path.toStdString(), problems);
  if (!loaded) {
    QStringList lines;
    for (const auto& p : problems) lines << QString::fromStdString(p.str());
    return lines.join("\n");
  }
  TrajectorySpec s = *loaded;
  if (s.type == TrajectoryType::Csv && s.name == TrajectorySpec{}.name) {
    s.name = QFileInfo(path).completeBaseName().toStdString();
  }
  setSpec(s);
  emit fileLoaded(QFileInfo(path).absoluteFilePath());
  return {};
}

QString TrajectoryPanel::saveFile(const QString& path) {
  if (!problems().isEmpty()) return tr("Not saved: %1").arg(problems().front());
  TrajectorySpec s = spec();
  s.csv_file.clear();  // samples are written inline, so the file stands on its own
  QString error;
  if (!writeFileMakingDirs(path, QByteArray::fromStdString(trajectoryToJson(s)), &error))
    return error;
  return {};
}

}  // namespace kjosim::ui
