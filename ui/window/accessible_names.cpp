#include "ui/window/accessible_names.h"

#include <QCoreApplication>
#include <QWidget>

namespace kjosim::ui {

namespace {
struct ControlName {
  const char* object;       // QObject::objectName()
  const char* name;         // what a screen reader says first
  const char* description;  // what it says when asked for more
};
// QT_TRANSLATE_NOOP: lupdate sees the texts; nameUnlabelledControls() translates them.
constexpr ControlName kNames[] = {
    {"legEffortSize", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Push torque"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The torque of Patient resists and Patient helps, in newton metres")},
    {"legReplaySource", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Run to replay"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "This run, a comparison or an opened recording, shown in the leg view")},
    {"legReplaySlider", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Replay time"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The time of the run the leg view and the charts' cursor show; arrow "
                       "keys step, Page Up and Page Down jump")},
    {"rehearseMembers", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Number of patients"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "How many likely patients the rehearsal runs, the profile itself included")},
    {"rehearseSeed", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Seed"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The same seed gives the same patients, here and on the command line")},
    {"protocolName", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Protocol name"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The protocol's name in its file, the report and the results")},
    {"protocolBlocks", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Blocks"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The protocol's blocks in the order they run; the fields below edit the "
                       "one selected")},
    {"legSpasmKind", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Spasm kind"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "Flexor: the spasm bends the knee; extensor: it straightens it")},
    {"legReplaySpeed", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Replay speed"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Simulated seconds per second of the replay")},
    {"compareController", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Controller to compare"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The control law of the comparison run, on the same patient and exercise")},
    {"compareSwitching",
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Switching function to compare"),
     QT_TRANSLATE_NOOP(
         "kjosim::AccessibleNames",
         "The switching function of the comparison run (for the laws that have one)")},
    {"compareTable", QT_TRANSLATE_NOOP("kjosim::AccessibleNames", "Runs compared"),
     QT_TRANSLATE_NOOP("kjosim::AccessibleNames",
                       "The verdict and metrics of this run and each comparison, one column each")},
};
}  // namespace

void nameUnlabelledControls(QWidget* root) {
  for (const ControlName& c : kNames) {
    for (QWidget* w : root->findChildren<QWidget*>(QString::fromLatin1(c.object))) {
      if (!w->accessibleName().isEmpty()) continue;
      w->setAccessibleName(QCoreApplication::translate("kjosim::AccessibleNames", c.name));
      w->setAccessibleDescription(
          QCoreApplication::translate("kjosim::AccessibleNames", c.description));
    }
  }
}

}  // namespace kjosim::ui
