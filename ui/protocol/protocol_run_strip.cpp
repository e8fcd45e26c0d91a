#include "ui/protocol/protocol_run_strip.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/protocol/protocol_timeline.h"
#include "ui/protocol/protocol_words.h"
#include "ui/run/run_controller.h"

namespace kjosim::ui {

ProtocolRunStrip::ProtocolRunStrip(RunController* run, QWidget* parent)
    : QFrame(parent), run_(run) {
  setObjectName("protocolRunStrip");
  // One row: the timeline, and beside it the place in words over the buttons. The strip sits
  // above the tabs and charts and every pixel of its height is taken from them (1024x700).
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(8);
  timeline_ = new ProtocolTimeline(this);
  timeline_->setFixedHeight(48);
  layout->addWidget(timeline_, 1);
  auto* side = new QVBoxLayout();
  side->setSpacing(2);
  auto* row = new QHBoxLayout();
  row->setSpacing(6);
  place_ = new QLabel(this);
  place_->setObjectName("protocolPlace");
  place_->setMinimumWidth(260);
  place_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  note_ = new QLabel(this);
  note_->setObjectName("protocolSkipNote");
  note_->hide();  // shown with a skip's answer; the place has the row until then
  side->addWidget(place_);
  row->addWidget(note_);  // beside the buttons: the strip keeps its two lines
  struct Button {
    QPushButton** button;
    QAction** action;
    const char* text;
    QKeySequence keys;
    ProtocolSkip what;
  };
  const Button buttons[] = {
      {&skip_rest_, &skip_rest_action_, QT_TR_NOOP("Skip rest"),
       QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), ProtocolSkip::Rest},
      {&skip_set_, &skip_set_action_, QT_TR_NOOP("Skip set"),
       QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N), ProtocolSkip::Set},
      {&stop_session_, &stop_session_action_, QT_TR_NOOP("Stop session"),
       QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_X), ProtocolSkip::Session},
  };
  for (const Button& b : buttons) {
    *b.action = new QAction(tr(b.text), this);
    (*b.action)->setShortcut(b.keys);
    (*b.action)->setShortcutContext(Qt::WindowShortcut);
    connect(*b.action, &QAction::triggered, this, [this, what = b.what] { skip(what); });
    *b.button = new QPushButton(tr(b.text), this);
    (*b.button)->setToolTip(
        QString("%1 (%2)").arg(tr(b.text), b.keys.toString(QKeySequence::NativeText)));
    connect(*b.button, &QPushButton::clicked, *b.action, &QAction::trigger);
    row->addWidget(*b.button);
  }
  stop_session_->setToolTip(tr("%1: the device moves to rest and the run ends (Esc stops at once)")
                                .arg(stop_session_->toolTip()));
  side->addLayout(row);
  layout->addLayout(side);
  connect(timeline_, &ProtocolTimeline::blockClicked, this, &ProtocolRunStrip::blockClicked);
  connect(&run_->bridge(), &EngineBridge::protocolSkipped, this, &ProtocolRunStrip::onSkipped);
  hide();
}

void ProtocolRunStrip::skip(ProtocolSkip what) {
  if (!run_->active() || !plan_) return;
  run_->bridge().requestProtocolSkip(what);
}

void ProtocolRunStrip::onSkipped(const QString& reason, ProtocolSkip what, double at_s) {
  static const char* kWords[] = {QT_TR_NOOP("the rest"), QT_TR_NOOP("the set"),
                                 QT_TR_NOOP("the rest of the session")};
  const QString words = tr(kWords[static_cast<int>(what)]);
  note_->show();
  if (reason.isEmpty()) {
    note_->setStyleSheet({});
    note_->setText(tr("Skipped %1 at %2").arg(words, QString::fromStdString(clockText(at_s))));
  } else {
    note_->setStyleSheet("color: #B03A00;");
    note_->setText(tr("Not skipped (%1): %2").arg(words, reason));
  }
  refresh();
}

void ProtocolRunStrip::refresh() {
  const EngineBridge& bridge = run_->bridge();
  std::shared_ptr<const ProtocolPlan> plan = run_->hasRun() ? bridge.protocolPlan() : nullptr;
  if (!plan) {
    if (plan_) note_->clear();
    note_->hide();
    plan_.reset();
    hide();
    return;
  }
  if (plan != plan_) {
    if (!plan_) {
      note_->clear();
      note_->hide();
    }
    plan_ = plan;
    timeline_->setPlan(plan_);
  }
  show();
  const double t_s = run_->history().empty() ? 0.0 : run_->history().endTime_s();
  const double t_protocol_s = t_s - bridge.protocolStart_s();
  const ProtocolPlace place = plan_->locate(t_protocol_s);
  timeline_->setNow(std::max(0.0, t_protocol_s));
  place_->setText(placeShortText(*plan_, place));
  place_->setToolTip(placeText(*plan_, place));
  const bool active = run_->active();
  const bool in_session = place.block >= 0;
  skip_rest_action_->setEnabled(active && in_session && place.phase == ProtocolPhase::Rest);
  skip_set_action_->setEnabled(active && in_session);
  stop_session_action_->setEnabled(active && place.session_left_s > 0.0);
  skip_rest_->setEnabled(skip_rest_action_->isEnabled());
  skip_set_->setEnabled(skip_set_action_->isEnabled());
  stop_session_->setEnabled(stop_session_action_->isEnabled());
}

}  // namespace kjosim::ui
