#include "ui/window/guide_dialog.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QListWidget>
#include <QLocale>
#include <QMenu>
#include <QPointer>
#include <QPushButton>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>
#include <QWhatsThis>

namespace kjosim::ui {

namespace {
/// The page's title: its first "# " heading.
QString pageTitle(const QString& folder, const QString& page) {
  QFile f(folder + page + ".md");
  if (!f.open(QIODevice::ReadOnly)) return page;
  const QString first = QString::fromUtf8(f.readLine()).trimmed();
  return first.startsWith("# ") ? first.mid(2) : page;
}
}  // namespace

QStringList GuideDialog::pages() {
  return {"index", "first-run", "patient", "exercise", "rehearse", "tune", "report"};
}

QString GuideDialog::pageFolder() {
  const QString language = QLocale().name().section('_', 0, 0);
  const QString own = ":/kjosim/guide/" + language + "/";
  return QFile::exists(own + "index.md") ? own : QString(":/kjosim/guide/");
}

GuideDialog::GuideDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("guideDialog");
  setWindowTitle(tr("Getting started with KJO Sim"));
  auto* outer = new QVBoxLayout(this);
  auto* row = new QHBoxLayout();
  list_ = new QListWidget(this);
  list_->setObjectName("guidePages");
  list_->setAccessibleName(tr("Guide pages"));
  list_->setAccessibleDescription(tr("The pages of the guide; Enter or a click shows one"));
  const QString folder = pageFolder();
  for (const QString& page : pages()) {
    auto* item = new QListWidgetItem(pageTitle(folder, page), list_);
    item->setData(Qt::UserRole, page);
  }
  list_->setMaximumWidth(list_->sizeHintForColumn(0) + 24);
  browser_ = new QTextBrowser(this);
  browser_->setObjectName("guideText");
  browser_->setAccessibleName(tr("Guide page"));
  browser_->setOpenLinks(true);
  browser_->setOpenExternalLinks(false);  // offline: the guide links only to its own pages
  row->addWidget(list_);
  row->addWidget(browser_, 1);
  outer->addLayout(row, 1);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  QPushButton* back = buttons->addButton(tr("Back"), QDialogButtonBox::ActionRole);
  back->setShortcut(QKeySequence::Back);
  back->setToolTip(tr("The page before (Alt+Left)"));
  QPushButton* contents = buttons->addButton(tr("Contents"), QDialogButtonBox::ActionRole);
  contents->setToolTip(tr("The guide's first page"));
  outer->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
  connect(back, &QPushButton::clicked, browser_, &QTextBrowser::backward);
  connect(browser_, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
  back->setEnabled(false);
  connect(contents, &QPushButton::clicked, this, [this] { showPage("index"); });
  connect(list_, &QListWidget::currentRowChanged, this, [this](int r) {
    if (r >= 0) showPage(list_->item(r)->data(Qt::UserRole).toString());
  });
  // A link followed in the text selects its page in the list (without showing it twice).
  connect(browser_, &QTextBrowser::sourceChanged, this, [this](const QUrl& url) {
    const QString file = url.fileName();
    const int r = static_cast<int>(pages().indexOf(file.endsWith(".md") ? file.chopped(3) : file));
    if (r >= 0 && r != list_->currentRow()) {
      const QSignalBlocker block(list_);
      list_->setCurrentRow(r);
    }
  });
  resize(900, 640);
  showPage("index");
  list_->setCurrentRow(0);
}

bool GuideDialog::showPage(const QString& name) {
  if (!pages().contains(name)) return false;
  const QUrl url("qrc" + pageFolder() + name + ".md");
  if (browser_->source() != url) browser_->setSource(url, QTextDocument::MarkdownResource);
  return true;
}

QString GuideDialog::currentPage() const {
  const QString file = browser_->source().fileName();
  return file.endsWith(".md") ? file.chopped(3) : file;
}

QString panelHelpText(const QString& panel) {
  struct Text {
    const char* panel;
    const char* title;
    const char* text;
    const char* page;  // the guide page, as Help ▸ Getting started lists it
  };
  static const Text kTexts[] = {
      {"patient", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The patient"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The patient's profile: body mass, height, the knee's friction and the patient's own "
           "muscle activity, the device, and the clinical limits every run is judged against."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The patient")},
      {"exercise", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The exercise"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The knee movement the orthosis should make, always inside 0–120°: a sine, waypoints "
           "you drag or type, a ramp and hold, or a recorded motion file."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The exercise")},
      {"controller", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The controller"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The control law and its gains (engineering view). Tune for this patient searches for "
           "gains that suit the patient shown."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Tune for this patient")},
      {"compare", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Compare"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "Runs the same exercise with another controller and draws it dashed over this run, for "
           "a side-by-side comparison (engineering view)."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Your first run")},
      {"leg", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The leg"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The patient's leg as the orthosis moves it. Drag the shank to push the knee, or press "
           "Spasm now; replay a run with the slider."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Your first run")},
      {"rehearse", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Rehearse"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The same exercise for many patients like this one, on all cores: how many runs are OK, "
           "the worst case and the spread of every metric."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Rehearse for many patients")},
      {"protocol", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The protocol"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "A whole therapy session: blocks of exercises with sets, repetitions, rests and "
           "progression, run one after the other with a verdict per block."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The exercise")},
      {"charts", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The charts"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The run over time: the knee angle against the planned movement, the error in degrees "
           "and the motor's effort (clinical view), or every signal of the controller (engineering "
           "view). Hover to read values, drag to zoom, double-click for the whole run."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Your first run")},
      {"metrics", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The metrics"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "The numbers of the run in plain words: how far the knee was from the movement, how "
           "hard "
           "the motor worked, how long at its limit, the motor's buzz. Hover a value for what it "
           "means for the patient."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Your first run")},
      {"verdict", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "The verdict"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "OK, caution or not OK against the patient's clinical limits, with a symbol, the words "
           "and each reason with its time. Details lists the reasons and what to do next."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Your first run")},
      {"run", QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Run controls"),
       QT_TRANSLATE_NOOP(
           "kjosim::ui::PanelHelp",
           "Start or pause (Space), one step (Ctrl+→), the emergency stop (Esc or F12, from "
           "anywhere), reset (Ctrl+R), the speed and the length of the run."),
       QT_TRANSLATE_NOOP("kjosim::ui::PanelHelp", "Your first run")},
  };
  for (const Text& t : kTexts) {
    if (panel == QLatin1String(t.panel)) {
      auto translated = [](const char* text) {
        return QCoreApplication::translate("kjosim::ui::PanelHelp", text);
      };
      return QCoreApplication::translate(
                 "kjosim::ui::PanelHelp",
                 "<b>%1</b><br>%2<br><i>More: Help ▸ Getting started ▸ %3 (F1).</i>")
          .arg(translated(t.title), translated(t.text), translated(t.page));
    }
  }
  return {};
}

void describePanels(const QList<PanelHelp>& panels) {
  for (const PanelHelp& p : panels) {
    if (p.widget) p.widget->setWhatsThis(panelHelpText(QString::fromLatin1(p.panel)));
  }
}

void addGuideActions(QMenu* help, QWidget* window) {
  auto* guide = new QAction(GuideDialog::tr("&Getting started"), help);
  guide->setShortcut(QKeySequence::HelpContents);  // F1
  guide->setShortcutContext(Qt::ApplicationShortcut);
  QPointer<GuideDialog> dialog;
  QObject::connect(guide, &QAction::triggered, window, [window, dialog]() mutable {
    if (!dialog) dialog = new GuideDialog(window);
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
  });
  QAction* whats_this = QWhatsThis::createAction(help);
  whats_this->setText(GuideDialog::tr("What is &this?"));
  help->addAction(guide);
  help->addAction(whats_this);
}

}  // namespace kjosim::ui
