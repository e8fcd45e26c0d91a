#include "ui/rehearse/rehearse_fields.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/study/study.h"
#include "engine/study/study_words.h"
#include "ui/widgets/labels.h"
#include "ui/widgets/phrase_text.h"
#include "ui/widgets/problem_words.h"

namespace kjosim::ui {

RehearseFieldList::RehearseFieldList(QWidget* parent) : QWidget(parent) {
  auto* into = new QVBoxLayout(this);
  into->setContentsMargins(0, 0, 0, 0);
  auto* hint = new QLabel(tr("Tick what varies, each by ± % of the profile's value:"), this);
  hint->setWordWrap(true);
  into->addWidget(hint);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumHeight(180);
  auto* list = new QWidget(scroll);
  auto* grid = new QGridLayout(list);
  grid->setContentsMargins(4, 4, 4, 4);
  grid->setVerticalSpacing(2);
  grid->setColumnStretch(0, 1);
  scroll->setWidget(list);
  into->addWidget(scroll);
  int row = 0;
  QString group;
  for (const std::string& path : profileFieldPaths()) {
    const QString p = QString::fromStdString(path);
    const QString section = p.section('.', 0, 0);
    if (section != group) {
      group = section;
      grid->addWidget(new QLabel("<b>" + groupTitle(section).toHtmlEscaped() + "</b>", list), row++,
                      0, 1, 2);
    }
    Row r;
    r.path = path;
    r.check = new QCheckBox(fieldLabel(p), list);
    r.check->setObjectName("vary:" + p);
    r.percent = new QDoubleSpinBox(list);
    r.percent->setObjectName("percent:" + p);
    r.percent->setRange(0.0, 100.0);  // the reader's rule is 0 < % <= 100; 0 is refused in words
    r.percent->setDecimals(1);
    r.percent->setPrefix(QString::fromUtf8("± "));
    r.percent->setSuffix(" %");
    r.percent->setValue(10.0);
    grid->addWidget(r.check, row, 0);
    grid->addWidget(r.percent, row++, 1);
    connect(r.check, &QCheckBox::toggled, this, &RehearseFieldList::changed);
    connect(r.percent, &QDoubleSpinBox::valueChanged, this, &RehearseFieldList::changed);
    rows_.push_back(r);
  }
}

std::vector<PresetVariation> RehearseFieldList::variations() const {
  std::vector<PresetVariation> out;
  for (const auto& r : rows_) {
    if (r.check->isChecked()) out.push_back({r.path, r.percent->value()});
  }
  return out;
}

void RehearseFieldList::setVariations(const std::vector<PresetVariation>& variations) {
  for (auto& row : rows_) {
    const auto it = std::find_if(variations.begin(), variations.end(),
                                 [&](const PresetVariation& v) { return v.field == row.path; });
    const QSignalBlocker b1(row.check), b2(row.percent);
    row.check->setChecked(it != variations.end());
    if (it != variations.end()) row.percent->setValue(it->percent);
  }
}

QCheckBox* RehearseFieldList::check(const QString& path) const {
  for (const auto& r : rows_) {
    if (QString::fromStdString(r.path) == path) return r.check;
  }
  return nullptr;
}

QDoubleSpinBox* RehearseFieldList::percent(const QString& path) const {
  for (const auto& r : rows_) {
    if (QString::fromStdString(r.path) == path) return r.percent;
  }
  return nullptr;
}

QString skipReasonWords(const std::string& why, const std::string& field) {
  std::optional<Phrase> p = phraseFromText(why, studyTemplates());
  if (!p) return prettyMessage(QString::fromStdString(why));
  for (PhraseArg& a : p->args) {
    if (a.kind != PhraseArg::Kind::Text) continue;
    if (!field.empty() && a.text == field) {
      a.text = QCoreApplication::translate("RehearsePanel", "it", "the field").toStdString();
    } else if (a.text.rfind("must be", 0) == 0) {
      a.text = ruleInWords(QString::fromStdString(a.text)).toStdString();
    }
  }
  return prettyMessage(localText(*p, why));
}

QString skipGroupWords(const SkippedVariation& k) {
  const std::optional<Phrase> why = phraseFromText(k.why, studyTemplates());
  const std::string id = why ? why->id : std::string();
  if (id == study_words::kActsOnlyWhen)
    return QCoreApplication::translate("RehearsePanel",
                                       "not used by this patient's own-torque model");
  if (id == study_words::kDerives)
    return QCoreApplication::translate("RehearsePanel", "worked out by the profile from others");
  if (id == study_words::kNominalZero)
    return QCoreApplication::translate("RehearsePanel", "zero for this patient (± % of 0 is 0)");
  return QCoreApplication::translate("RehearsePanel", "refused for this profile");
}

QString memberValuesText(const Study& study, const StudySamples& samples, long long member) {
  QStringList parts;
  if (member < 0 || member >= static_cast<long long>(samples.values.size())) return {};
  const auto& values = samples.values[static_cast<std::size_t>(member)];
  for (std::size_t i = 0; i < study.variations.size() && i < values.size(); ++i) {
    const StudyVariation& v = study.variations[i];
    const FieldRef ref = findProfileField(study.base.profile, v.field);
    const QString unit = prettyUnit(ref.spec.unit);
    QString text = fieldLabel(QString::fromStdString(v.field)) + " " +
                   QLocale().toString(values[i], 'g', 4) + (unit.isEmpty() ? "" : " ") + unit;
    if (v.nominal != 0.0) {
      const double pct = 100.0 * (values[i] / v.nominal - 1.0);
      const QString size = QLocale().toString(std::fabs(pct), 'f', 1);
      text += QString(" (%1%2 %)").arg(pct >= 0 ? QString("+") : QString::fromUtf8("\u2212"), size);
    }
    parts << text;
  }
  return parts.join(", ");
}

}  // namespace kjosim::ui
