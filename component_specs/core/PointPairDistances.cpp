#include "PointPairDistances.generated.hpp"

#include <algorithm>
#include <cctype>

namespace morphomap_pack_core {

namespace {

// "a-b c-d, e-f": AFS point index pairs, separated by spaces or commas.
morphomap::PointPairs parse_point_pairs(const std::string& text) {
  morphomap::PointPairs pairs;
  std::size_t i = 0;
  const auto skip = [&] {
    while (i < text.size() && (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == ','))
      ++i;
  };
  const auto number = [&](const char* what) {
    const std::size_t start = i;
    std::uint64_t value = 0;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) &&
           value <= 0xffffffffu)
      value = value * 10 + static_cast<std::uint64_t>(text[i++] - '0');
    if (i == start || value > 0xffffffffu)
      throw morphomap::ComponentError("pairs '" + text + "': expected " + what +
                                      " (a point index) at character " + std::to_string(start) +
                                      ", as in \"0-1 5-6\"");
    return static_cast<std::uint32_t>(value);
  };
  for (skip(); i < text.size(); skip()) {
    const std::uint32_t a = number("the first point of a pair");
    if (i >= text.size() || text[i] != '-')
      throw morphomap::ComponentError("pairs '" + text + "': expected '-' at character " +
                                      std::to_string(i) + ", as in \"0-1 5-6\"");
    ++i;
    pairs.push_back({a, number("the second point of a pair")});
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
  bool parsed_ = false;
  morphomap::PointPairs sequence_;       // the list `reached_` counts along
  std::vector<std::uint8_t> has_fired_;  // per pair of the list: fired at some frame
  std::size_t reached_ = 0;
};

void PointPairDistances::execute(const Params& param, const Inlets& in, Outlets& out) {
  const bool sequence = param.mode == "sequence";
  if (!sequence && param.mode != "set")
    throw ComponentError("mode '" + param.mode + "': expected set or sequence");
  if (!parsed_) {
    from_param_ = parse_point_pairs(param.pairs);
    parsed_ = true;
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
  // from_param_ is re-parsed on a fresh instance; what the sequence has reached is real state.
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
