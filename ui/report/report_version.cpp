// The build's name in the report: the only file compiled with the git revision, which changes
// with every commit, so a new commit recompiles this one small file and not the report writer.
#include <QString>

#include "ui/report/report.h"

#ifndef KJOSIM_VERSION
#define KJOSIM_VERSION "unknown"
#endif
#ifndef KJOSIM_GIT_REVISION
#define KJOSIM_GIT_REVISION "unknown"
#endif

namespace kjosim::ui {

QString reportVersionText() {
  return QString("%1 (git %2)")
      .arg(QString::fromUtf8(KJOSIM_VERSION), QString::fromUtf8(KJOSIM_GIT_REVISION));
}

}  // namespace kjosim::ui
