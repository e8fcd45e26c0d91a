#include "ui/setup/start_angle_default.h"

#include <QComboBox>
#include <cmath>
#include <stdexcept>

#include "engine/io/io.h"
#include "engine/run/device_presets.h"
#include "ui/setup/field_form.h"
#include "ui/setup/trajectory_panel.h"

namespace kjosim::ui {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;
const QString kKey = "theta0_deg";
const QString kStartKey = "start";
}  // namespace

StartAngleDefault::StartAngleDefault(TrajectoryPanel* trajectory, FieldForm* run_form)
    : QObject(trajectory), trajectory_(trajectory), run_form_(run_form) {
  last_auto_ = run_form_->text(kKey);
  last_auto_start_ = run_form_->text(kStartKey);
  // A start the user picks is theirs even when it equals what the rule last wrote (activated:
  // user input only, never a programmatic change).
  if (auto* combo = qobject_cast<QComboBox*>(run_form_->editor(kStartKey)))
    connect(combo, &QComboBox::activated, this, [this] { user_start_ = true; });
  connect(trajectory_, &TrajectoryPanel::changed, this, &StartAngleDefault::follow);
  follow();
}

std::optional<double> StartAngleDefault::defaultTheta0_deg(const TrajectorySpec& spec) {
  if (exerciseDefaultStart(spec) == StartMode::Paper) return 0.0;  // the paper's θ(0)
  try {
    const auto tr = makeTrajectory(spec);
    const double a = tr->sample(0.0).angle_rad * kRadToDeg;
    if (!std::isfinite(a)) return std::nullopt;
    return std::round(a * 1e6) / 1e6;  // 90, not 90.00000000000001
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

StartMode StartAngleDefault::defaultStart(const TrajectorySpec& spec) {
  return exerciseDefaultStart(spec);
}

bool StartAngleDefault::userSet() const {
  return run_form_->text(kKey) != last_auto_;
}

bool StartAngleDefault::userSetStart() const {
  return user_start_ || run_form_->text(kStartKey) != last_auto_start_;
}

void StartAngleDefault::follow() {
  if (!trajectory_->problems().isEmpty()) return;
  if (!userSetStart()) {
    const QString start(
        kStartModeNames[static_cast<std::size_t>(defaultStart(trajectory_->spec()))].data());
    if (start != run_form_->text(kStartKey)) {
      last_auto_start_ = start;
      run_form_->setText(kStartKey, start);  // an edit of the run form: undoable like a pick
    }
  }
  if (userSet()) return;
  const auto want = defaultTheta0_deg(trajectory_->spec());
  if (!want) return;
  const QString text = QString::fromStdString(formatNumber(*want));
  last_auto_ = text;
  run_form_->setText(kKey, text);  // validates and emits the form's edited(): Start follows
}

}  // namespace kjosim::ui
