#include "ui/window/view_mode.h"

#include <QAction>
#include <QActionGroup>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QTabWidget>

#include "ui/run/charts_panel.h"
#include "ui/run/metrics_panel.h"
#include "ui/window/window_chrome.h"

namespace kjosim::ui {

namespace {
constexpr const char* kSettingsKey = "view/mode";
}  // namespace

QString ViewModeSwitch::token(ChartView view) {
  return view == ChartView::Engineering ? "engineering" : "clinical";
}

ChartView ViewModeSwitch::fromToken(const QString& token) {
  return token == "engineering" ? ChartView::Engineering : ChartView::Clinical;
}

ViewModeSwitch::ViewModeSwitch(const Parts& parts, bool remember, bool save, QObject* parent)
    : QObject(parent), parts_(parts), save_(save) {
  group_ = new QActionGroup(this);
  group_->setExclusive(true);
  clinical_ = new QAction(tr("&Clinical view"), this);
  clinical_->setCheckable(true);
  clinical_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  clinical_->setToolTip(
      tr("The patient's view: knee angle, error in degrees and the motor's effort in % of its\n"
         "limit, with the metrics in plain words"));
  engineering_ = new QAction(tr("&Engineering view"), this);
  engineering_->setCheckable(true);
  engineering_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
  engineering_->setToolTip(
      tr("Every control-engineering chart and field: the sliding surface s, the estimates ψ̂,\n"
         "the torques, the Ts bound, the derived plant and the Compare tab"));
  group_->addAction(clinical_);
  group_->addAction(engineering_);
  connect(clinical_, &QAction::triggered, this, [this] { setView(ChartView::Clinical); });
  connect(engineering_, &QAction::triggered, this, [this] { setView(ChartView::Engineering); });

  toggle_ = new QPushButton();
  toggle_->setObjectName("viewToggle");
  connect(toggle_, &QPushButton::clicked, this, [this] {
    setView(view_ == ChartView::Clinical ? ChartView::Engineering : ChartView::Clinical);
  });
  toggle_->setFlat(true);
  parts_.menu_bar->setCornerWidget(toggle_, Qt::TopRightCorner);

  // A page the clinical view hides can only become current from the program (a suggestion's
  // Tune page, showTab()): that asks for the engineering view.
  connect(parts_.tabs, &QTabWidget::currentChanged, this, &ViewModeSwitch::revealTab);
  if (remember) view_ = fromToken(openSettings()->value(kSettingsKey).toString());
  apply();
}

void ViewModeSwitch::addActions(QMenu* menu) {
  menu->addAction(clinical_);
  menu->addAction(engineering_);
}

void ViewModeSwitch::setView(ChartView view) {
  if (view == view_) return;
  view_ = view;
  apply();
  if (save_) openSettings()->setValue(kSettingsKey, token(view_));
  emit viewChanged(view_);
}

void ViewModeSwitch::revealTab(int index) {
  if (index < 0) return;
  QWidget* page = parts_.tabs->widget(index);
  if (view_ == ChartView::Clinical && parts_.engineering_tabs.contains(page))
    setView(ChartView::Engineering);
}

void ViewModeSwitch::apply() {
  const bool clinical = view_ == ChartView::Clinical;
  (clinical ? clinical_ : engineering_)->setChecked(true);
  parts_.charts->setChartView(view_);
  parts_.metrics->setChartView(view_);
  for (QWidget* page : parts_.engineering_tabs) {
    const int i = parts_.tabs->indexOf(page);
    if (i >= 0) parts_.tabs->setTabVisible(i, !clinical);
  }
  for (QWidget* derived : parts_.tabs->findChildren<QWidget*>("derivedBox"))
    derived->setVisible(!clinical);
  // One click to the other view, named for what it shows.
  toggle_->setText(clinical ? tr("Engineering view") : tr("Clinical view"));
  toggle_->setToolTip(
      (clinical ? engineering_ : clinical_)->toolTip() + " (" +
      (clinical ? engineering_ : clinical_)->shortcut().toString(QKeySequence::NativeText) + ")");
  toggle_->setAccessibleName(toggle_->text());
  toggle_->setAccessibleDescription(toggle_->toolTip());
}

}  // namespace kjosim::ui
