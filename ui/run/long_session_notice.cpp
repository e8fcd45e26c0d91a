#include "ui/run/long_session_notice.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <cmath>

#include "engine/control/control_law.h"
#include "ui/run/run_controller.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/scenario_model.h"

namespace kjosim::ui {

void ChatteringWindows::clear() {
  *this = ChatteringWindows(window_s_);
}

void ChatteringWindows::closeBucket() {
  if (closed_ < window_s_) first_variation_A_ += bucket_variation_A_;
  latest_.push_back(bucket_variation_A_);
  if (static_cast<int>(latest_.size()) > window_s_) latest_.pop_front();
  ++closed_;
  bucket_variation_A_ = 0.0;
}

void ChatteringWindows::add(double t_s, double current_A) {
  if (any_ && t_s <= last_t_s_) clear();  // a new run
  if (any_) {
    // The pair (last row, this row) belongs to the second its first row is in.
    const auto second = static_cast<long long>(std::floor(last_t_s_ + 1e-9));
    while (bucket_ < second) {
      closeBucket();
      ++bucket_;
    }
    bucket_variation_A_ += std::fabs(current_A - last_i_A_);
  }
  any_ = true;
  last_t_s_ = t_s;
  last_i_A_ = current_A;
}

std::optional<double> ChatteringWindows::first_A_per_s() const {
  if (closed_ < window_s_) return std::nullopt;
  return first_variation_A_ / window_s_;
}

std::optional<double> ChatteringWindows::latest_A_per_s() const {
  if (static_cast<int>(latest_.size()) < window_s_) return std::nullopt;
  double sum = 0.0;
  for (double v : latest_) sum += v;
  return sum / window_s_;
}

LongSessionNotice::LongSessionNotice(ScenarioModel* model, RunController* run,
                                     ControllerPanel* controller, QWidget* parent)
    : QFrame(parent), model_(model), controller_(controller) {
  setObjectName("longSessionNotice");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(10, 4, 6, 4);
  label_ = new QLabel(this);
  label_->setWordWrap(true);
  fix_ = new QPushButton(tr("Keep it smooth (χ floor 0.01)"), this);
  fix_->setObjectName("longSessionFix");
  fix_->setToolTip(
      tr("Sets the χ floor (chi_min, beyond the paper) to 0.01 rad/s in the Controller tab: the "
         "pseudo-sign keeps its smoothing for the whole session (the default exercise over 300 s: "
         "0.7 A/s of chattering in the last minute instead of 112 A/s). Before a run, Edit > Undo "
         "takes it back; during a run it is applied at once and recorded with the run."));
  layout->addWidget(label_, 1);
  layout->addWidget(fix_);
  setToolTip(
      tr("The paper's pseudo-sign s/(|s| + χ(t)) smooths the motor current with χ(t) = 1/(1 + tⁿ), "
         "which fades as the session goes on: after a few minutes it acts like the plain sign and "
         "the current chatters (switches back and forth) more and more. Chattering is the total "
         "change of the motor current per second, as the verdict measures it."));
  hide();
  connect(model_, &ScenarioModel::scenarioChanged, this, &LongSessionNotice::updateText);
  connect(run, &RunController::rowsDrained, this, &LongSessionNotice::addRows);
  connect(fix_, &QPushButton::clicked, this, [this] {
    // Typed into the field as a user would: an undoable edit, or a live change during a run.
    controller_->controllerForm()->setText("chi_min", QLocale().toString(kFixChiMin));
  });
  updateText();
}

bool LongSessionNotice::applies(const Scenario& sc) {
  return sc.run.continuous && controlLaw(sc.controller.type).uses("chi_min") &&
         sc.controller.switching == SwitchingFunction::PseudoSign && sc.controller.chi_min == 0.0;
}

QString LongSessionNotice::text() const {
  return isHidden() ? QString() : label_->text();
}

void LongSessionNotice::addRows(const std::vector<Sample>& rows) {
  for (const Sample& r : rows) windows_.add(r.t_s, r.current_A);
  if (!isHidden()) updateText();
}

void LongSessionNotice::updateText() {
  if (!applies(model_->scenario())) {
    hide();
    return;
  }
  QString figures;
  const auto first = windows_.first_A_per_s();
  const auto latest = windows_.latest_A_per_s();
  if (first && latest) {
    figures = tr(" Chattering: first %1 s %2 A/s, last %1 s %3 A/s.")
                  .arg(windows_.window_s())
                  .arg(QLocale().toString(*first, 'f', 1), QLocale().toString(*latest, 'f', 1));
  }
  if (figures == shown_figures_ && !label_->text().isEmpty() && !isHidden()) return;
  shown_figures_ = figures;
  label_->setText(tr("<b>Long session:</b> the paper's pseudo-sign smooths the "
                     "current less and less, so it chatters more the longer it "
                     "runs.") +
                  figures);
  show();
}

}  // namespace kjosim::ui
