// Controller changes during a run: "at t_s, set NAME to VALUE" (a session's `controller_changes`,
// or a gain the user applied in the GUI while the run was going).
//
// The controller's parameters are configuration (const during a control step, STYLE); a change
// is applied *between* two control steps: before the row at the first control instant
// t_n = n h >= t_s, so that row and every later one use the new value. The simulation records
// each applied change with that t_n, so a session carrying the record reproduces the run bit for
// bit (t_n written with shortest round-trip digits reads back as the same double).
//
// Names: the controller's live fields (FieldTraits::live in visitFields(ControllerParams), read
// through the field index): the laws' gains but beta (controllerGainNames(): rho k alpha Mbar
// lambda eta mu gamma chi_n phi ...), i_max (the drive's current limit, A), the other live
// numbers (e.g. itsmc_error_floor_rad, sign_smoothing_rad_s), and "switching" whose value is a
// token (pseudo | sign | sat | tanh). The fields that are not live (type, beta, regressor, psi0,
// adaptation_when_saturated) can only change between runs. A name may also be written as
// `kjosim-cli run --set` takes it (scenario_fields.h): "controller.rho", "drive.i_max_A", a key
// alone where one changeable field has it; canonicalChangeName() gives the name above. Pure
// functions; any thread.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/control/controller.h"
#include "engine/model/profile.h"

namespace kjosim {

struct ControllerChange {
  double t_s = 0.0;    // simulated time the change takes effect from, s
  std::string name;    // see the header comment; a session file's is canonicalChangeName()
  double value = 0.0;  // the new value, in the field's unit (numbers)
  std::string token;   // the new token for "switching" (value unused)
  /// "1.5" or "sign".
  std::string valueText() const;
  bool operator==(const ControllerChange& o) const {
    return t_s == o.t_s && name == o.name && value == o.value && token == o.token;
  }
};

/// The most changes a run (and so a session) may hold, scheduled and live together. A clinician
/// changes gains by hand a few times to a few dozen times in a session; 1000 is far above that
/// (one change every 4 s for an hour), yet keeps what every reader of a session does per change
/// (the checks, the report's table and chart marks) small. A session with more is refused at
/// load; a live change that would pass it is refused with the reason (the run keeps going).
constexpr std::size_t kMaxControllerChanges = 1000;

/// "20000 changes; a session holds at most 1000", or "" when `count` is within the cap.
std::string controllerChangeCountProblem(std::size_t count);

/// Every name a change may carry, in the order of `--set` (then the extra fields).
const std::vector<std::string>& controllerChangeNames();

/// The name of controllerChangeNames() (or of a field that is not live) that `name` names
/// ("controller.rho" -> "rho", "drive.i_max_A" -> "i_max"); `name` itself when it names no
/// field, or several.
std::string canonicalChangeName(const std::string& name);

/// Applies one change (its time is ignored) to the parameters and the drive. Returns "" when
/// applied, else the reason (unknown name, beta, a value that breaks the field's rule); nothing
/// is changed then.
std::string applyControllerChange(const ControllerChange& change, ControllerParams& params,
                                  Profile& profile);

/// The changes that turn `from` into `to` (the live fields only, FieldTraits::live: the numbers
/// in field order, then `switching`), all at t_s.
std::vector<ControllerChange> diffControllerParams(const ControllerParams& from,
                                                   const ControllerParams& to, double t_s);

/// Whether two parameter sets are the same in every field, live or not (the Tune page: is the
/// tuned set the one the controller has?).
bool sameControllerSettings(const ControllerParams& a, const ControllerParams& b);

/// Checks a schedule against the run it belongs to: known names, finite values within each
/// field's rule (applied in order from the initial parameters), 0 <= t_s <= duration_s (any
/// t_s >= 0 for a continuous run), times that never decrease, and no name twice at one time.
/// One FieldProblem per problem, path "controller_changes[i]"; more than kMaxControllerChanges
/// is one problem at "controller_changes" and nothing else is checked.
FieldProblems checkControllerChanges(const std::vector<ControllerChange>& changes,
                                     const ControllerParams& initial, const Profile& profile,
                                     double duration_s, bool continuous);

}  // namespace kjosim
