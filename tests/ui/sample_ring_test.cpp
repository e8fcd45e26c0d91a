// SampleRing: order, capacity, and a producer/consumer stress test meant for ThreadSanitizer
// (build with the "tsan" preset): every row arrives exactly once, in order.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "ui/run/sample_ring.h"

using kjosim::Sample;
using kjosim::ui::SampleRing;

namespace {
Sample row(long long i) {
  Sample s{};
  s.t_s = static_cast<double>(i);
  s.theta_rad = static_cast<double>(i) * 0.5;  // a second field checks whole-row copies
  return s;
}
}  // namespace

TEST_CASE("SampleRing keeps order and refuses rows when full", "[sample_ring]") {
  SampleRing ring(5);  // rounded up to 8
  REQUIRE(ring.capacity() == 8);
  for (int i = 0; i < 8; ++i) REQUIRE(ring.push(row(i)));
  REQUIRE(ring.freeSpace() == 0);
  REQUIRE_FALSE(ring.push(row(99)));  // full: nothing stored, the producer must wait for a drain
  std::vector<Sample> out;
  REQUIRE(ring.popInto(out, 3) == 3);
  REQUIRE(ring.freeSpace() == 3);
  for (int i = 8; i < 11; ++i) REQUIRE(ring.push(row(i)));
  REQUIRE(ring.popInto(out) == 8);
  REQUIRE(out.size() == 11);
  for (int i = 0; i < 11; ++i) {
    REQUIRE(out[static_cast<std::size_t>(i)].t_s == i);
    REQUIRE(out[static_cast<std::size_t>(i)].theta_rad == i * 0.5);
  }
  REQUIRE(ring.size() == 0);
}

TEST_CASE("SampleRing under a producer/consumer stress test", "[sample_ring]") {
  constexpr long long kRows = 2'000'000;
  SampleRing ring(1024);  // small, so the ring is full and empty very often
  std::atomic<bool> producer_done{false};
  long long full_hits = 0;
  std::thread producer([&] {
    for (long long i = 0; i < kRows;) {
      if (ring.push(row(i))) {
        ++i;
      } else {
        ++full_hits;
        std::this_thread::yield();
      }
    }
    producer_done = true;
  });
  std::vector<Sample> got;
  long long expected = 0;
  bool in_order = true;
  while (expected < kRows) {
    got.clear();
    ring.popInto(got, 777);  // odd batch sizes exercise the wrap-around
    for (const Sample& s : got) {
      if (s.t_s != static_cast<double>(expected) ||
          s.theta_rad != static_cast<double>(expected) * 0.5) {
        in_order = false;
      }
      ++expected;
    }
    if (got.empty()) std::this_thread::yield();
  }
  producer.join();
  REQUIRE(producer_done);
  REQUIRE(in_order);
  REQUIRE(expected == kRows);
  REQUIRE(ring.size() == 0);
  INFO("producer found the ring full " << full_hits << " times");
  SUCCEED();
}
