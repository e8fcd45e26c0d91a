#include "ui/widgets/worker_mailbox.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace kjosim::ui {

void lowerWorkerPriority() {
#ifdef __linux__
  // Per thread on Linux (the tid, not the process): the UI thread keeps its priority.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5);
#endif
}

}  // namespace kjosim::ui
