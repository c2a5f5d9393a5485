#include "PointPairDistances.generated.hpp"

#include <algorithm>

namespace morphomap_pack_core {

namespace {

// The parameter's pairs as the motion's point pairs (indices at least 0, the spec's min).
morphomap::PointPairs point_pairs_of(const std::vector<morphomap::IntPair>& given) {
  morphomap::PointPairs pairs;
  for (const auto& [a, b] : given) {
    if (a > 0xffffffffLL || b > 0xffffffffLL)
      throw morphomap::ComponentError("pairs: [" + std::to_string(a) + ", " + std::to_string(b) +
                                      "] is not a pair of point indices");
    pairs.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
  }
  return pairs;
}

}  // namespace

class PointPairDistances final : public PointPairDistancesBase {
 public:
  void save_state(StateWriter& archive) const override;
  void load_state(StateReader& archive) override;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;

  morphomap::PointPairs from_param_;
  bool converted_ = false;
  morphomap::PointPairs sequence_;       // the list `reached_` counts along
  std::vector<std::uint8_t> has_fired_;  // per pair of the list: fired at some frame
  std::size_t reached_ = 0;
};

void PointPairDistances::execute(const Params& param, const Inlets& in, Outlets& out) {
  const bool sequence = param.mode == Mode::sequence;
  if (!converted_) {
    from_param_ = point_pairs_of(param.pairs);
    converted_ = true;
  }
  const PointPairs& pairs = in.watched.empty() ? from_param_ : in.watched;
  // a new list starts afresh: no pair of it has fired yet
  if (pairs != sequence_) {
    sequence_ = pairs;
    has_fired_.assign(pairs.size(), 0);
    reached_ = 0;
  }
  const RestAndCurrentFrames sensed = rest_and_current_frames(motion(), frame(), param.rest_frame);
  const FrameView& now = sensed.now;
  const FrameView& rest = sensed.rest;
  const std::uint32_t n = now.size();
  out.fired.clear();
  double largest = 0.0;
  const auto threshold = static_cast<float>(param.threshold);
  // in a sequence, pair i may fire once pairs 0 .. i-1 have all fired: `open` is how far that holds
  bool open = true;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = pairs[i];
    check_pair_in_motion(pairs[i], n);
    const float d = glm::distance(now[a], now[b]);
    const float r = param.relative ? glm::distance(rest[a], rest[b]) : 1.0f;
    const float value = param.relative ? (r > 0.0f ? d / r : 0.0f) : d;
    largest = std::max(largest, static_cast<double>(value));
    const bool over = value > threshold;
    if (over && (open || !sequence)) {
      out.fired.push_back(pairs[i]);
      if (!has_fired_[i]) {
        has_fired_[i] = 1;
        ++reached_;
      }
    }
    open = open && has_fired_[i];
  }
  out.reached = static_cast<std::int64_t>(reached_);
  out.max_stretch = largest;
}

void PointPairDistances::save_state(StateWriter& archive) const {
  // from_param_ is converted again on a fresh instance; what the sequence has reached is real
  // state.
  archive.write(sequence_);
  archive.write(has_fired_);
  archive.write(static_cast<std::uint64_t>(reached_));
}

void PointPairDistances::load_state(StateReader& archive) {
  archive.read(sequence_);
  archive.read(has_fired_);
  std::uint64_t reached = 0;
  archive.read(reached);
  reached_ = static_cast<std::size_t>(reached);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::PointPairDistances)
