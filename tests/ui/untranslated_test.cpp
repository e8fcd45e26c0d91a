// German complete (issue 28 item 4), checked where a user reads: in the pseudo locale every
// translated text is accented ("Start" -> "[Ŝţàŕţ ~]"), so a word of plain ASCII letters left in
// the window is a text that never went through a translation. The walk runs the default session
// to its end, adds the two claim comparisons, opens every tab in both views and reads every visible
// widget's words (labels, buttons, group and tab titles, tooltips, accessible names and
// descriptions, drop-down items, table headers and cells, chart titles and legends, menus). It
// fails on any word not in the list of words that stay as they are in every language (units,
// controller names, file kinds).
#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QAbstractItemModel>
#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QTabBar>
#include <QTabWidget>
#include <QTextDocument>
#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "identify_support.h"
#include "layout_support.h"
#include "ui/identify/identify_dialog.h"
#include "ui/run/compare.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/widgets/chart_legend.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

/// Words that are the same in every language: units, symbols, the controllers' and switching
/// functions' names, file kinds, the product's name. Each is a decision; a sentence is never one.
const std::set<QString>& keptWords() {
  static const std::set<QString> words = {
      // units and symbols
      "rad",
      "deg",
      "kg",
      "Nm",
      "mNm",
      "min",
      "max",
      "Hz",
      "mm",
      "ms",
      "dB",
      // controllers, switching functions, methods (docs/model.md names them so)
      "FFOASMC",
      "FOASMC",
      "ITSMC",
      "ASMC",
      "SMC",
      "PID",
      "sign",
      "sat",
      "tanh",
      "SOE",
      "GL",
      "Grünwald",
      "Letnikov",
      "Caputo",
      "RMS",
      "NLopt",
      "COBYLA",
      "BOBYQA",
      "Sbplx",
      // file kinds and the product
      "CSV",
      "PDF",
      "JSON",
      "PNG",
      "STO",
      "OpenSim",
      "KJO",
      "Sim",
      "kjosim",
      "Slurm",
      "GNU",
      "Parallel",
      "Esc",
      "Ctrl",
      "Shift",
      "Alt",
      // the languages' own names in the language menu
      "English",
      "Deutsch",
  };
  return words;
}

/// The texts of the bundled files (profiles, exercises, protocols: their names, descriptions and
/// patient IDs). They are data, shown as their files spell them, like the user's own files
/// (docs/gui.md, "Languages").
QStringList bundledTexts() {
  QStringList texts;
  QDirIterator it(qEnvironmentVariable("KJOSIM_PROFILES_DIR"), {"*.json"}, QDir::Files,
                  QDirIterator::Subdirectories);
  while (it.hasNext()) {
    QFile file(it.next());
    if (!file.open(QIODevice::ReadOnly)) continue;
    std::function<void(const QJsonValue&)> walk = [&](const QJsonValue& v) {
      if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto i = o.begin(); i != o.end(); ++i) {
          if (i.value().isString() &&
              (i.key() == "name" || i.key() == "description" || i.key() == "id"))
            texts << i.value().toString();
          walk(i.value());
        }
      } else if (v.isArray()) {
        for (const QJsonValue& e : v.toArray()) walk(e);
      }
    };
    walk(QJsonDocument::fromJson(file.readAll()).object());
  }
  // The longest first, so a name inside a description goes with the description.
  std::sort(texts.begin(), texts.end(),
            [](const QString& a, const QString& b) { return a.size() > b.size(); });
  return texts;
}

/// What a text says once markup is gone.
QString plain(const QString& text) {
  if (!Qt::mightBeRichText(text)) return text;
  QTextDocument doc;
  doc.setHtml(text);
  return doc.toPlainText();
}

struct Found {
  std::map<std::string, std::set<std::string>> words_by_text;  // text -> where
};

/// Every word of three or more plain ASCII letters not kept: untranslated words. Placeholders,
/// file names and paths (a word with a dot or slash beside it) and keys ("chi_min") are data.
QStringList englishWords(const QString& text) {
  static const QRegularExpression token(QStringLiteral("[\\p{L}\\p{N}_./\\\\:-]+"));
  static const QRegularExpression ascii_word(QStringLiteral("^[A-Za-z]{3,}$"));
  QStringList out;
  auto it = token.globalMatch(text);
  while (it.hasNext()) {
    QString t = it.next().captured(0);
    // Tokens that are data: paths, file names, keys, versions.
    if (t.contains('/') || t.contains('\\') || t.contains('_') || t.contains('.')) continue;
    for (const QString& part : t.split(QRegularExpression("[-:]"), Qt::SkipEmptyParts)) {
      if (!ascii_word.match(part).hasMatch()) continue;
      if (keptWords().count(part)) continue;
      out << part;
    }
  }
  return out;
}

class Walk {
 public:
  explicit Walk(QWidget* window) : window_(window) {}

  void text(const QString& where, const QString& raw) {
    QString t = plain(raw);
    for (const QString& data : data_) t.replace(data, QStringLiteral("·"));
    if (t.trimmed().isEmpty()) return;
    if (englishWords(t).isEmpty()) return;
    found_[t.toStdString()].insert(where.toStdString());
  }

  void widgets() {
    for (QWidget* w : window_->findChildren<QWidget*>()) {
      if (!w->isVisibleTo(window_)) continue;
      // Qt's own controls (a tab bar's scroll buttons) speak Qt's words, from Qt's translations.
      if (w->objectName().startsWith("qt_") || w->objectName().startsWith("Scroll")) continue;
      // A dialog's standard buttons (Close, OK) too.
      if (auto* box = qobject_cast<QDialogButtonBox*>(w->parentWidget())) {
        if (auto* b = qobject_cast<QAbstractButton*>(w); b && box->standardButton(b) != 0) continue;
      }
      const QString cls = QString::fromLatin1(w->metaObject()->className());
      const QString where = cls + " " + w->objectName();
      text(where + " tooltip", w->toolTip());
      text(where + " accessible name", w->accessibleName());
      text(where + " accessible description", w->accessibleDescription());
      text(where + " what's this", w->whatsThis());
      if (auto* l = qobject_cast<QLabel*>(w)) text(where, l->text());
      if (auto* b = qobject_cast<QAbstractButton*>(w)) text(where, b->text());
      if (auto* g = qobject_cast<QGroupBox*>(w)) text(where, g->title());
      if (auto* e = qobject_cast<QLineEdit*>(w)) text(where + " placeholder", e->placeholderText());
      if (auto* c = qobject_cast<QComboBox*>(w)) {
        for (int i = 0; i < c->count(); ++i) text(where + " item", c->itemText(i));
      }
      if (auto* tabs = qobject_cast<QTabBar*>(w)) {
        for (int i = 0; i < tabs->count(); ++i) {
          text(where + " tab", tabs->tabText(i));
          text(where + " tab tooltip", tabs->tabToolTip(i));
        }
      }
      if (auto* view = qobject_cast<QAbstractItemView*>(w)) model(where, view->model());
      if (auto* chart_view = qobject_cast<QChartView*>(w)) chart(where, chart_view->chart());
      if (auto* legend = qobject_cast<ChartLegend*>(w)) {
        for (const QString& entry : legend->entries()) text(where + " legend", entry);
      }
    }
  }

  void menus(QMenuBar* bar) {
    for (QAction* a : bar->actions()) action("menu", a);
  }

  const std::map<std::string, std::set<std::string>>& found() const { return found_; }
  /// This walk's widgets, reported into `other` (a popup's words beside the window's).
  void widgetsInto(Walk& other) {
    widgets();
    for (const auto& [text, places] : found_)
      other.found_[text].insert(places.begin(), places.end());
  }

 private:
  void action(const QString& where, QAction* a) {
    if (a->isSeparator()) return;
    text(where + " action", a->text());
    if (a->toolTip() != a->text()) text(where + " action tooltip", a->toolTip());
    text(where + " action status tip", a->statusTip());
    if (QMenu* m = a->menu()) {
      text(where + " menu title", m->title());
      for (QAction* sub : m->actions()) action(where + " > " + a->text(), sub);
    }
  }

  void model(const QString& where, QAbstractItemModel* m) {
    if (!m) return;
    for (int c = 0; c < m->columnCount(); ++c) {
      text(where + " header", m->headerData(c, Qt::Horizontal).toString());
      text(where + " header tooltip", m->headerData(c, Qt::Horizontal, Qt::ToolTipRole).toString());
    }
    for (int r = 0; r < std::min(m->rowCount(), 200); ++r) {
      text(where + " row header", m->headerData(r, Qt::Vertical).toString());
      for (int c = 0; c < m->columnCount(); ++c) {
        const QModelIndex i = m->index(r, c);
        text(where + " cell", m->data(i).toString());
        text(where + " cell tooltip", m->data(i, Qt::ToolTipRole).toString());
      }
    }
  }

  void chart(const QString& where, QChart* c) {
    if (!c) return;
    text(where + " chart title", c->title());
    // The series' names are not shown (ChartLegend draws the legend).
    for (QAbstractAxis* axis : c->axes()) text(where + " axis", axis->titleText());
  }

  QWidget* window_;
  const QStringList data_ = bundledTexts();
  std::map<std::string, std::set<std::string>> found_;
};

/// True when the walk found nothing; else lists each text and where it was seen on stderr
/// (whole: Catch would wrap it).
bool reportFound(const Walk& walk) {
  std::string report;
  for (const auto& [text, places] : walk.found()) {
    report += "  \"" + text + "\"\n    in";
    for (const std::string& p : places) report += " [" + p + "]";
    report += "\n";
  }
  if (!report.empty()) std::cerr << "untranslated words:\n" << report;
  return report.empty();
}

}  // namespace

TEST_CASE("in the pseudo locale no visible word is left untranslated", "[untranslated]") {
  const ui::test::LanguageScope pseudo("pseudo");
  QTemporaryDir dir;
  MainWindow w(ui::test::windowOptions(dir));
  ui::test::showSmall(w);
  ui::test::runToEnd(w, 4.0);
  // Two comparisons: their labels in the table and legends, the claims' verdicts under it.
  REQUIRE(w.showTab("compare"));
  ComparePanel* compare = w.comparePanel();
  for (QPushButton* b : {compare->fractionalVsIntegerButton(), compare->chatteringButton()})
    ui::test::addComparison(compare, b);
  REQUIRE(compare->claimVerdicts()->isVisibleTo(compare));
  Walk walk(&w);
  walk.menus(w.menuBar());
  for (const ChartView view : {ChartView::Clinical, ChartView::Engineering}) {
    w.viewMode()->setView(view);
    for (const char* tab :
         {"patient", "exercise", "controller", "leg", "compare", "rehearse", "protocol"}) {
      if (!w.showTab(tab)) continue;
      ui::test::spin(50);
      walk.widgets();
    }
  }
  // The Tune page (before a tuning).
  w.showTab("controller");
  w.controllerPanel()->showTunePage(true);
  ui::test::spin(100);
  walk.widgets();
  w.controllerPanel()->showTunePage(false);
  // The verdict's popups: every reason in full, and what to do next.
  w.viewMode()->setView(ChartView::Clinical);
  for (const bool suggestions : {false, true}) {
    VerdictBanner* banner = w.verdictBanner();
    suggestions ? banner->showSuggestions() : banner->showDetails();
    ui::test::spin(100);
    for (QWidget* top : QApplication::topLevelWidgets()) {
      if (top->isVisible() && top != &w) Walk(top).widgetsInto(walk);
    }
    if (QWidget* popup = QApplication::activePopupWidget()) popup->close();
  }
  CHECK(reportFound(walk));
}

TEST_CASE(
    "in the pseudo locale the identify dialog has no untranslated word, before and after "
    "a fit",
    "[untranslated]") {
  const ui::test::LanguageScope pseudo("pseudo");
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  QString error;
  REQUIRE(w.loadSessionFile(QString::fromStdString(ui::test::identificationSessionPath()), &error));
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  Walk walk(dialog);
  walk.widgets();
  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  REQUIRE(dialog->picker()->recording());
  ui::test::clickFit(dialog);
  REQUIRE(dialog->identified());
  ui::test::spin(100);
  walk.widgets();
  CHECK(reportFound(walk));
}
