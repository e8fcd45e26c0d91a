// Help ▸ Getting started: the built-in guide, offline. Its pages are Markdown in the program's
// resources (resources/guide/: index.md and one page per step of a first session, with pictures
// of the real window), read in a QTextBrowser with the page list beside it; a language with its
// own pages (resources/guide/LANG/) is read in that language. "What is this?" (Shift+F1) explains
// each panel of the window in a few lines (whatsThis texts set by describePanels()).
//
// UI thread only.
#pragma once

#include <QDialog>
#include <QList>
#include <QString>
#include <QStringList>

class QListWidget;
class QMenu;
class QTextBrowser;
class QWidget;

namespace kjosim::ui {

class GuideDialog : public QDialog {
  Q_OBJECT

 public:
  explicit GuideDialog(QWidget* parent = nullptr);
  /// The pages in reading order ("index", "first-run", "patient", "exercise", "rehearse",
  /// "tune", "report").
  static QStringList pages();
  /// The resource folder of the pages in the language of QLocale() when it has them, else the
  /// English one (":/kjosim/guide/").
  static QString pageFolder();
  /// Shows a page by name (pages()); false for an unknown one.
  bool showPage(const QString& name);
  /// The page shown ("first-run"), from the browser's source.
  QString currentPage() const;
  QTextBrowser* browser() const { return browser_; }

 private:
  QListWidget* list_ = nullptr;
  QTextBrowser* browser_ = nullptr;
};

/// A panel of the window and its name in panelHelpText().
struct PanelHelp {
  QWidget* widget;
  const char* panel;  // "patient", "exercise", "controller", "compare", "leg", "rehearse",
                      // "protocol", "charts", "metrics", "verdict", "run"
};

/// What a panel is for, as Shift+F1 shows it: rich text, a bold title and two or three
/// sentences, ending with the guide page that tells more; "" for an unknown panel.
QString panelHelpText(const QString& panel);

/// Sets each panel's whatsThis text (panelHelpText()).
void describePanels(const QList<PanelHelp>& panels);

/// Help ▸ Getting started (F1: the guide, one dialog per window, raised again when open) and
/// Help ▸ What is this? (Shift+F1), added to `help`.
void addGuideActions(QMenu* help, QWidget* window);

}  // namespace kjosim::ui
