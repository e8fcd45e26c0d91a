#include "kjosim/ui/start_angle_default.h"

#include <cmath>
#include <stdexcept>

#include "kjosim/io.h"
#include "kjosim/ui/field_form.h"
#include "kjosim/ui/trajectory_panel.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
const QString kKey = "theta0_deg";

bool isPaperSinusoid(const TrajectorySpec& s) {
  const TrajectorySpec paper;
  return s.type == TrajectoryType::Sinusoid && s.offset_deg == paper.offset_deg &&
         s.amplitude_deg == paper.amplitude_deg && s.frequency_Hz == paper.frequency_Hz &&
         s.phase_deg == paper.phase_deg;
}
}  // namespace

StartAngleDefault::StartAngleDefault(TrajectoryPanel* trajectory, FieldForm* run_form)
    : QObject(trajectory), trajectory_(trajectory), run_form_(run_form) {
  last_auto_ = run_form_->text(kKey);
  connect(trajectory_, &TrajectoryPanel::changed, this, &StartAngleDefault::follow);
  follow();
}

std::optional<double> StartAngleDefault::defaultTheta0_deg(const TrajectorySpec& spec) {
  if (isPaperSinusoid(spec)) return 0.0;
  try {
    const auto tr = makeTrajectory(spec);
    const double a = tr->sample(0.0).angle_rad * kRadToDeg;
    if (!std::isfinite(a)) return std::nullopt;
    return std::round(a * 1e6) / 1e6;  // 90, not 90.00000000000001
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

bool StartAngleDefault::userSet() const {
  return run_form_->text(kKey) != last_auto_;
}

void StartAngleDefault::follow() {
  if (userSet() || !trajectory_->problems().isEmpty()) return;
  const auto want = defaultTheta0_deg(trajectory_->spec());
  if (!want) return;
  const QString text = QString::fromStdString(formatNumber(*want));
  last_auto_ = text;
  run_form_->setText(kKey, text);  // validates and emits the form's edited(): Start follows
}

}  // namespace kjosim::ui
