// Engine -> UI sample transport: a single-producer / single-consumer ring of engine rows.
//
// The engine thread is the only producer (freeSpace(), push()); the UI thread is the only
// consumer (popInto()). Two atomic indices, no lock: neither side ever blocks or waits on the
// other. When the ring is full the producer is told so (push() returns false) and stops stepping
// until the UI has drained it, so no row is lost and the engine never waits inside a step.
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

#include "engine/run/simulator.h"

namespace kjosim::ui {

class SampleRing {
 public:
  /// capacity is rounded up to a power of two (at least 2).
  explicit SampleRing(std::size_t capacity = std::size_t{1} << 16);
  SampleRing(const SampleRing&) = delete;
  SampleRing& operator=(const SampleRing&) = delete;

  std::size_t capacity() const { return slots_.size(); }

  // --- producer thread only ---
  std::size_t freeSpace() const;
  /// Appends one row; false (and nothing stored) when the ring is full.
  bool push(const Sample& row);

  // --- consumer thread only ---
  /// Moves up to max_rows rows, oldest first, to the end of out; returns how many.
  std::size_t popInto(std::vector<Sample>& out,
                      std::size_t max_rows = static_cast<std::size_t>(-1));

  /// Rows waiting (exact for the calling side, a snapshot for anyone else).
  std::size_t size() const;
  /// Empties the ring. Only while no producer is running (between runs).
  void clear();

 private:
  std::vector<Sample> slots_;
  std::size_t mask_;
  // Monotonic counters (never wrap in practice: 2^64 rows). head_ is written by the producer,
  // tail_ by the consumer; each sits on its own cache line so they do not false-share.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace kjosim::ui
