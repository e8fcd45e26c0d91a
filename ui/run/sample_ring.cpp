#include "ui/run/sample_ring.h"

namespace kjosim::ui {

namespace {
std::size_t roundUpToPowerOfTwo(std::size_t n) {
  std::size_t p = 2;
  while (p < n) p <<= 1;
  return p;
}
}  // namespace

SampleRing::SampleRing(std::size_t capacity)
    : slots_(roundUpToPowerOfTwo(capacity)), mask_(slots_.size() - 1) {}

std::size_t SampleRing::freeSpace() const {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  const std::size_t tail = tail_.load(std::memory_order_acquire);
  return slots_.size() - (head - tail);
}

bool SampleRing::push(const Sample& row) {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  const std::size_t tail = tail_.load(std::memory_order_acquire);  // slot reuse after the pop
  if (head - tail >= slots_.size()) return false;
  slots_[head & mask_] = row;
  head_.store(head + 1, std::memory_order_release);  // publishes the row
  return true;
}

std::size_t SampleRing::popInto(std::vector<Sample>& out, std::size_t max_rows) {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  const std::size_t head = head_.load(std::memory_order_acquire);  // sees the rows written
  std::size_t n = head - tail;
  if (n > max_rows) n = max_rows;
  out.reserve(out.size() + n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(slots_[(tail + i) & mask_]);
  tail_.store(tail + n, std::memory_order_release);  // hands the slots back
  return n;
}

std::size_t SampleRing::size() const {
  const std::size_t tail = tail_.load(std::memory_order_acquire);
  const std::size_t head = head_.load(std::memory_order_acquire);
  return head >= tail ? head - tail : 0;
}

void SampleRing::clear() {
  tail_.store(head_.load(std::memory_order_acquire), std::memory_order_release);
}

}  // namespace kjosim::ui
