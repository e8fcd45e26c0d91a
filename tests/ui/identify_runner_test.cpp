// IdentifyRunner's job never calls into Qt: finished() is emitted on the UI thread (counted
// through a DirectConnection, which runs the slot on the emitting thread), once per start(),
// with the engine's outcome; one fit at a time; Cancel ends a running fit with "cancelled"; the
// destructor joins a fit still running and no signal follows it. In the ThreadSanitizer room.
#include <QMetaMethod>
#include <QThread>
#include <atomic>
#include <catch2/catch.hpp>
#include <memory>

#include "identify_support.h"
#include "ui/identify/identify_runner.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

std::shared_ptr<const Recording> sessionRecording() {
  Problems problems;
  auto rec = loadRecording(ui::test::identificationRecording(), {}, problems);
  REQUIRE(rec);
  return std::make_shared<const Recording>(std::move(*rec));
}

}  // namespace

TEST_CASE("IdentifyRunner delivers each fit once, on the UI thread; Cancel and the destructor",
          "[identify_runner]") {
  const auto recording = sessionRecording();
  const IdentifyOptions options = identifyOptionsFor(ui::test::identificationSession().profile);
  QThread* const ui_thread = QThread::currentThread();
  std::atomic<int> on_ui{0}, off_ui{0};
  std::optional<IdentifyOutcome> last;
  {
    IdentifyRunner runner;
    int own_signals = 0;  // finished() is its only signal: a new one must be counted here too
    const QMetaObject* meta = runner.metaObject();
    for (int i = meta->methodOffset(); i < meta->methodCount(); ++i) {
      if (meta->method(i).methodType() == QMetaMethod::Signal) ++own_signals;
    }
    REQUIRE(own_signals == 1);
    QObject::connect(
        &runner, &IdentifyRunner::finished, &runner,
        [&](const IdentifyOutcome& o) {
          (QThread::currentThread() == ui_thread ? on_ui : off_ui)++;
          last = o;
        },
        Qt::DirectConnection);

    REQUIRE(runner.start(recording, options));
    CHECK(runner.busy());
    CHECK_FALSE(runner.start(recording, options));  // one fit at a time
    REQUIRE(ui::test::waitUntil([&] { return on_ui + off_ui == 1; }, 20000));
    CHECK_FALSE(runner.busy());
    REQUIRE(last);
    REQUIRE(last->fit);
    CHECK(last->fit->samples_used > 0);

    // Cancel: a held fit (surely still running) ends with "cancelled".
    auto hold = std::make_shared<std::atomic<bool>>(true);
    runner.holdForTests(hold);
    REQUIRE(runner.start(recording, options));
    ui::test::spin(20);
    runner.cancel();
    REQUIRE(ui::test::waitUntil([&] { return on_ui + off_ui == 2; }, 2000));
    CHECK_FALSE(last->fit);
    CHECK(last->refusal == "cancelled");

    // Going away while a fit runs: joined, nothing delivered after.
    REQUIRE(runner.start(recording, options));
  }
  ui::test::spin(50);
  CHECK(on_ui == 2);
  CHECK(off_ui == 0);
}
