#pragma once
// Scoped dart markers. A marker is borrowed from its map's pool on construction and
// handed back, cleared, on destruction: a mark cannot leak past the scope that made it.
// Each marker owns its own bits, so two threads may use two markers on one (unchanging) map.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "morphomap/topology/dart.hpp"

namespace morphomap {

namespace detail {

/// The storage behind one marker: a bitset plus, while few darts are marked, the list of them,
/// so that clearing costs the number of marked darts rather than the size of the map.
struct MarkBits {
  std::vector<std::uint64_t> words;
  std::vector<Dart> touched;
  bool overflowed = false;
  std::vector<Dart> stack;  // scratch for orbit traversals driven by this marker

  void ensure(std::size_t darts) {
    const std::size_t n = (darts + 63) / 64;
    if (words.size() < n) words.resize(n, 0);
  }
  void clear();
};

class MarkerPool {
 public:
  std::unique_ptr<MarkBits> acquire(std::size_t darts);
  void release(std::unique_ptr<MarkBits> bits);

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<MarkBits>> free_;
};

}  // namespace detail

class GMap;

class DartMarker {
 public:
  /// kFewDarts: clearing costs the number of darts marked (the default, for orbits and
  /// neighbourhoods). kWholeMap: for traversals that mark every dart; clearing is one memset.
  enum Coverage : std::uint8_t { kFewDarts, kWholeMap };

  explicit DartMarker(const GMap& map, Coverage coverage = kFewDarts);
  ~DartMarker();
  DartMarker(const DartMarker&) = delete;
  DartMarker& operator=(const DartMarker&) = delete;

  bool is_marked(Dart d) const {
    const std::size_t w = d >> 6;
    return w < words_ && ((data_[w] >> (d & 63)) & 1u);
  }
  void mark(Dart d) {
    const std::size_t w = d >> 6;
    if (w >= words_) grow(w);
    const std::uint64_t bit = std::uint64_t{1} << (d & 63);
    if (data_[w] & bit) return;
    data_[w] |= bit;
    if (!bits_->overflowed) note(d);
  }
  void unmark(Dart d) {
    const std::size_t w = d >> 6;
    if (w < words_) data_[w] &= ~(std::uint64_t{1} << (d & 63));
  }
  /// Marks every dart of the orbit of d over `mask`.
  void mark_orbit(Dart d, OrbitMask mask);
  /// Unmarks everything this marker marked.
  void clear() { bits_->clear(); }

  std::vector<Dart>& scratch_stack() { return bits_->stack; }
  /// The bit words (bit d % 64 of word d / 64), covering the capacity of the map when the marker
  /// was made: whole-map traversals set them directly in their inner loop. Marking a dart beyond
  /// that capacity through mark() may move them.
  std::uint64_t* words() { return data_; }

 private:
  void grow(std::size_t word);
  void note(Dart d) {
    if (bits_->touched.size() < limit_) {
      bits_->touched.push_back(d);
    } else {
      bits_->overflowed = true;
      bits_->touched.clear();
    }
  }

  const GMap& map_;
  std::unique_ptr<detail::MarkBits> bits_;
  std::uint64_t* data_;  // bits_->words.data(), cached: marking is the hot path of every traversal
  std::size_t words_;
  std::size_t limit_;
};

}  // namespace morphomap
