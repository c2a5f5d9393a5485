// @members
morphomap::PointPairs from_clusters_;  // candidate pairs derived from the clusters
std::uint64_t clusters_revision_ = ~std::uint64_t{0};

// @process
if (clusters.revision() != clusters_revision_) {
  from_clusters_.clear();
  for (const ClusterPair& k : clusters.neighbours())
    for (const std::uint32_t a : clusters.points(k.a))
      for (const std::uint32_t b : clusters.points(k.b))
        if (a != b) from_clusters_.push_back({a, b});
  clusters_revision_ = clusters.revision();
}
const PointPairs& candidates = in.candidates.empty() ? from_clusters_ : in.candidates;
const auto frames = static_cast<long long>(motion.frames());
const long long rf = param.rest_frame < 0 ? frame.first : param.rest_frame;
if (rf < 0 || rf >= frames || frame.current < 0 || frame.current >= frames)
  throw ComponentError("frames " + std::to_string(rf) + " (rest) and " +
                       std::to_string(frame.current) + " must be in the motion (" +
                       std::to_string(frames) + " frames)");
const FrameView now = motion.frame(static_cast<std::uint32_t>(frame.current));
const std::uint32_t n = now.size();
const FrameView rest = motion.frame(static_cast<std::uint32_t>(rf));
out.pairs.clear();
double largest = 0.0;
const auto threshold = static_cast<float>(param.threshold);
for (std::size_t i = 0; i < candidates.size(); ++i) {
  const auto [a, b] = candidates[i];
  if (a >= n || b >= n)
    throw ComponentError("pair (" + std::to_string(a) + ", " + std::to_string(b) +
                         ") names a point past the " + std::to_string(n) + " points of the motion");
  const float d = glm::distance(now[a], now[b]);
  const float r = param.relative ? glm::distance(rest[a], rest[b]) : 1.0f;
  const float value = param.relative ? (r > 0.0f ? d / r : 0.0f) : d;
  largest = std::max(largest, static_cast<double>(value));
  if (value > threshold) out.pairs.push_back(candidates[i]);
}
out.max_stretch = largest;
