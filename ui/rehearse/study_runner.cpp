#include "ui/rehearse/study_runner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace kjosim::ui {

StudyRunner::StudyRunner(QObject* parent)
    : QObject(parent),
      job_({[this](const Progress& p) {
              shown_ = p;
              emit progressed(p.done, p.total);
            },
            [this](std::shared_ptr<FinishedStudy> done) {
              shown_.done = done->result.runs_done;
              emit finished(std::shared_ptr<const FinishedStudy>(std::move(done)));
            }}) {}

StudyRunner::~StudyRunner() = default;  // job_ abandons the study: cancels and joins

bool StudyRunner::start(const Study& study, unsigned jobs) {
  if (job_.busy()) return false;
  shown_ = Progress{0, study.runs()};
  return job_.start([study, jobs](Job::Context& job) {
    const auto t0 = std::chrono::steady_clock::now();
    auto out = std::make_shared<FinishedStudy>();
    out->study = study;
    out->samples = sampleStudy(study);
    StudyRunOptions options;
    options.jobs = jobs;
    options.cancel = &job.cancelFlag();
    options.progress = [&job](long long done, long long total) {
      job.postProgress(Progress{done, total});
    };
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    out->jobs = std::min<unsigned>(jobs ? jobs : cores, kMaxStudyJobs);
    try {
      out->result = runStudy(study, options);
    } catch (const std::invalid_argument&) {
      // The study was prepared by the reader (prepareStudy), which refuses what runStudy would;
      // should it happen, the study ends with nothing run rather than take the window down.
      out->result.results.assign(static_cast<std::size_t>(study.runs()), MemberResult{});
      out->result.cancelled = true;
    }
    out->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  });
}

double StudyRunner::remaining_s() const {
  if (shown_.done <= 0 || shown_.total <= 0) return -1.0;
  return elapsed_s() * static_cast<double>(shown_.total - shown_.done) /
         static_cast<double>(shown_.done);
}

}  // namespace kjosim::ui
