#include "ui/protocol/protocol_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <limits>

#include "engine/schema/schema.h"
#include "ui/protocol/motion_import_dialog.h"
#include "ui/protocol/protocol_files.h"
#include "ui/protocol/protocol_preview.h"
#include "ui/protocol/protocol_results.h"
#include "ui/protocol/protocol_timeline.h"
#include "ui/protocol/protocol_words.h"
#include "ui/run/suggestion_list.h"
#include "ui/setup/profile_store.h"
#include "ui/setup/scenario_model.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/problem_words.h"

namespace kjosim::ui {

namespace {
const FieldIndex<ProtocolBlock>& blockIndex() {
  return FieldIndex<ProtocolBlock>::get();
}
QString blockPath(int block, const QString& key) {
  return QString("blocks[%1].%2").arg(block).arg(key);
}
std::string_view helpOf(const FieldEntry& e) {
  return e.kind == FieldKind::Integer  ? e.integer.help
         : e.kind == FieldKind::Number ? e.number.help
                                       : std::string_view{};
}
/// "blocks[0].range_max_deg: rule (got value)", the rule in the window's language.
QString problemLine(const FieldProblem& p) {
  const QString rule = ruleInWords(QString::fromStdString(p.message()));
  return p.path.empty() ? rule : QString::fromStdString(p.path) + ": " + rule;
}
}  // namespace

ProtocolPanel::ProtocolPanel(ScenarioModel* model, const ProfileDirs& dirs, QWidget* parent)
    : QWidget(parent), model_(model), dirs_(dirs) {
  setObjectName("protocolPanel");
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  outer->addWidget(scroll);
  auto* body = new QWidget(scroll);
  scroll->setWidget(body);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(8, 6, 8, 6);
  layout->setSpacing(5);

  // One row: on/off, the protocol's name, the bundled ones (the tab's title is the tab itself:
  // at 1024x700 every line here is taken from the preview).
  auto* head = new QHBoxLayout();
  use_ = new QCheckBox(tr("Run this protocol"), body);
  use_->setObjectName("protocolUse");
  use_->setToolTip(tr("Start runs the whole session instead of the Exercise tab's exercise"));
  head->addWidget(use_);
  name_ = new QLineEdit(spec_.name.c_str(), body);
  name_->setObjectName("protocolName");
  name_->setToolTip(tr("The protocol's name (in its file, the report and the results)"));
  head->addWidget(name_, 1);
  bundled_ = new QToolButton(body);
  bundled_->setText(tr("Bundled"));
  bundled_->setToolTip(tr("Open a bundled protocol (File > Open protocol… opens any)"));
  bundled_->setPopupMode(QToolButton::InstantPopup);
  auto* bundled_menu = new QMenu(bundled_);
  for (const BundledProtocol& b : bundledProtocols(dirs_)) {
    bundled_menu->addAction(b.name, this, [this, path = b.path] { emit bundledRequested(path); });
  }
  if (bundled_menu->isEmpty()) bundled_menu->addAction(tr("(none found)"))->setEnabled(false);
  bundled_->setMenu(bundled_menu);
  head->addWidget(bundled_);
  layout->addLayout(head);

  // Blocks: the list and what edits it.
  blocks_ = new QListWidget(body);
  blocks_->setObjectName("protocolBlocks");
  blocks_->setMinimumHeight(56);
  blocks_->setMaximumHeight(70);
  blocks_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  blocks_->setTextElideMode(Qt::ElideRight);
  layout->addWidget(blocks_);
  auto* buttons = new QHBoxLayout();
  add_ = new QToolButton(body);
  add_->setObjectName("protocolAdd");
  add_->setText(tr("Add block"));
  add_->setToolTip(
      tr("Adds the Exercise tab's exercise; the arrow offers the bundled exercises, "
         "a trajectory file and an OpenSim motion"));
  add_->setPopupMode(QToolButton::MenuButtonPopup);
  add_menu_ = new QMenu(add_);
  add_->setMenu(add_menu_);
  fillAddMenu();
  connect(add_, &QToolButton::clicked, this, [this] {
    addBlock(model_->edited().trajectory, {});  // the Exercise tab's exercise, inline
  });
  remove_ = new QPushButton(tr("Remove"), body);
  remove_->setObjectName("protocolRemove");
  remove_->setToolTip(tr("Remove the selected block from the protocol"));
  up_ = new QPushButton(QString::fromUtf8("▲"), body);
  up_->setToolTip(tr("Move the block earlier"));
  down_ = new QPushButton(QString::fromUtf8("▼"), body);
  down_->setToolTip(tr("Move the block later"));
  for (QPushButton* b : {up_, down_}) b->setFixedWidth(32);
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  buttons->addWidget(up_);
  buttons->addWidget(down_);
  layout->addLayout(buttons);
  connect(remove_, &QPushButton::clicked, this, &ProtocolPanel::removeBlock);
  connect(up_, &QPushButton::clicked, this, [this] { moveBlock(-1); });
  connect(down_, &QPushButton::clicked, this, [this] { moveBlock(+1); });

  fields_box_ = new QWidget(body);
  buildBlockFields(fields_box_);
  layout->addWidget(fields_box_);
  problems_ = new QLabel(body);
  problems_->setObjectName("protocolProblems");
  problems_->setWordWrap(true);
  problems_->setStyleSheet("color: #B03A00;");
  problems_->hide();
  layout->addWidget(problems_);

  timeline_ = new ProtocolTimeline(body);
  layout->addWidget(timeline_);
  lower_ = new QTabWidget(body);
  preview_ = new ProtocolPreview(lower_);
  // The results page: the table, and under it what to do next for the selected block. No
  // scroll area of its own: the page grows and the tab's scroll area shows it (a scroll area
  // inside the scrolling tab left the list a 70 px slit at 1024x700).
  results_page_ = new QWidget(lower_);
  auto* results_layout = new QVBoxLayout(results_page_);
  results_layout->setContentsMargins(0, 0, 0, 0);
  results_ = new ProtocolResults(results_page_);
  results_layout->addWidget(results_, 1);
  block_suggestions_box_ = new QWidget(results_page_);
  auto* suggestions_layout = new QVBoxLayout(block_suggestions_box_);
  suggestions_layout->setContentsMargins(0, 4, 0, 0);
  block_suggestions_head_ = new QLabel(block_suggestions_box_);
  block_suggestions_head_->setObjectName("blockSuggestionsHead");
  block_suggestions_head_->setWordWrap(true);
  block_suggestions_head_->setStyleSheet("font-weight: bold;");
  block_suggestions_ = new SuggestionList(block_suggestions_box_);
  block_suggestions_->setObjectName("blockSuggestions");
  suggestions_layout->addWidget(block_suggestions_head_);
  suggestions_layout->addWidget(block_suggestions_);
  block_suggestions_box_->hide();
  results_layout->addWidget(block_suggestions_box_);
  lower_->addTab(preview_, tr("Preview"));
  lower_->addTab(results_page_, tr("Results per block"));
  lower_->setMinimumHeight(180);
  layout->addWidget(lower_, 1);

  connect(use_, &QCheckBox::toggled, this, [this](bool on) {
    if (showing_) return;
    on_ = on;
    commit({});
  });
  connect(name_, &QLineEdit::textEdited, this, [this](const QString& text) {
    spec_.name = text.toStdString();
    commit("protocol.name");
  });
  connect(name_, &QLineEdit::editingFinished, this, &ProtocolPanel::fieldFinished);
  connect(blocks_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!showing_) showBlock(row);
  });
  connect(timeline_, &ProtocolTimeline::blockClicked, this,
          [this](int b) { blocks_->setCurrentRow(b); });
  connect(model_, &ScenarioModel::problemsChanged, this, &ProtocolPanel::showProblems);
  refreshList();
  refreshPlan();
}

void ProtocolPanel::buildBlockFields(QWidget* box) {
  // Two fields a row (label, editor; the problem under each) from the block's visitFields.
  auto* grid = new QGridLayout(box);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(6);
  grid->setVerticalSpacing(1);
  int slot = 0;
  for (const FieldEntry& e : blockIndex().entries()) {
    const QString key = QString::fromStdString(e.path);
    QWidget* editor = nullptr;
    if (e.kind == FieldKind::Integer) {
      auto* spin = new QSpinBox(box);
      spin->setRange(static_cast<int>(std::max<long long>(e.integer.min, -1000000)),
                     static_cast<int>(std::min<long long>(e.integer.max, 1000000)));
      connect(spin, &QSpinBox::valueChanged, this, [this, key] { onFieldChanged(key); });
      connect(spin, &QSpinBox::editingFinished, this, &ProtocolPanel::fieldFinished);
      editor = spin;
    } else if (e.kind == FieldKind::Number) {
      auto* spin = new QDoubleSpinBox(box);
      spin->setDecimals(1);
      spin->setRange(e.number.min, std::min(e.number.max, 1e6));
      const QString unit = prettyUnit(e.number.unit);
      if (!unit.isEmpty()) spin->setSuffix((unit == QString::fromUtf8("°") ? "" : " ") + unit);
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, key] { onFieldChanged(key); });
      connect(spin, &QDoubleSpinBox::editingFinished, this, &ProtocolPanel::fieldFinished);
      editor = spin;
    } else if (e.kind == FieldKind::Choice) {
      auto* combo = new QComboBox(box);
      for (std::string_view o : e.options) {
        const QString token = QString::fromUtf8(o.data(), static_cast<int>(o.size()));
        combo->addItem(choiceLabel(key, token), token);
      }
      connect(combo, &QComboBox::activated, this, [this, key] {
        onFieldChanged(key);
        emit fieldFinished();
      });
      editor = combo;
    } else if (e.kind == FieldKind::Text) {
      auto* line = new QLineEdit(box);
      connect(line, &QLineEdit::textEdited, this, [this, key] { onFieldChanged(key); });
      connect(line, &QLineEdit::editingFinished, this, &ProtocolPanel::fieldFinished);
      editor = line;
    } else {
      continue;  // the block has no other kinds
    }
    editor->setObjectName("protocolField_" + key);
    // The engine's help, in the window's language; the name and the rest choice have none that
    // reads well (the choice's lists its tokens), so theirs are written here.
    QString tip = fieldText(helpOf(e));
    if (key == "name")
      tip = tr("Shown in the timeline and the results; empty: the exercise's name");
    if (key == "rest")
      tip =
          tr("Between two sets: hold the last angle, or move to the profile's rest angle and hold");
    editor->setToolTip(tip);
    // The column's width, not the widest value's (3600.0 s), so two fields fit a row at 1024 px.
    editor->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    editor->setMinimumWidth(64);
    editors_.insert(key, editor);
    auto* label = new QLabel(fieldLabel(key, "protocol."), box);
    label->setBuddy(editor);
    auto* message = new QLabel(box);
    message->setWordWrap(true);
    message->setStyleSheet("color: #B03A00; font-size: 8pt;");
    message->hide();
    messages_.insert(key, message);
    const bool wide = e.kind == FieldKind::Text;  // the name takes a whole row
    if (wide && slot % 2 == 1) ++slot;
    const int row = (slot / 2) * 2, col = (slot % 2) * 2;
    grid->addWidget(label, row, col);
    grid->addWidget(editor, row, col + 1, 1, wide ? 3 : 1);
    grid->addWidget(message, row + 1, col, 1, wide ? 4 : 2);
    slot += wide ? 2 : 1;
  }
  grid->setColumnStretch(1, 1);
  grid->setColumnStretch(3, 1);
}

void ProtocolPanel::fillAddMenu() {
  QMenu* bundled = add_menu_->addMenu(tr("Bundled exercise"));
  for (const BundledTrajectory& t : bundledTrajectories(dirs_)) {
    if (!t.spec) continue;
    // A bundled exercise is named in the protocol file by its file's base name.
    bundled->addAction(
        t.name, this,
        [this, s = *t.spec, ref = QFileInfo(t.path).completeBaseName().toStdString()] {
          addBlock(s, ref);
        });
  }
  add_menu_->addAction(tr("The Exercise tab's exercise"), this,
                       [this] { addBlock(model_->edited().trajectory, {}); });
  add_menu_->addAction(tr("Trajectory file (JSON or CSV)…"), this, &ProtocolPanel::addFromFile);
  add_menu_->addAction(tr("OpenSim motion (.mot, .sto)…"), this, &ProtocolPanel::addFromMotion);
}

void ProtocolPanel::addFromFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Add an exercise"), QString(),
                                                    tr("Exercises (*.json *.csv);;All files (*)"));
  if (path.isEmpty()) return;
  Problems problems;
  std::optional<TrajectorySpec> spec;
  if (path.endsWith(".csv", Qt::CaseInsensitive)) {
    if (const auto text = readTextFile(path.toStdString(), problems))
      spec = parseTrajectoryCsv(*text, path.toStdString(), problems);
    if (spec) spec->name = QFileInfo(path).completeBaseName().toStdString();
  } else {
    spec = loadTrajectory(path.toStdString(), problems);
  }
  if (!spec) {
    emit message(tr("Not added: %1")
                     .arg(problems.empty() ? path : QString::fromStdString(problems[0].str())));
    return;
  }
  addBlock(*spec, path.toStdString());
}

void ProtocolPanel::addFromMotion() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Import an OpenSim motion"), QString(),
                                   tr("OpenSim motion (*.mot *.sto);;All files (*)"));
  if (path.isEmpty()) return;
  MotionImportDialog dialog(path, this);
  if (dialog.exec() != QDialog::Accepted || !dialog.imported()) return;
  TrajectorySpec spec = dialog.imported()->spec;
  if (spec.name.empty()) spec.name = QFileInfo(path).completeBaseName().toStdString();
  addBlock(spec, {});  // inline: the column and the sign change are in the samples
  QStringList notes;
  for (const std::string& n : dialog.imported()->notes) notes << QString::fromStdString(n);
  emit message(tr("Imported %1: %2").arg(QFileInfo(path).fileName(), notes.join("; ")));
}

void ProtocolPanel::addBlock(const TrajectorySpec& exercise, const std::string& ref) {
  ProtocolBlock block;
  block.exercise = exercise;
  block.exercise_ref = ref;
  block.name = exercise.name;
  const int at = selected() + 1;
  spec_.blocks.insert(spec_.blocks.begin() + at, block);
  on_ = true;
  refreshList();
  blocks_->setCurrentRow(at);
  commit({});
}

void ProtocolPanel::removeBlock() {
  const int i = selected();
  if (i < 0) return;
  spec_.blocks.erase(spec_.blocks.begin() + i);
  refreshList();
  blocks_->setCurrentRow(std::min(i, static_cast<int>(spec_.blocks.size()) - 1));
  commit({});
}

void ProtocolPanel::moveBlock(int by) {
  const int i = selected(), j = i + by;
  if (i < 0 || j < 0 || j >= static_cast<int>(spec_.blocks.size())) return;
  std::swap(spec_.blocks[static_cast<std::size_t>(i)], spec_.blocks[static_cast<std::size_t>(j)]);
  refreshList();
  blocks_->setCurrentRow(j);
  commit({});
}

int ProtocolPanel::selected() const {
  const int row = blocks_->currentRow();
  return row >= 0 && row < static_cast<int>(spec_.blocks.size()) ? row : -1;
}

void ProtocolPanel::onFieldChanged(const QString& key) {
  if (showing_) return;
  const int i = selected();
  const FieldEntry* e = blockIndex().find(key.toStdString());
  if (i < 0 || !e) return;
  QWidget* w = editors_.value(key);
  QString text;
  if (auto* s = qobject_cast<QSpinBox*>(w)) text = QString::number(s->value());
  if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) text = QString::number(d->value(), 'g', 12);
  if (auto* c = qobject_cast<QComboBox*>(w)) text = c->currentData().toString();
  if (auto* l = qobject_cast<QLineEdit*>(w)) text = l->text();
  ProtocolBlock& block = spec_.blocks[static_cast<std::size_t>(i)];
  const std::string why = blockIndex().setText(block, *e, text.toStdString());
  if (!why.empty()) emit message(fieldLabel(key, "protocol.") + ": " + QString::fromStdString(why));
  const QSignalBlocker quiet(blocks_);
  blocks_->item(i)->setText(QString("%1  %2 — %3")
                                .arg(i + 1)
                                .arg(QString::fromStdString(block.name))
                                .arg(blockSummary(block)));
  commit("protocol." + blockPath(i, key));
}

void ProtocolPanel::showBlock(int index) {
  showing_ = true;
  const bool has = index >= 0 && index < static_cast<int>(spec_.blocks.size());
  fields_box_->setEnabled(has && on_ && editable_);
  if (has) {
    const ProtocolBlock& block = spec_.blocks[static_cast<std::size_t>(index)];
    for (const FieldEntry& e : blockIndex().entries()) {
      QWidget* w = editors_.value(QString::fromStdString(e.path));
      const QString text = QString::fromStdString(blockIndex().text(block, e));
      if (auto* s = qobject_cast<QSpinBox*>(w)) s->setValue(text.toInt());
      if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) d->setValue(text.toDouble());
      if (auto* c = qobject_cast<QComboBox*>(w)) c->setCurrentIndex(c->findData(text));
      if (auto* l = qobject_cast<QLineEdit*>(w)) l->setText(text);
    }
  }
  timeline_->setSelectedBlock(has ? index : -1);
  showing_ = false;
  showProblems();
}

void ProtocolPanel::refreshList() {
  showing_ = true;
  const int keep = blocks_->currentRow();
  blocks_->clear();
  for (std::size_t i = 0; i < spec_.blocks.size(); ++i) {
    const ProtocolBlock& b = spec_.blocks[i];
    blocks_->addItem(QString("%1  %2 — %3")
                         .arg(i + 1)
                         .arg(QString::fromStdString(b.name.empty() ? b.exercise.name : b.name))
                         .arg(blockSummary(b)));
  }
  blocks_->setCurrentRow(std::min(keep, blocks_->count() - 1));
  showing_ = false;
  const bool edit = on_ && editable_;
  blocks_->setEnabled(edit);
  remove_->setEnabled(edit && selected() >= 0);
  up_->setEnabled(edit && selected() > 0);
  down_->setEnabled(edit && selected() >= 0 && selected() + 1 < blocks_->count());
  name_->setEnabled(edit);
  add_->setEnabled(editable_);
  bundled_->setEnabled(editable_);
  use_->setEnabled(editable_);
  showBlock(selected());
}

std::optional<ProtocolSpec> ProtocolPanel::protocol() const {
  return on_ ? std::optional<ProtocolSpec>(spec_) : std::nullopt;
}

void ProtocolPanel::setProtocol(const std::optional<ProtocolSpec>& protocol) {
  showing_ = true;
  on_ = protocol.has_value();
  if (protocol) spec_ = *protocol;
  use_->setChecked(on_);
  name_->setText(QString::fromStdString(spec_.name));
  name_->setCursorPosition(0);  // the name's start, not its end, when it is longer than the field
  showing_ = false;
  refreshList();
  if (blocks_->currentRow() < 0 && blocks_->count() > 0) blocks_->setCurrentRow(0);
  model_->setProtocol(this->protocol());
  refreshPlan();
}

void ProtocolPanel::setEditable(bool editable) {
  editable_ = editable;
  refreshList();
}

void ProtocolPanel::commit(const QString& field) {
  {
    const QSignalBlocker quiet(use_);
    use_->setChecked(on_);
  }
  refreshList();
  model_->setProtocol(protocol());
  refreshPlan();
  emit edited(field);
}

void ProtocolPanel::refreshPlan() {
  const Profile& profile = model_->edited().profile;
  own_problems_ = spec_.blocks.empty() ? FieldProblems{} : checkProtocol(spec_, profile);
  plan_.reset();
  QString why = tr("Add a block: the Exercise tab's exercise, a bundled one, a file or a motion");
  if (!spec_.blocks.empty() && own_problems_.empty()) {
    plan_ = std::make_shared<const ProtocolPlan>(expandProtocol(spec_, profile));
  } else if (!spec_.blocks.empty()) {
    why = tr("Fix the problems above to see the session");
  }
  timeline_->setPlan(plan_, why);
  preview_->setPlan(plan_);
  showProblems();
}

QString ProtocolPanel::fieldMessage(const QString& key) const {
  const QLabel* m = messages_.value(key);
  return m && m->isVisible() ? m->text() : (m ? m->text() : QString());
}

QString ProtocolPanel::problemsText() const {
  return problems_->text();
}

void ProtocolPanel::showProblems() {
  // checkProtocol's problems first, then the model's own "protocol" ones not already there.
  FieldProblems all = own_problems_;
  if (on_) {
    for (const FieldProblem& p : model_->inlineProblems().protocol) {
      if (std::find_if(all.begin(), all.end(), [&](const FieldProblem& q) {
            return q.path == p.path && q.rule == p.rule;
          }) == all.end())
        all.push_back(p);
    }
  }
  for (QLabel* m : messages_) {
    m->clear();
    m->hide();
  }
  QStringList rest;
  const int i = selected();
  for (const FieldProblem& p : all) {
    const QString path = QString::fromStdString(p.path);
    const QString prefix = QString("blocks[%1].").arg(i);
    QLabel* m =
        i >= 0 && path.startsWith(prefix) ? messages_.value(path.mid(prefix.size())) : nullptr;
    if (m && m->text().isEmpty()) {
      m->setText(ruleInWords(QString::fromStdString(p.message())));
      m->show();
    } else {
      rest << problemLine(p);
    }
  }
  problems_->setText(rest.join("\n"));
  problems_->setVisible(!rest.isEmpty());
}

void ProtocolPanel::showBlockSuggestions(int block, const std::vector<BlockMetrics>& blocks,
                                         const Scenario& setup) {
  const bool known = block >= 0 && block < static_cast<int>(blocks.size());
  const BlockMetrics* b = known ? &blocks[static_cast<std::size_t>(block)] : nullptr;
  if (!b || !b->whole.ran || b->whole.metrics.verdict.reasons.empty()) {
    block_suggestions_box_->hide();
    return;
  }
  block_suggestions_head_->setText(
      tr("What to do next for block %1 (%2)").arg(block + 1).arg(QString::fromStdString(b->name)));
  block_suggestions_->setVerdict(b->whole.metrics.verdict, setup);
  block_suggestions_box_->show();
}

}  // namespace kjosim::ui
