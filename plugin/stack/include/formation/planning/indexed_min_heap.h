#pragma once

#include <cstdint>
#include <vector>

namespace formation {

/// A binary min-heap over the integers 0..capacity-1, each present at most once with a
/// key that can be raised or lowered in place. Ties are broken by the smaller index, so
/// the order of processing is deterministic. For grid searches that keep exactly the
/// inconsistent cells queued, instead of leaving outdated duplicates in a plain heap.
class IndexedMinHeap {
 public:
  explicit IndexedMinHeap(std::size_t capacity) : position_(capacity, kAbsent), key_(capacity, 0.0) {}

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  bool contains(std::uint32_t item) const { return position_[item] != kAbsent; }
  std::uint32_t top() const { return heap_.front(); }
  double top_key() const { return key_[heap_.front()]; }

  /// Inserts `item` with `key`, or moves it to `key` if it is present.
  void set(std::uint32_t item, double key) {
    if (!contains(item)) {
      key_[item] = key;
      position_[item] = static_cast<std::int32_t>(heap_.size());
      heap_.push_back(item);
      sift_up(heap_.size() - 1);
      return;
    }
    const double old = key_[item];
    key_[item] = key;
    if (less(key, item, old, item)) {
      sift_up(static_cast<std::size_t>(position_[item]));
    } else {
      sift_down(static_cast<std::size_t>(position_[item]));
    }
  }

  /// Removes `item` if present.
  void erase(std::uint32_t item) {
    if (!contains(item)) return;
    const std::size_t at = static_cast<std::size_t>(position_[item]);
    const std::uint32_t last = heap_.back();
    heap_.pop_back();
    position_[item] = kAbsent;
    if (at == heap_.size()) return;
    heap_[at] = last;
    position_[last] = static_cast<std::int32_t>(at);
    sift_up(at);
    sift_down(static_cast<std::size_t>(position_[last]));
  }

  void pop() { erase(heap_.front()); }

  void clear() {
    for (const std::uint32_t item : heap_) position_[item] = kAbsent;
    heap_.clear();
  }

 private:
  static constexpr std::int32_t kAbsent = -1;

  static bool less(double ka, std::uint32_t a, double kb, std::uint32_t b) { return ka < kb || (ka == kb && a < b); }
  bool less_at(std::size_t i, std::size_t j) const {
    return less(key_[heap_[i]], heap_[i], key_[heap_[j]], heap_[j]);
  }
  void swap_at(std::size_t i, std::size_t j) {
    std::swap(heap_[i], heap_[j]);
    position_[heap_[i]] = static_cast<std::int32_t>(i);
    position_[heap_[j]] = static_cast<std::int32_t>(j);
  }
  void sift_up(std::size_t i) {
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!less_at(i, parent)) return;
      swap_at(i, parent);
      i = parent;
    }
  }
  void sift_down(std::size_t i) {
    for (;;) {
      const std::size_t left = 2 * i + 1, right = left + 1;
      std::size_t smallest = i;
      if (left < heap_.size() && less_at(left, smallest)) smallest = left;
      if (right < heap_.size() && less_at(right, smallest)) smallest = right;
      if (smallest == i) return;
      swap_at(i, smallest);
      i = smallest;
    }
  }

  std::vector<std::uint32_t> heap_;
  std::vector<std::int32_t> position_;
  std::vector<double> key_;
};

}  // namespace formation
