// FieldForm::Builder: struct -> the form's sections and rows (label, editor, unit, reset
// button, message), one row per field that visitFields() names. GUI thread only.
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <memory>

#include "ui/setup/field_form_rows.h"
#include "ui/widgets/combo_fit.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/problem_words.h"

namespace kjosim::ui {

namespace {
/// The wheel scrolls the form, not the choice under the pointer: a full-width drop-down under
/// a scrolling wheel changed its choice on the way (a clicked, focused one still takes it).
class WheelScrollsForm final : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Wheel || static_cast<QWidget*>(watched)->hasFocus()) return false;
    event->ignore();  // on to the scroll area
    return true;
  }
};
}  // namespace

class FieldForm::Builder final : public PathVisitor {
 public:
  explicit Builder(FieldForm* form) : form_(form) { section(""); }

  void number(const NumberSpec& spec, double& value) override {
    if (Row* r = add(spec.key, Kind::Number, spec.unit, spec.help, spec.only_for)) {
      r->number = spec;
      lineEdit(r, num(value));
    }
  }
  void optionalNumber(const NumberSpec& spec, std::optional<double>& value) override {
    if (Row* r = add(spec.key, Kind::OptionalNumber, spec.unit, spec.help, spec.only_for)) {
      r->number = spec;
      auto* e = lineEdit(r, value ? num(*value) : QString());
      e->setPlaceholderText(QCoreApplication::translate("FieldForm", "auto"));
    }
  }
  void integer(const IntegerSpec& spec, long long& value) override {
    if (Row* r = add(spec.key, Kind::Integer, {}, spec.help, spec.only_for)) {
      r->integer = spec;
      lineEdit(r, QString::number(value));
    }
  }
  void flag(const FlagSpec& spec, bool& value) override {
    if (Row* r = add(spec.key, Kind::Flag, {}, spec.help, spec.only_for)) {
      auto* b = new QCheckBox(form_);
      b->setChecked(value);
      r->editor = b;
      QObject::connect(b, &QCheckBox::toggled, form_, [f = form_, p = r->path] {
        f->onEdited(p);
        if (!f->writing_) emit f->committed(p);
      });
      place(r);
    }
  }
  void text(const TextSpec& spec, std::string& value) override {
    if (Row* r = add(spec.key, Kind::Text, {}, spec.help, spec.only_for)) {
      auto* e = lineEdit(r, qs(value));
      e->setMaxLength(static_cast<int>(spec.max_length));
    }
  }
  void choice(const ChoiceSpec& spec, std::string& token) override {
    if (Row* r = add(spec.key, Kind::Choice, {}, spec.help, spec.only_for)) {
      auto* c = new QComboBox(form_);
      // As wide as its longest choice (issue 23 item 8), on a row of its own (place()).
      c->setSizeAdjustPolicy(QComboBox::AdjustToContents);
      for (const auto& option : spec.options)
        c->addItem(choiceLabel(r->path, qs(option)), qs(option));
      c->setCurrentIndex(std::max(0, c->findData(qs(token))));
      fitComboPopup(c);
      c->setFocusPolicy(Qt::StrongFocus);
      c->installEventFilter(new WheelScrollsForm(c));
      r->editor = c;
      QObject::connect(c, &QComboBox::currentIndexChanged, form_, [f = form_, p = r->path] {
        f->onEdited(p);
        if (!f->writing_) emit f->committed(p);
      });
      place(r);
    }
  }
  void table(const TableSpec& spec, std::vector<std::vector<double>>& rows) override {
    if (spec.columns.size() != 1) return;  // wide tables have their own editors
    if (Row* r = add(spec.key, Kind::List, spec.columns[0].unit, spec.help, spec.only_for)) {
      r->number = spec.columns[0];
      QStringList parts;
      for (const auto& row : rows) {
        if (!row.empty()) parts << num(row[0]);
      }
      auto* e = lineEdit(r, parts.join(listSeparator()));
      e->setPlaceholderText(QCoreApplication::translate("FieldForm", "none"));
    }
  }
  bool beginObject(std::string_view key, std::string_view help) override {
    PathVisitor::beginObject(key, help);
    if (depth() == 1) section(qs(key), fieldText(help));
    return true;
  }
  void endObject() override {
    PathVisitor::endObject();
    if (depth() == 0) section("");
  }

 private:
  bool hidden(const QString& path, std::string_view key) const {
    return form_->options_.hidden.contains(path) || form_->options_.hidden.contains(qs(key));
  }
  void section(const QString& key, const QString& help = {}) {
    auto s = std::make_unique<Section>();
    s->key = key;
    s->body = new QWidget(form_);
    s->grid = new QGridLayout(s->body);
    s->grid->setContentsMargins(key.isEmpty() ? 0 : 14, 2, 0, 6);
    s->grid->setHorizontalSpacing(8);
    s->grid->setVerticalSpacing(3);
    s->grid->setColumnStretch(0, 1);
    if (!key.isEmpty()) {
      s->header = new QToolButton(form_);
      s->header->setObjectName("sectionHeader");
      s->header->setText(groupTitle(key));
      s->header->setToolTip(help);
      s->header->setCheckable(true);
      s->header->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
      s->header->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
      const bool open = !form_->options_.collapsed.contains(key);
      s->header->setChecked(open);
      s->header->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
      s->body->setVisible(open);
      QToolButton* h = s->header;
      QWidget* body = s->body;
      QObject::connect(h, &QToolButton::toggled, form_, [h, body](bool on) {
        h->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
        body->setVisible(on);
      });
      form_->layout_->addWidget(s->header);
    }
    form_->layout_->addWidget(s->body);
    current_ = s.get();
    form_->sections_.push_back(std::move(s));
  }
  Row* add(std::string_view key, Kind kind, std::string_view unit, std::string_view help,
           std::string_view only_for) {
    const QString p = path(key);
    if (hidden(p, key)) return nullptr;
    auto row = std::make_unique<Row>();
    row->path = p;
    row->kind = kind;
    row->help = fieldText(help);
    row->only_for = qs(only_for);
    row->label = new QLabel(fieldLabel(p, form_->options_.context), form_);
    row->label->setWordWrap(true);
    row->unit = new QLabel(prettyUnit(unit), form_);
    row->unit->setObjectName("unitLabel");
    row->unit->setMinimumWidth(56);
    row->reset = new QToolButton(form_);
    row->reset->setObjectName("resetButton");
    row->reset->setText(QString::fromUtf8("\u21BA"));
    row->reset->setAutoRaise(true);
    row->message = new QLabel(form_);
    row->message->setObjectName("fieldMessage");
    row->message->setWordWrap(true);
    row->message->hide();
    Row* r = row.get();
    QObject::connect(r->reset, &QToolButton::clicked, form_,
                     [f = form_, r] { f->setText(r->path, r->reset_text); });  // commits
    form_->by_path_.insert(p, r);
    form_->rows_.push_back(std::move(row));
    return r;
  }
  QLineEdit* lineEdit(Row* r, const QString& text) {
    auto* e = new QLineEdit(text, form_);
    const bool wide = r->kind == Kind::Text || r->kind == Kind::List;
    e->setMinimumWidth(wide ? 190 : 80);
    e->setMaximumWidth(wide ? 400 : 130);
    r->editor = e;
    QObject::connect(e, &QLineEdit::textChanged, form_,
                     [f = form_, p = r->path] { f->onEdited(p); });
    QObject::connect(e, &QLineEdit::editingFinished, form_,
                     [f = form_, p = r->path] { emit f->committed(p); });
    place(r);
    return e;
  }
  void place(Row* r) {
    QGridLayout* g = current_->grid;
    const int i = current_->next_row;
    const bool wide = r->kind == Kind::Text || r->kind == Kind::List;
    if (r->kind == Kind::Choice) {
      // A drop-down under its label, the form's whole width: beside the label its longest
      // choice ("Pseudo-sign s/(|s|+χ(t))  (chattering avoidance)") was cut even at 1920 px,
      // and as wide as that choice it squeezed every label of the form into 3-4 lines.
      current_->next_row += 3;
      g->addWidget(r->label, i, 0, 1, 3);
      g->addWidget(r->editor, i + 1, 0, 1, 3);
      r->unit->hide();
      g->addWidget(r->reset, i + 1, 3);
      g->addWidget(r->message, i + 2, 0, 1, 4);
    } else {
      current_->next_row += 2;
      g->addWidget(r->label, i, 0);
      if (wide && r->unit->text().isEmpty()) {
        g->addWidget(r->editor, i, 1, 1, 2);
        r->unit->hide();
      } else {
        g->addWidget(r->editor, i, 1);
        g->addWidget(r->unit, i, 2);
      }
      g->addWidget(r->reset, i, 3);
      g->addWidget(r->message, i + 1, 0, 1, 4);
    }
    r->label->setBuddy(r->editor);
    QString tip = r->help;
    if (r->kind == Kind::Number || r->kind == Kind::OptionalNumber || r->kind == Kind::List) {
      tip += "\n" +
             QCoreApplication::translate("FieldForm", "Allowed: %1").arg(rangeInWords(r->number));
    } else if (r->kind == Kind::Integer) {
      tip +=
          "\n" + QCoreApplication::translate("FieldForm", "Allowed: whole number from %1 to %2")
                     .arg(QLocale().toString(r->integer.min), QLocale().toString(r->integer.max));
    }
    if (r->kind == Kind::OptionalNumber)
      tip += "\n" + QCoreApplication::translate("FieldForm", "Leave empty to use the estimate.");
    r->label->setToolTip(tip);
    r->editor->setToolTip(tip);
    r->editor->setProperty("baseToolTip", tip);
  }

  FieldForm* form_;
  Section* current_ = nullptr;
};

std::unique_ptr<FieldVisitor> FieldForm::makeBuilder() {
  return std::make_unique<Builder>(this);
}

}  // namespace kjosim::ui
