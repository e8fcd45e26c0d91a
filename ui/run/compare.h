// Compare: reruns the main run's profile and trajectory with another controller or switching
// function, headless, and hands back its chart history and metrics for an overlay and the
// side-by-side table. Two buttons check two of the paper's claims (fractional vs integer order;
// with vs without chattering avoidance) on the runs at hand, and the panel states each verdict
// under the table in the words of docs/paper-claims.md (engine/paper/paper.h).
//
// CompareRunner runs one job at a time as a BackgroundJob (worker_mailbox.h): the RunHistory is
// built on the job's thread at nice +5, which never calls into Qt; finished() is emitted on the
// UI thread. Its methods are for the UI thread; destruction cancels and joins, and no signal
// follows it.
// ComparePanel is a UI-thread widget; its controller choices and labels come from the table of
// control laws (engine/control/control_law.h).
#pragma once

#include <QList>
#include <QObject>
#include <QString>
#include <QWidget>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "engine/run/simulator.h"
#include "ui/run/run_history.h"
#include "ui/widgets/worker_mailbox.h"

class QComboBox;
class QLabel;
class QPushButton;
class QScrollArea;
class QTableWidget;

namespace kjosim::ui {

struct CompareResult {
  QString label;
  std::shared_ptr<RunHistory> history;
  RunMetrics metrics;
  std::optional<Fault> fault;
  QString error;  // the scenario could not run
};

/// "ITSMC, pseudo-sign" style label of a controller choice: the law's label, then the switching
/// function and ", ext." for the extended regressor where the law uses them ("PD + gravity
/// comp." alone for a law without either).
QString controllerLabel(const ControllerParams& params);

class CompareRunner : public QObject {
  Q_OBJECT
  /// What the job hands over: engine types and std::string only (no Qt on the job's thread).
  struct Outcome {
    std::shared_ptr<RunHistory> history;
    RunMetrics metrics;
    std::optional<Fault> fault;
    std::string error;  // the scenario could not run
  };
  using Job = BackgroundJob<Nothing, Outcome>;

 public:
  explicit CompareRunner(QObject* parent = nullptr);
  ~CompareRunner() override;

  /// How often the UI thread looks into the mailbox while a job exists.
  static constexpr std::chrono::milliseconds kPollInterval = Job::kPollInterval;

  /// Runs `scenario` (must have a fixed duration) in the background. False if one is running.
  bool run(const Scenario& scenario, const QString& label);
  /// True from run() until finished() is emitted (on the UI thread).
  bool busy() const { return job_.busy(); }
  /// The result of the finished job (once).
  std::optional<CompareResult> take();

 signals:
  /// Emitted on the UI thread once the job's result is ready for take().
  void finished();

 private:
  void deliver(Outcome done);  // UI thread (the job's outcome): becomes the result; finished()
  QString label_;              // of the running job
  std::optional<CompareResult> result_;  // UI thread only
  Job job_;
};

class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ComparePanel(QWidget* parent = nullptr);
  /// Columns of the metrics table: the main run first, then each comparison.
  void setColumns(const QList<QPair<QString, RunMetrics>>& columns);
  void setBusy(bool busy, const QString& note = {});
  QTableWidget* table() const { return table_; }
  QPushButton* fractionalVsIntegerButton() const { return fractional_vs_integer_; }
  QPushButton* chatteringButton() const { return chattering_; }
  /// Any other controller (one item per law of the table), its switching function, Add.
  QComboBox* controllerChoice() const { return type_; }
  QComboBox* switchingChoice() const { return switching_; }
  QPushButton* addButton() const { return add_; }
  /// The note beside Add and Clear ("Start the main run first."), in two lines at most.
  QLabel* note() const { return note_; }
  /// The verdicts on the paper's claims for the runs in the table (hidden when none applies).
  QLabel* claimVerdicts() const { return claim_verdicts_; }

 signals:
  void compareRequested(kjosim::ControllerType type, kjosim::SwitchingFunction switching);
  void clearRequested();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fitNote();  // the note in its two lines at the label's width, the second elided
  QComboBox* type_ = nullptr;
  QComboBox* switching_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* fractional_vs_integer_ = nullptr;
  QPushButton* chattering_ = nullptr;
  QPushButton* clear_ = nullptr;
  QLabel* note_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* claim_verdicts_ = nullptr;
  QScrollArea* claims_scroll_ = nullptr;  // holds claim_verdicts_
  void showClaimVerdicts(const QList<QPair<QString, RunMetrics>>& columns);
};

}  // namespace kjosim::ui
