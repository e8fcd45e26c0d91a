// The Protocol tab in the window (issue 27): where it sits and what it is wired to.
//
// The tab comes after the others (its blocks use the Patient tab's profile and the Exercise tab's
// exercise, and the numbered tabs keep their places). Its protocol is part of the undo history
// (EditHistory::setProtocolPart). File > Open protocol… and Save protocol as… read and write
// protocol files (ui/protocol/protocol_files.h); an opened protocol puts its profile, controller
// and run settings into the other tabs in the same undo step. Above the charts the run strip
// shows the session's place with the skip buttons while a protocol runs; the results table
// follows the run's per-block metrics, and selecting a block (in the table or on a timeline)
// zooms the charts to its window.
//
// UI thread only.
#pragma once

#include <QString>

#include "engine/io/io.h"

class QAction;
class QSplitter;
class QTabWidget;
class QWidget;

namespace kjosim::ui {

class ChartsPanel;
class EditHistory;
class ProtocolPanel;
class ProtocolRunStrip;
class RunController;
class ScenarioModel;
class ScenarioViews;
class VerdictBanner;

struct ProtocolTabParts {
  QWidget* window = nullptr;  // dialogs' parent, the shortcuts' window
  QTabWidget* tabs = nullptr;
  QSplitter* splitter = nullptr;  // the charts' splitter: the strip goes above the charts
  ScenarioModel* model = nullptr;
  ScenarioViews* views = nullptr;
  EditHistory* history = nullptr;
  RunController* run = nullptr;
  ChartsPanel* charts = nullptr;
  VerdictBanner* banner = nullptr;  // a block's suggestions act through it (suggestion_actions.h)
};

struct ProtocolTab {
  ProtocolPanel* panel = nullptr;
  ProtocolRunStrip* strip = nullptr;
  QAction* open = nullptr;  // File > Open protocol…
  QAction* save = nullptr;  // File > Save protocol as…
};

ProtocolTab addProtocolTab(const ProtocolTabParts& parts, const ProfileDirs& dirs);

/// Opens a protocol file into the setup (one undo step); false and the problems.
bool openProtocolInto(const ProtocolTabParts& parts, ProtocolPanel* panel, const QString& path,
                      const ProfileDirs& dirs, QString* error);

}  // namespace kjosim::ui
