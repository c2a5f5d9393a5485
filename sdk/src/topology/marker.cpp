#include "morphomap/topology/marker.hpp"

#include <algorithm>

#include "morphomap/topology/gmap.hpp"
#include "morphomap/topology/traversal.hpp"

namespace morphomap {

namespace detail {

void MarkBits::clear() {
  if (overflowed) {
    std::fill(words.begin(), words.end(), 0);
  } else {
    for (const Dart d : touched) words[d >> 6] &= ~(std::uint64_t{1} << (d & 63));
  }
  touched.clear();
  overflowed = false;
  stack.clear();
}

std::unique_ptr<MarkBits> MarkerPool::acquire(std::size_t darts) {
  std::unique_ptr<MarkBits> bits;
  {
    std::lock_guard lock(mutex_);
    if (!free_.empty()) {
      bits = std::move(free_.back());
      free_.pop_back();
    }
  }
  if (!bits) bits = std::make_unique<MarkBits>();
  bits->ensure(darts);
  return bits;
}

void MarkerPool::release(std::unique_ptr<MarkBits> bits) {
  bits->clear();
  std::lock_guard lock(mutex_);
  free_.push_back(std::move(bits));
}

}  // namespace detail

DartMarker::DartMarker(const GMap& map, Coverage coverage)
    : map_(map),
      bits_(map.marker_pool().acquire(map.capacity())),
      data_(bits_->words.data()),
      words_(bits_->words.size()),
      limit_(map.capacity() / 64 + 64) {
  if (coverage == kWholeMap) bits_->overflowed = true;  // cleared by one memset, no list kept
}

void DartMarker::grow(std::size_t word) {
  bits_->words.resize(word + 1, 0);
  data_ = bits_->words.data();
  words_ = bits_->words.size();
}

DartMarker::~DartMarker() { map_.marker_pool().release(std::move(bits_)); }

void DartMarker::mark_orbit(Dart d, OrbitMask mask) {
  auto ignore = [](Dart) {};
  if (!is_marked(d)) detail::walk_marked(map_, d, mask & all_alphas(map_.dimension()), *this, ignore);
}

}  // namespace morphomap
