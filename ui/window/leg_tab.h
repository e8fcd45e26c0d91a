// The Leg tab in the window (issue 25): where it sits and what it is wired to.
//
// It is a setup tab beside the charts (after Controller): at 1024×700 that gives the leg ~450×420
// px with its buttons, where a chart cell would give it 270×150, and the charts keep their cells,
// so nothing moves when it is shown. During a run the Patient and Exercise tabs are locked, so
// Start shows the Leg tab when one of those is in front (the Controller tab, where gains change
// live, stays).
//
// UI thread only.
#pragma once

class QTabWidget;
class QTimer;

namespace kjosim::ui {

class ChartsPanel;
class LegPanel;
class RehearsePanel;
class RunController;
class ScenarioModel;

/// Inserts the Leg tab at `index` of `tabs` and wires it: the setup shown (model), the run's
/// rows, state and comparisons (run), the touch to the engine thread (run->bridge()), the
/// charts' shared cursor both ways, Rehearse's "Replay in the leg view", "Open recording…"'s file
/// dialog, and `frame` (the window's frame timer) for a playing replay.
LegPanel* addLegTab(QTabWidget* tabs, int index, ScenarioModel* model, RunController* run,
                    ChartsPanel* charts, RehearsePanel* rehearse, QTimer* frame);

}  // namespace kjosim::ui
