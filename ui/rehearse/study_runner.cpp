#include "ui/rehearse/study_runner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace kjosim::ui {

StudyRunner::StudyRunner(QObject* parent) : QObject(parent) {
  poll_.setInterval(kPollInterval);
  connect(&poll_, &QTimer::timeout, this, &StudyRunner::poll);
}

StudyRunner::~StudyRunner() {
  cancel_ = true;
  join();
}

void StudyRunner::join() {
  if (thread_.joinable()) thread_.join();
}

bool StudyRunner::start(const Study& study, unsigned jobs) {
  if (busy_) return false;
  join();  // the last study's thread has left its last statement (its outcome was taken)
  busy_ = true;
  cancel_ = false;
  done_ = 0;
  total_ = study.runs();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    mail_done_ = 0;
    mail_total_ = total_;
    mail_progress_ = false;
    mail_outcome_.reset();
  }
  clock_.start();
  last_progress_ms_ = -1;
  thread_ = std::thread([this, study, jobs] {
#ifdef __linux__
    // Below the UI thread (nice +5; runStudy's workers, started from here, inherit it): the
    // study keeps every core busy and the UI thread must still get one at once.
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5);
#endif
    const auto t0 = std::chrono::steady_clock::now();
    auto out = std::make_shared<FinishedStudy>();
    out->study = study;
    out->samples = sampleStudy(study);
    StudyRunOptions options;
    options.jobs = jobs;
    options.cancel = &cancel_;
    options.progress = [this](long long done, long long total) {
      std::lock_guard<std::mutex> lock(mutex_);  // quick: two numbers into the mailbox
      mail_done_ = done;
      mail_total_ = total;
      mail_progress_ = true;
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
    std::lock_guard<std::mutex> lock(mutex_);
    mail_outcome_ = std::move(out);
  });
  poll_.start();
  return true;
}

void StudyRunner::cancel() {
  cancel_ = true;
}

double StudyRunner::elapsed_s() const {
  return busy_ ? static_cast<double>(clock_.nsecsElapsed()) * 1e-9 : last_elapsed_s_;
}

double StudyRunner::remaining_s() const {
  if (done_ <= 0 || total_ <= 0) return -1.0;
  return elapsed_s() * static_cast<double>(total_ - done_) / static_cast<double>(done_);
}

void StudyRunner::poll() {
  std::shared_ptr<FinishedStudy> outcome;
  bool progress = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (mail_progress_) {
      done_ = mail_done_;
      total_ = mail_total_;
      mail_progress_ = false;
      progress = true;
    }
    outcome.swap(mail_outcome_);
  }
  const qint64 now_ms = clock_.elapsed();
  if (progress && (outcome || last_progress_ms_ < 0 ||
                   now_ms - last_progress_ms_ >= kProgressInterval.count())) {
    last_progress_ms_ = now_ms;
    emit progressed(done_, total_);
  }
  if (!outcome) return;
  join();  // the worker has left its last statement: returns at once
  poll_.stop();
  last_elapsed_s_ = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
  done_ = outcome->result.runs_done;
  busy_ = false;
  emit finished(std::shared_ptr<const FinishedStudy>(std::move(outcome)));
}

}  // namespace kjosim::ui
