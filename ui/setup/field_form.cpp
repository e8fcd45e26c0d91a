#include "ui/setup/field_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "ui/setup/field_form_rows.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/problem_words.h"

namespace kjosim::ui {

namespace {

bool parseNumber(QString text, double* out) {
  text = text.trimmed();
  text.replace(',', '.');  // a therapist's keyboard may well type a decimal comma
  bool ok = false;
  const double v = text.toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parseList(const QString& text, std::vector<double>* out) {
  out->clear();
  // Where the comma is the locale's decimal point ("1,5; 2"), only ';' and spaces separate.
  const bool decimal_comma = QLocale().decimalPoint() == QLatin1String(",");
  const QStringList parts =
      text.split(QRegularExpression(decimal_comma ? "[;\\s]+" : "[;,\\s]+"), Qt::SkipEmptyParts);
  for (QString p : parts) {
    bool ok = false;
    const double v = p.replace(',', '.').toDouble(&ok);
    if (!ok || !std::isfinite(v)) return false;
    out->push_back(v);
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
/// Struct -> widgets (when visited for resets: into reset_text only).
class FieldForm::Writer final : public PathVisitor {
 public:
  Writer(FieldForm* form, bool reset_only) : form_(form), reset_only_(reset_only) {}
  void number(const NumberSpec& spec, double& value) override { put(spec.key, num(value)); }
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    put(spec.key, value ? num(*value) : QString());
  }
  void integer(const IntegerSpec& spec, long long& value) override {
    put(spec.key, QString::number(value));
  }
  void flag(const FlagSpec& spec, bool& value) override { put(spec.key, value ? "1" : "0"); }
  void text(const TextSpec& spec, std::string& value) override { put(spec.key, qs(value)); }
  void choice(const ChoiceSpec& spec, std::string& token) override { put(spec.key, qs(token)); }
  void table(const TableSpec& spec, std::vector<std::vector<double>>& rows) override {
    if (spec.columns.size() != 1) return;
    QStringList parts;
    for (const auto& r : rows) {
      if (!r.empty()) parts << num(r[0]);
    }
    put(spec.key, parts.join(listSeparator()));
  }

 private:
  void put(std::string_view key, const QString& text) {
    Row* r = form_->row(path(key));
    if (!r) return;
    if (reset_only_) {
      r->reset_text = text;
      QString shown = text;
      if (r->kind == Kind::Choice) shown = choiceLabel(r->path, text);
      if (r->kind == Kind::Flag)
        shown = text == "1" ? QCoreApplication::translate("FieldForm", "on")
                            : QCoreApplication::translate("FieldForm", "off");
      if (shown.isEmpty()) shown = QCoreApplication::translate("FieldForm", "auto");
      r->reset->setToolTip(
          QCoreApplication::translate("FieldForm", "Reset to %1")
              .arg(shown + (r->unit->text().isEmpty() ? "" : " " + r->unit->text())));
      return;
    }
    r->setText(text);
  }
  FieldForm* form_;
  bool reset_only_;
};

// ---------------------------------------------------------------------------------------------
/// Widgets -> struct, collecting problems.
class FieldForm::Reader final : public PathVisitor {
 public:
  Reader(const FieldForm* form, QStringList* problems) : form_(form), problems_(problems) {}
  void number(const NumberSpec& spec, double& value) override {
    const Row* r = form_->row(path(spec.key));
    if (!r) return;
    double v = 0.0;
    if (!parseNumber(r->text(), &v)) {
      problem(r, "must be a number (got \"" + r->text() + "\")");
      return;
    }
    value = v;
    if (const std::string rule = checkNumber(spec, v); !rule.empty()) {
      problem(r, qs(rule) + " (got " + num(v) + ")");
    }
  }
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    const Row* r = form_->row(path(spec.key));
    if (!r) return;
    if (r->text().trimmed().isEmpty()) {
      value.reset();
      return;
    }
    double v = value.value_or(0.0);
    NumberSpec s = spec;
    number(s, v);
    double parsed = 0.0;
    if (parseNumber(r->text(), &parsed)) value = parsed;
  }
  void integer(const IntegerSpec& spec, long long& value) override {
    const Row* r = form_->row(path(spec.key));
    if (!r) return;
    double v = 0.0;
    if (!parseNumber(r->text(), &v) || v != std::floor(v) || v < static_cast<double>(spec.min) ||
        v > static_cast<double>(spec.max)) {
      problem(r, QString("must be a whole number from %1 to %2 (got \"%3\")")
                     .arg(spec.min)
                     .arg(spec.max)
                     .arg(r->text()));
      return;
    }
    value = static_cast<long long>(v);
  }
  void flag(const FlagSpec& spec, bool& value) override {
    if (const Row* r = form_->row(path(spec.key))) value = r->text() == "1";
  }
  void text(const TextSpec& spec, std::string& value) override {
    if (const Row* r = form_->row(path(spec.key))) value = r->text().toStdString();
  }
  void choice(const ChoiceSpec& spec, std::string& token) override {
    if (const Row* r = form_->row(path(spec.key))) token = r->text().toStdString();
  }
  void table(const TableSpec& spec, std::vector<std::vector<double>>& rows) override {
    const Row* r = form_->row(path(spec.key));
    if (!r || spec.columns.size() != 1) return;
    std::vector<double> values;
    if (!parseList(r->text(), &values)) {
      problem(r, "must be numbers separated by commas (got \"" + r->text() + "\")");
      return;
    }
    rows.clear();
    for (double v : values) {
      rows.push_back({v});
      if (const std::string rule = checkNumber(spec.columns[0], v); !rule.empty()) {
        problem(r, qs(rule) + " (got " + num(v) + ")");
      }
    }
  }

 private:
  void problem(const Row* r, const QString& what) { *problems_ << r->path + ": " + what; }
  const FieldForm* form_;
  QStringList* problems_;
};

// ---------------------------------------------------------------------------------------------
FieldForm::FieldForm(QWidget* parent) : QWidget(parent) {
  layout_ = new QVBoxLayout(this);
  layout_->setContentsMargins(0, 0, 0, 0);
  layout_->setSpacing(2);
}

FieldForm::~FieldForm() = default;

void FieldForm::beginBuild(const Options& options) {
  options_ = options;
  while (QLayoutItem* item = layout_->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  sections_.clear();
  rows_.clear();
  by_path_.clear();
}

void FieldForm::endBuild() {
  layout_->addStretch(1);
  revalidate();
}

std::unique_ptr<FieldVisitor> FieldForm::makeWriter() {
  writing_ = true;  // cleared by revalidate()
  return std::make_unique<Writer>(this, false);
}

std::unique_ptr<FieldVisitor> FieldForm::makeResetCapture() {
  return std::make_unique<Writer>(this, true);
}

std::unique_ptr<FieldVisitor> FieldForm::makeReader(QStringList* problems) const {
  return std::make_unique<Reader>(this, problems);
}

FieldForm::Row* FieldForm::row(const QString& path) {
  return by_path_.value(path, nullptr);
}
const FieldForm::Row* FieldForm::row(const QString& path) const {
  return by_path_.value(path, nullptr);
}

void FieldForm::revalidate() {
  writing_ = false;
  for (auto& r : rows_) validateRow(*r);
}

void FieldForm::validateRow(Row& r) {
  r.own_problem.clear();
  const QString t = r.text();
  double v = 0.0;
  switch (r.kind) {
    case Kind::Number:
    case Kind::OptionalNumber:
      if (r.kind == Kind::OptionalNumber && t.trimmed().isEmpty()) break;
      if (!parseNumber(t, &v)) {
        r.own_problem = "must be a number";
      } else if (const std::string rule = checkNumber(r.number, v); !rule.empty()) {
        r.own_problem = qs(rule);
      }
      break;
    case Kind::Integer:
      if (!parseNumber(t, &v) || v != std::floor(v) || v < static_cast<double>(r.integer.min) ||
          v > static_cast<double>(r.integer.max)) {
        r.own_problem =
            QString("must be a whole number from %1 to %2").arg(r.integer.min).arg(r.integer.max);
      }
      break;
    case Kind::List: {
      std::vector<double> values;
      if (!parseList(t, &values)) {
        r.own_problem = "must be numbers separated by commas";
      } else {
        for (double x : values) {
          if (const std::string rule = checkNumber(r.number, x); !rule.empty()) {
            r.own_problem = "each " + qs(rule);
            break;
          }
        }
      }
      break;
    }
    case Kind::Flag:
    case Kind::Text:
    case Kind::Choice:
      break;
  }
  showMessage(r);
}

void FieldForm::showMessage(Row& r) {
  // In words ("must be between 10 and 250 kg"); the engine's form stays for files and the CLI.
  const QString msg = ruleInWords(!r.own_problem.isEmpty() ? r.own_problem : r.external_problem);
  const bool invalid = !msg.isEmpty();
  if (r.editor->property("invalid").toBool() != invalid) {
    r.editor->setProperty("invalid", invalid);
    r.editor->style()->unpolish(r.editor);
    r.editor->style()->polish(r.editor);
  }
  r.message->setText(invalid ? QString::fromUtf8("\u26A0 ") + msg : QString());
  r.message->setVisible(invalid && r.visible);
  const QString base = r.editor->property("baseToolTip").toString();
  r.editor->setToolTip(invalid ? msg + "\n\n" + base : base);
}

void FieldForm::onEdited(const QString& path) {
  if (writing_) return;
  if (Row* r = row(path)) validateRow(*r);
  emit edited(path);
}

void FieldForm::setExternalProblems(const FieldProblems& problems) {
  for (auto& r : rows_) r->external_problem.clear();
  for (const FieldProblem& p : problems) {
    if (Row* r = row(QString::fromStdString(p.path))) {
      if (r->external_problem.isEmpty()) r->external_problem = QString::fromStdString(p.message());
    }
  }
  for (auto& r : rows_) showMessage(*r);
}

void FieldForm::showOnlyMode(const QString& prefix, const QString& current) {
  // By the spec's only_for, never by the help text: help is for people and may say anything.
  for (auto& r : rows_) {
    if (!r->path.startsWith(prefix) || r->only_for.isEmpty()) continue;
    setRowVisible(r->path, r->only_for == current);
  }
}

void FieldForm::setRowVisible(const QString& path, bool visible) {
  Row* r = row(path);
  if (!r) return;
  r->visible = visible;
  r->label->setVisible(visible);
  r->editor->setVisible(visible);
  r->unit->setVisible(visible && !r->unit->text().isEmpty());
  r->reset->setVisible(visible);
  showMessage(*r);
}

bool FieldForm::hasRow(const QString& path) const {
  return row(path) != nullptr;
}

QString FieldForm::text(const QString& path) const {
  const Row* r = row(path);
  return r ? r->text() : QString();
}

bool FieldForm::setText(const QString& path, const QString& text) {
  Row* r = row(path);
  if (!r) return false;
  if (r->text() == text) return true;
  r->setText(text);  // the editor's change signal validates and emits edited()
  if (qobject_cast<QLineEdit*>(r->editor)) emit committed(path);  // as if confirmed with Enter
  return true;
}

QString FieldForm::message(const QString& path) const {
  const Row* r = row(path);
  if (!r) return {};
  return !r->own_problem.isEmpty() ? r->own_problem : r->external_problem;
}

QWidget* FieldForm::editor(const QString& path) const {
  const Row* r = row(path);
  return r ? r->editor : nullptr;
}

void FieldForm::setPlaceholder(const QString& path, const QString& text) {
  if (Row* r = row(path)) {
    if (auto* e = qobject_cast<QLineEdit*>(r->editor)) e->setPlaceholderText(text);
  }
}

void FieldForm::setEditable(bool editable) {
  for (auto& r : rows_) {
    r->editor->setEnabled(editable);
    r->reset->setEnabled(editable);
  }
}

}  // namespace kjosim::ui
