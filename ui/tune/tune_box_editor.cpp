#include "ui/tune/tune_box_editor.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <cmath>

#include "engine/schema/schema.h"
#include "ui/widgets/labels.h"

namespace kjosim::ui {

namespace {

QString number(double v) {
  return localNumber(v, 'g', 6);
}
/// The "now" column: the Controller tab's value to 4 significant digits with its unit (the
/// bounds, typed, keep 6).
QString nowText(double v, const QString& unit) {
  return localNumber(v, 'g', 4) + (unit.isEmpty() ? "" : " " + unit);
}

/// A typed bound: a decimal comma accepted (as in every form of the GUI).
bool parseBound(const QString& text, double* out) {
  QString t = text.trimmed();
  t.replace(',', '.');
  bool ok = false;
  const double v = t.toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

bool controllerNumber(const ControllerParams& params, const std::string& key, double* value,
                      std::string* unit) {
  const FieldIndex<ControllerParams>& index = FieldIndex<ControllerParams>::get();
  const FieldEntry* e = index.find(key);
  if (!e || e->kind != FieldKind::Number) return false;
  if (value) *value = index.number(params, *e).value_or(0.0);
  if (unit) *unit = std::string(e->number.unit);
  return true;
}

TuneBoxEditor::TuneBoxEditor(QWidget* parent) : QWidget(parent) {
  setObjectName("tuneBox");
  grid_ = new QGridLayout(this);
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setHorizontalSpacing(6);
  grid_->setVerticalSpacing(3);
  grid_->setColumnStretch(1, 1);  // the words wrap; the numbers keep their width
}

void TuneBoxEditor::clearRows() {
  while (QLayoutItem* item = grid_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  rows_.clear();
}

void TuneBoxEditor::showLaw(const ControllerParams& params, bool force) {
  if (built_ && params.type == type_) {
    if (force) {  // a reset: the same rows, their defaults
      for (Row& row : rows_) {
        row.tuned->setChecked(true);
        row.low->setText(number(row.defaults.low));
        row.high->setText(number(row.defaults.high));
      }
      emit edited();
    }
    showCurrent(params);
    return;
  }
  clearRows();
  type_ = params.type;
  built_ = true;
  int r = 0;
  const char* heads[] = {QT_TR_NOOP("Tuned"), QT_TR_NOOP("now"), QT_TR_NOOP("low"),
                         QT_TR_NOOP("high"), QT_TR_NOOP("scale")};
  for (int c = 0; c < 5; ++c) {
    auto* head = new QLabel(tr(heads[c]), this);
    head->setObjectName("hint");
    grid_->addWidget(head, r, c == 0 ? 0 : c + 1, 1, c == 0 ? 2 : 1);
  }
  ++r;
  for (const TuneParameter& p : defaultTuneBox(type_)) {
    Row row;
    row.defaults = p;
    const QString key = QString::fromStdString(p.key);
    row.label = fieldLabel(key);
    std::string unit;
    controllerNumber(params, p.key, nullptr, &unit);
    row.unit = prettyUnit(unit);
    row.tuned = new QCheckBox(this);
    row.tuned->setObjectName("tuned_" + key);
    row.tuned->setAccessibleName(row.label);
    row.words = new QLabel(row.label, this);
    row.words->setWordWrap(true);
    row.words->setBuddy(row.tuned);
    row.tuned->setChecked(true);
    row.tuned->setToolTip(tr("Ticked: the tuner searches %1 between low and high. Unticked: it "
                             "keeps the value the Controller tab has now.")
                              .arg(row.label));
    row.now = new QLabel(this);
    // As wide as any value it may show (4 significant digits), so Apply's tuned values do not
    // widen the column and rewrap the names beside it into 3-4 lines (issue 23 item 8).
    row.now->setMinimumWidth(
        row.now->fontMetrics().horizontalAdvance(nowText(-0.0001234, row.unit)));
    row.low = new QLineEdit(number(p.low), this);
    row.low->setObjectName("low_" + key);
    row.high = new QLineEdit(number(p.high), this);
    row.high->setObjectName("high_" + key);
    for (QLineEdit* e : {row.low, row.high}) {
      e->setMaximumWidth(80);
      e->setMinimumWidth(54);
      connect(e, &QLineEdit::textEdited, this, &TuneBoxEditor::edited);
    }
    row.low->setToolTip(tr("Lowest value searched") +
                        (row.unit.isEmpty() ? "" : " [" + row.unit + "]"));
    row.high->setToolTip(tr("Highest value searched") +
                         (row.unit.isEmpty() ? "" : " [" + row.unit + "]"));
    row.scale = new QLabel(p.log_scale ? tr("log") : tr("linear"), this);
    row.scale->setToolTip(p.log_scale ? tr("Searched in log(value): a factor of 10 is the same "
                                           "step anywhere in the range (both bounds above 0).")
                                      : tr("Searched in equal steps of the value."));
    connect(row.tuned, &QCheckBox::toggled, this, [this, low = row.low, high = row.high](bool on) {
      low->setEnabled(on && isEnabled());
      high->setEnabled(on && isEnabled());
      emit edited();
    });
    grid_->addWidget(row.tuned, r, 0);
    grid_->addWidget(row.words, r, 1);
    grid_->addWidget(row.now, r, 2);
    grid_->addWidget(row.low, r, 3);
    grid_->addWidget(row.high, r, 4);
    grid_->addWidget(row.scale, r, 5);
    rows_.push_back(row);
    ++r;
  }
  showCurrent(params);
  emit edited();
}

void TuneBoxEditor::showCurrent(const ControllerParams& params) {
  for (Row& row : rows_) {
    double v = 0.0;
    const bool found = controllerNumber(params, row.defaults.key, &v);
    row.now->setText(found ? nowText(v, row.unit) : QString::fromUtf8("\u2014"));
  }
}

std::vector<TuneParameter> TuneBoxEditor::read(QStringList* problems) const {
  std::vector<TuneParameter> box;
  for (const Row& row : rows_) {
    if (!row.tuned->isChecked()) continue;
    const QString name = row.label.section("  ", 0, 0);  // "ρ" of "ρ  linear reaching gain"
    TuneParameter p = row.defaults;
    bool ok = true;
    auto bound = [&](QLineEdit* e, const QString& problem, double* out) {
      if (parseBound(e->text(), out)) return;
      ok = false;
      if (problems) *problems << problem.arg(name, e->text());
    };
    bound(row.low, tr("%1: the low bound must be a number (got \"%2\")"), &p.low);
    bound(row.high, tr("%1: the high bound must be a number (got \"%2\")"), &p.high);
    if (ok && !(p.low < p.high)) {
      ok = false;
      if (problems)
        *problems << tr("%1: the low bound (%2) must be below the high bound (%3)")
                         .arg(name, number(p.low), number(p.high));
    }
    if (ok && p.log_scale && p.low <= 0.0) {
      ok = false;
      if (problems)
        *problems << tr("%1 is searched on a log scale: its low bound must be above 0 (got %2)")
                         .arg(name, number(p.low));
    }
    if (ok) box.push_back(p);
  }
  return box;
}

void TuneBoxEditor::setEditable(bool editable) {
  setEnabled(editable);
  for (Row& row : rows_) {
    row.low->setEnabled(editable && row.tuned->isChecked());
    row.high->setEnabled(editable && row.tuned->isChecked());
  }
}

const TuneBoxEditor::Row* TuneBoxEditor::row(const QString& key) const {
  for (const Row& r : rows_) {
    if (QString::fromStdString(r.defaults.key) == key) return &r;
  }
  return nullptr;
}

QCheckBox* TuneBoxEditor::tunedCheck(const QString& key) const {
  const Row* r = row(key);
  return r ? r->tuned : nullptr;
}

QLineEdit* TuneBoxEditor::lowEdit(const QString& key) const {
  const Row* r = row(key);
  return r ? r->low : nullptr;
}

QLineEdit* TuneBoxEditor::highEdit(const QString& key) const {
  const Row* r = row(key);
  return r ? r->high : nullptr;
}

QLabel* TuneBoxEditor::currentLabel(const QString& key) const {
  const Row* r = row(key);
  return r ? r->now : nullptr;
}

QStringList TuneBoxEditor::keys() const {
  QStringList out;
  for (const Row& r : rows_) out << QString::fromStdString(r.defaults.key);
  return out;
}

}  // namespace kjosim::ui
