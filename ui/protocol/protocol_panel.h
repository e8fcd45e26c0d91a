// The Protocol tab: a therapy session built from exercises (engine/model/protocol.h). Blocks are
// added from the bundled exercises, the Exercise tab's exercise, a trajectory file or an OpenSim
// motion (MotionImportDialog), reordered and removed; the selected block's own fields (its
// visitFields: sets, reps, rest, speed and range progression) are spin boxes with the schema's
// ranges and units. "Run this protocol" makes Start run the protocol instead of the exercise.
//
// It is a view of the ScenarioModel like the other tabs: every edit writes the protocol into it
// (setProtocol) and emits edited() for the undo history (EditHistory::setProtocolPart); the
// problems of checkProtocol and of the model's check (its "protocol" ones) are shown under the
// field they name, the rest in the problem list. The session timeline and the preview of the
// expanded reference follow every edit; the per-block results of a run sit beside the preview.
//
// UI thread only.
#pragma once

#include <QHash>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>

#include <vector>
#include "engine/io/io.h"
#include "engine/model/protocol.h"
#include "engine/run/metrics.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QMenu;
class QPushButton;
class QTabWidget;
class QToolButton;

namespace kjosim::ui {

class ProtocolPreview;
class ProtocolResults;
class ProtocolTimeline;
class SuggestionList;
class ScenarioModel;

class ProtocolPanel : public QWidget {
  Q_OBJECT

 public:
  ProtocolPanel(ScenarioModel* model, const ProfileDirs& dirs, QWidget* parent = nullptr);

  /// The protocol Start runs (nullopt: "Run this protocol" is off).
  std::optional<ProtocolSpec> protocol() const;
  /// Shows `protocol` (nullopt: off, the blocks kept) and writes it into the model; emits no
  /// edit (undo, redo and opened files call it).
  void setProtocol(const std::optional<ProtocolSpec>& protocol);
  const ProtocolSpec& spec() const { return spec_; }
  /// Adds a block of `exercise` after the selected one (ref: its bundled name or file, "" inline)
  /// and selects it; turns the protocol on. One edit.
  void addBlock(const TrajectorySpec& exercise, const std::string& ref);
  /// While a run goes on, nothing is edited.
  void setEditable(bool editable);
  /// The plan of the protocol shown (null when it does not expand).
  std::shared_ptr<const ProtocolPlan> plan() const { return plan_; }

  // --- the widgets (tests drive them) ---
  QCheckBox* useBox() const { return use_; }
  QLineEdit* nameEdit() const { return name_; }
  QListWidget* blockList() const { return blocks_; }
  QToolButton* addButton() const { return add_; }
  QMenu* addMenu() const { return add_menu_; }
  QPushButton* removeButton() const { return remove_; }
  QPushButton* upButton() const { return up_; }
  QPushButton* downButton() const { return down_; }
  QToolButton* bundledButton() const { return bundled_; }
  /// The editor of a block field by its key ("sets", "reps", "rest_s", ...): a QSpinBox,
  /// QDoubleSpinBox, QComboBox or QLineEdit.
  QWidget* fieldEditor(const QString& key) const { return editors_.value(key); }
  /// The problem shown under a block field ("" when none).
  QString fieldMessage(const QString& key) const;
  /// Problems not shown under a field of the selected block, one a line.
  QString problemsText() const;
  ProtocolTimeline* timeline() const { return timeline_; }
  ProtocolPreview* preview() const { return preview_; }
  ProtocolResults* results() const { return results_; }
  /// The "Results per block" page: the table, and under it what to do next for the selected
  /// block (showBlockSuggestions).
  QWidget* resultsPage() const { return results_page_; }
  SuggestionList* blockSuggestions() const { return block_suggestions_; }
  QTabWidget* lowerTabs() const { return lower_; }

  /// Under the results, the suggestions for block `block`'s reasons (its verdict in `blocks`),
  /// computed for `setup` (the setup now: their edits are of that block); hidden for a block
  /// not run, one with an OK verdict, or block -1.
  void showBlockSuggestions(int block, const std::vector<BlockMetrics>& blocks,
                            const Scenario& setup);

 signals:
  /// An edit: `field` is "protocol.blocks[i].KEY" for a field typed into, "" for a complete
  /// change (EditHistory::protocolEdited).
  void edited(const QString& field);
  /// A field was left (Enter, focus out): the next keystrokes are a new undo step.
  void fieldFinished();
  void message(const QString& text);
  /// File > Open protocol with this bundled file.
  void bundledRequested(const QString& path);

 private:
  void buildBlockFields(QWidget* box);
  void fillAddMenu();
  void addFromFile();
  void addFromMotion();
  void removeBlock();
  void moveBlock(int by);
  void onFieldChanged(const QString& key);
  void showBlock(int index);  // the fields of block `index` (-1: none)
  void refreshList();
  void commit(const QString& field);  // model, plan, problems; then edited(field)
  void refreshPlan();
  void showProblems();
  int selected() const;

  ScenarioModel* model_;
  ProfileDirs dirs_;
  ProtocolSpec spec_;
  bool on_ = false;
  bool showing_ = false;  // writing the widgets: not edits
  bool editable_ = true;
  std::shared_ptr<const ProtocolPlan> plan_;
  FieldProblems own_problems_;  // checkProtocol's

  QCheckBox* use_ = nullptr;
  QLineEdit* name_ = nullptr;
  QToolButton* bundled_ = nullptr;
  QListWidget* blocks_ = nullptr;
  QToolButton* add_ = nullptr;
  QMenu* add_menu_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* up_ = nullptr;
  QPushButton* down_ = nullptr;
  QWidget* fields_box_ = nullptr;
  QHash<QString, QWidget*> editors_;
  QHash<QString, QLabel*> messages_;
  QLabel* problems_ = nullptr;
  ProtocolTimeline* timeline_ = nullptr;
  QTabWidget* lower_ = nullptr;
  ProtocolPreview* preview_ = nullptr;
  ProtocolResults* results_ = nullptr;
  QWidget* results_page_ = nullptr;
  QLabel* block_suggestions_head_ = nullptr;
  QWidget* block_suggestions_box_ = nullptr;
  SuggestionList* block_suggestions_ = nullptr;
};

}  // namespace kjosim::ui
