#include "ui/identify/identify_runner.h"

#include <thread>

namespace kjosim::ui {

IdentifyRunner::IdentifyRunner(QObject* parent)
    : QObject(parent), job_({{}, [this](IdentifyOutcome done) { emit finished(done); }}) {}

IdentifyRunner::~IdentifyRunner() = default;  // job_ abandons the fit: cancels and joins

bool IdentifyRunner::start(std::shared_ptr<const Recording> recording,
                           const IdentifyOptions& options) {
  if (job_.busy() || !recording) return false;
  return job_.start([recording, options, hold = hold_](Job::Context& job) {
    while (hold && hold->load() && !job.cancelled()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (job.cancelled()) return IdentifyOutcome{std::nullopt, "cancelled"};
    return identifyPlant(*recording, options, &job.cancelFlag());
  });
}

}  // namespace kjosim::ui
