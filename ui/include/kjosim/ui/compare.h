// Compare: reruns the main run's profile and trajectory with another controller or switching
// function, headless, and hands back its chart history and metrics for an overlay and the
// side-by-side table. Two buttons check two of the paper's claims (fractional vs integer order;
// with vs without chattering avoidance) on the runs at hand, and the panel states each verdict
// under the table in the words of docs/paper-claims.md (kjosim/paper.h).
//
// CompareRunner owns one std::thread per job; it builds the RunHistory there and hands it over
// through a queued finished() signal. Its methods are for the UI thread; destruction cancels
// and joins. ComparePanel is a UI-thread widget; its controller choices and labels come from the
// table of control laws (kjosim/control_law.h).
#pragma once

#include <QList>
#include <QObject>
#include <QString>
#include <QWidget>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "kjosim/simulator.h"
#include "kjosim/ui/run_history.h"

class QComboBox;
class QLabel;
class QPushButton;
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
/// function and ", ext." for the extended regressor where the law uses them (the label alone
/// for a law without either).
QString controllerLabel(const ControllerParams& params);

class CompareRunner : public QObject {
  Q_OBJECT

 public:
  explicit CompareRunner(QObject* parent = nullptr);
  ~CompareRunner() override;

  /// Runs `scenario` (must have a fixed duration) in the background. False if one is running.
  bool run(const Scenario& scenario, const QString& label);
  bool busy() const { return busy_.load(); }
  /// The result of the finished job (once).
  std::optional<CompareResult> take();

 signals:
  void finished();

 private:
  void join();
  std::thread thread_;
  std::atomic<bool> busy_{false};
  std::atomic<bool> cancel_{false};
  std::mutex mutex_;
  std::optional<CompareResult> result_;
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
  /// "Or choose": the controller (one item per law of the table), its switching function, Add.
  QComboBox* controllerChoice() const { return type_; }
  QComboBox* switchingChoice() const { return switching_; }
  QPushButton* addButton() const { return add_; }
  /// The verdicts on the paper's claims for the runs in the table (hidden when none applies).
  QLabel* claimVerdicts() const { return claim_verdicts_; }

 signals:
  void compareRequested(kjosim::ControllerType type, kjosim::SwitchingFunction switching);
  void clearRequested();

 private:
  QComboBox* type_ = nullptr;
  QComboBox* switching_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* fractional_vs_integer_ = nullptr;
  QPushButton* chattering_ = nullptr;
  QPushButton* clear_ = nullptr;
  QLabel* note_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* claim_verdicts_ = nullptr;
  void showClaimVerdicts(const QList<QPair<QString, RunMetrics>>& columns);
};

}  // namespace kjosim::ui
