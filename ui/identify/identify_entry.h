// The Patient tab's way into identification: a button "Identify from a recording…" under the
// profile's device choice, which opens the identify dialog (made on first use, kept with its
// recording while the window lives). Locked with the profile while a run is active.
//
// UI thread only.
#pragma once

#include "engine/io/io.h"

class QAction;
class QPushButton;

namespace kjosim::ui {

class IdentifyDialog;
class ProfilePanel;
class ScenarioModel;
class ScenarioViews;

/// Puts the button into `profile`'s panel; returns it (its objectName is "identifyButton").
/// `undo` (Edit > Undo) is added to the dialog too, so Ctrl+Z there takes back "Use for this
/// patient" without going back to the main window.
QPushButton* addIdentifyButton(ProfilePanel* profile, ScenarioModel* model, ScenarioViews* views,
                               const ProfileDirs& dirs, QAction* undo = nullptr);
/// The dialog the button opened, or null before the first click.
IdentifyDialog* identifyDialogOf(QPushButton* button);

}  // namespace kjosim::ui
