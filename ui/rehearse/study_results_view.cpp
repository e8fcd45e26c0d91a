#include "ui/rehearse/study_results_view.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/rehearse/study_fan_chart.h"
#include "ui/rehearse/study_heat_map.h"
#include "ui/rehearse/study_nominal.h"
#include "ui/rehearse/study_percentile_table.h"
#include "ui/rehearse/study_scatter.h"
#include "ui/widgets/combo_fit.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/worker_mailbox.h"

namespace kjosim::ui {

struct StudyResultsView::Data {
  Study study;
  StudySamples samples;
  StudyRunResult result;
  std::vector<GridPassCount> passes;
};

/// The nominal run (study_nominal.h) on a BackgroundJob (worker_mailbox.h), for the two fan
/// charts. Destroying it abandons the run (cancels and joins: the run checks the flag every
/// step) and calls nothing.
class NominalRun {
 public:
  using Lines = std::function<void(QList<QPointF>, QList<QPointF>)>;
  NominalRun(const Scenario& scenario, Lines done)
      : done_(std::move(done)), job_({{}, [this](NominalLines out) { deliver(std::move(out)); }}) {
    job_.start(
        [scenario](Job::Context& job) { return simulateNominal(scenario, &job.abandonFlag()); });
  }
  bool finished() const { return finished_; }

 private:
  using Job = BackgroundJob<Nothing, NominalLines>;
  void deliver(NominalLines out) {  // UI thread
    if (!out.ran) return;           // a nominal scenario that cannot run: the band only
    finished_ = true;
    done_(chartPoints(out.error_deg), chartPoints(out.current_A));
  }
  Lines done_;
  bool finished_ = false;
  Job job_;  // last: destroyed (joined) first
};

StudyResultsView::StudyResultsView(QWidget* parent) : QWidget(parent) {
  setObjectName("studyResultsView");
  title_ = new QLabel(this);
  title_->setObjectName("studyResultsTitle");
  title_->setWordWrap(true);
  stale_note_ =
      new QLabel(tr("⚠ These results are from an earlier setup: the patient, exercise or "
                    "controller has changed since. Run the rehearsal again to update them."),
                 this);
  stale_note_->setObjectName("studyStaleNote");
  stale_note_->setWordWrap(true);
  stale_note_->setStyleSheet(
      "QLabel#studyStaleNote { background: #fdf0d5; border: 1px solid #e69f00; padding: 3px; }");
  stale_note_->hide();
  grid_label_ = new QLabel(tr("Grid point"), this);
  grid_box_ = new QComboBox(this);
  grid_box_->setObjectName("studyGridPoint");
  grid_box_->setToolTip(
      tr("The controller settings whose runs the charts and the scatter show\n"
         "(a click on a cell of the pass-rate map chooses it too)"));
  grid_box_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  grid_box_->setMinimumContentsLength(14);
  grid_label_->setBuddy(grid_box_);
  window_button_ = new QPushButton(tr("Open in a window"), this);
  window_button_->setObjectName("studyOpenWindow");
  window_button_->setToolTip(
      tr("Show these results in a separate, larger window\n"
         "(it stays open beside the main window)"));

  pages_ = new QTabWidget(this);
  pages_->setObjectName("studyResultPages");
  pages_->setDocumentMode(true);
  auto* fans = new QWidget(pages_);
  auto* fan_layout = new QVBoxLayout(fans);
  fan_layout->setContentsMargins(0, 2, 0, 0);
  fan_layout->setSpacing(2);
  fan_note_ = new QLabel(fans);
  fan_note_->setWordWrap(true);
  fan_note_->setObjectName("studyFanNote");
  error_chart_ = new StudyFanChart(StudyFanChart::Signal::Error, fans);
  current_chart_ = new StudyFanChart(StudyFanChart::Signal::Current, fans);
  fan_layout->addWidget(fan_note_);
  fan_layout->addWidget(error_chart_, 1);
  fan_layout->addWidget(current_chart_, 1);
  pages_->addTab(fans, tr("Charts"));
  table_ = new StudyPercentileTable(pages_);
  pages_->addTab(table_, tr("Percentiles"));
  scatter_ = new StudyScatter(pages_);
  pages_->addTab(scatter_, tr("Scatter"));
  heat_map_ = new StudyHeatMap(pages_);
  map_page_ = heat_map_;
  pages_->addTab(heat_map_, tr("Pass rate"));

  auto* bar = new QHBoxLayout();
  bar->setSpacing(6);
  bar->addWidget(grid_label_);
  bar->addWidget(grid_box_, 1);
  bar->addStretch(0);
  bar->addWidget(window_button_, 0, Qt::AlignRight);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  layout->addWidget(title_);
  layout->addWidget(stale_note_);
  layout->addLayout(bar);
  layout->addWidget(pages_, 1);

  for (StudyFanChart* c : {error_chart_, current_chart_}) {
    connect(c, &StudyFanChart::zoomRequested, this, [this](double t0, double t1) {
      error_chart_->setTimeRange(t0, t1);
      current_chart_->setTimeRange(t0, t1);
    });
    connect(c, &StudyFanChart::resetViewRequested, this, [this] {
      const double d = data_ ? data_->study.base.run.duration_s : 1.0;
      error_chart_->setTimeRange(0.0, d);
      current_chart_->setTimeRange(0.0, d);
    });
  }
  connect(grid_box_, &QComboBox::activated, this, [this](int index) { setGridPoint(index); });
  connect(heat_map_, &StudyHeatMap::gridPointChosen, this, &StudyResultsView::setGridPoint);
  connect(window_button_, &QPushButton::clicked, this, &StudyResultsView::openWindow);
  clear();
}

StudyResultsView::~StudyResultsView() = default;  // the window is a child: deleted with us

void StudyResultsView::clear() {
  nominal_.reset();
  data_.reset();
  grid_point_ = 0;
  title_->setText(
      tr("<b>Study results</b><br>No study results yet: run a rehearsal to see the "
         "spread over the population here."));
  grid_box_->clear();
  grid_label_->hide();
  grid_box_->hide();
  window_button_->setEnabled(false);
  fan_note_->clear();
  error_chart_->clearChart();
  current_chart_->clearChart();
  table_->clearResults();
  scatter_->clearScatter();
  heat_map_->clearMap();
  showMapPage(false);
  setStale(false);
  if (window_view_) window_view_->clear();
}

void StudyResultsView::showMapPage(bool shown) {
  // Removed, not hidden with setTabVisible: a wheel turned over the tab bar (scrolling the
  // Rehearse tab) selects hidden tabs too, and drew the empty map over the Charts page.
  const int index = pages_->indexOf(map_page_);
  if (shown && index < 0) {
    pages_->addTab(map_page_, tr("Pass rate"));
  } else if (!shown && index >= 0) {
    pages_->removeTab(index);
  }
}

void StudyResultsView::setStale(bool stale) {
  stale_ = stale;
  stale_note_->setVisible(stale);
  if (window_view_) window_view_->setStale(stale);
}

void StudyResultsView::showResults(const Study& study, const StudySamples& samples,
                                   const StudyRunResult& result) {
  auto data = std::make_shared<Data>();
  data->study = study;
  data->samples = samples;
  data->result = result;
  data->passes = gridPassCounts(study, result.results);
  showData(std::move(data));
  if (window_view_) window_view_->showData(data_);
}

void StudyResultsView::showData(std::shared_ptr<const Data> data) {
  data_ = std::move(data);
  setStale(false);
  const Study& st = data_->study;
  const auto& results = data_->result.results;
  long long ran = 0, ok = 0;
  for (const MemberResult& r : results) {
    if (!r.ran()) continue;
    ++ran;
    ok += r.level == VerdictLevel::Ok ? 1 : 0;
  }
  QString shape = st.grid.empty() ? tr("%1 runs").arg(ran)
                                  : tr("%1 runs: %2 members × %3 grid points")
                                        .arg(ran)
                                        .arg(st.members)
                                        .arg(st.gridPoints());
  if (data_->result.cancelled) shape += tr(" (cancelled: %1 of %2 made)").arg(ran).arg(st.runs());
  title_->setText(tr("<b>Study results</b> · %1<br>%2 · OK in %3 of %4")
                      .arg(QString::fromStdString(st.name).toHtmlEscaped(), shape)
                      .arg(ok)
                      .arg(ran));
  window_button_->setEnabled(true);
  table_->showResults(st, results);
  const bool grid = !st.grid.empty();
  grid_label_->setVisible(grid);
  grid_box_->setVisible(grid);
  grid_box_->clear();
  for (long long g = 0; g < st.gridPoints(); ++g) {
    QStringList settings;
    for (const std::string& s : gridSettings(st, g)) settings << QString::fromStdString(s);
    const GridPassCount& c = data_->passes[static_cast<std::size_t>(g)];
    grid_box_->addItem(tr("%1 · OK %2/%3").arg(settings.join(", ")).arg(c.ok).arg(c.runs));
  }
  fitComboPopup(grid_box_);
  showMapPage(grid);
  if (grid) {
    heat_map_->showResults(st, results);
  } else {
    heat_map_->clearMap();
  }
  const long long worst = worstRun(results);
  grid_point_ = worst >= 0 ? worst / st.members : 0;
  showGridPoint();
}

void StudyResultsView::setGridPoint(long long grid_point) {
  if (!data_ || grid_point < 0 || grid_point >= data_->study.gridPoints()) return;
  if (grid_point == grid_point_ && nominal_) return;
  grid_point_ = grid_point;
  showGridPoint();
}

void StudyResultsView::showGridPoint() {
  const Study& st = data_->study;
  grid_box_->setCurrentIndex(static_cast<int>(grid_point_));
  fitComboPopup(grid_box_);
  heat_map_->setCurrentGridPoint(grid_point_);
  const double i_max_A = st.base.profile.drive.i_max_A;
  const double startup_s = st.base.profile.clinical.startup_s;
  error_chart_->showEnvelope(st, data_->result.envelope, grid_point_, i_max_A, startup_s);
  current_chart_->showEnvelope(st, data_->result.envelope, grid_point_, i_max_A, startup_s);
  const GridPassCount& c = data_->passes[static_cast<std::size_t>(grid_point_)];
  const double bin_s = static_cast<double>(st.stepsPerBin()) * st.base.run.dt_s;
  fan_note_->setText(tr("Band 5–95 %, line median of %1 runs%2; dashed: nominal run")
                         .arg(c.runs)
                         .arg(st.grid.empty() ? QString() : tr(" here")));
  fan_note_->setToolTip(
      tr("Per %L1 s bin, each run contributes its peak in the bin (signed), so a "
         "short current spike is not averaged away;\nthe band holds the middle "
         "90 % of the runs%2, the line is their median.\nThe dashed line is the "
         "nominal run (member 0: %3).\nThe error scale is fitted from %L4 s on (the "
         "start-up, which the verdict also leaves out, is clipped).")
          .arg(bin_s, 0, 'g', 3)
          .arg(st.grid.empty() ? QString() : tr(" at this grid point"))
          .arg(st.grid.empty() ? tr("the base scenario, unchanged")
                               : tr("the base scenario with these settings"))
          .arg(startup_s, 0, 'g', 3));
  scatter_->showResults(st, data_->samples, data_->result.results, grid_point_);
  startNominal();
}

void StudyResultsView::startNominal() {
  error_chart_->showNominal({});
  current_chart_->showNominal({});
  const Scenario scenario =
      memberScenario(data_->study, data_->samples, grid_point_ * data_->study.members);
  nominal_ = std::make_unique<NominalRun>(scenario, [this](QList<QPointF> e, QList<QPointF> i) {
    error_chart_->showNominal(std::move(e));
    current_chart_->showNominal(std::move(i));
    emit nominalShown();
  });
}

bool StudyResultsView::nominalReady() const {
  return nominal_ && nominal_->finished();
}

void StudyResultsView::openWindow() {
  if (!data_) return;
  if (!window_) {
    // A window of its own, but a child of this view (so of the main window): it goes with the
    // main window (MainWindow::closeEvent closes the windows it owns) and is deleted with it.
    window_ = new QWidget(this, Qt::Window);
    window_->setObjectName("studyResultsWindow");
    window_->setAttribute(Qt::WA_DeleteOnClose, false);
    auto* layout = new QVBoxLayout(window_);
    layout->setContentsMargins(8, 8, 8, 8);
    window_view_ = new StudyResultsView(window_);
    window_view_->window_button_->hide();
    layout->addWidget(window_view_);
    // Inside the screen, less room for the window manager's frame: at 720 px it ran past a
    // 700 px screen's bottom and cut the time axis of the lower chart.
    QSize size_px(1000, 720);
    if (const QScreen* screen = window()->screen())
      size_px = size_px.boundedTo(screen->availableGeometry().size() - QSize(16, 40));
    window_->resize(size_px);
  }
  window_->setWindowTitle(
      tr("Study results: %1 — KJO Sim").arg(QString::fromStdString(data_->study.name)));
  window_view_->showData(data_);
  window_view_->setGridPoint(grid_point_);
  window_view_->setStale(stale_);
  window_->show();
  window_->raise();
  window_->activateWindow();
}

}  // namespace kjosim::ui
