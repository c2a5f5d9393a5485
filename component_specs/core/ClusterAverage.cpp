// @members
std::vector<glm::dvec3> displacement_;    // per AFS point, this frame
std::vector<std::uint32_t> point_stamp_;  // per point: the vertex that last counted it
std::vector<std::uint32_t> face_stamp_;   // per cell id: the vertex that last visited it

// @process
if (clusters.empty())
  throw ComponentError("there are no clusters: run a global clusterer in initial_clustering");
const unsigned d = clusters.cell_dimension();
const auto frames = static_cast<long long>(motion.frames());
const long long rf = param.rest_frame < 0 ? frame.first : param.rest_frame;
if (rf < 0 || rf >= frames || frame.current < 0 || frame.current >= frames)
  throw ComponentError("frames " + std::to_string(rf) + " (rest) and " +
                       std::to_string(frame.current) + " must be in the motion (" +
                       std::to_string(frames) + " frames)");
auto position = gmap.attribute<glm::vec3>(kVertex, kPositionAttribute);
if (!gmap.has_attribute(kVertex, "rest_position")) {
  auto rest = gmap.add_attribute<glm::vec3>(kVertex, "rest_position");
  rest.column().values() = position.column().values();
}
auto rest = gmap.attribute<glm::vec3>(kVertex, "rest_position");
const FrameView now = motion.frame(static_cast<std::uint32_t>(frame.current));
const FrameView then = motion.frame(static_cast<std::uint32_t>(rf));
const std::uint32_t n = now.size();
displacement_.resize(n);
for (std::uint32_t p = 0; p < n; ++p) displacement_[p] = glm::dvec3(now[p]) - glm::dvec3(then[p]);
point_stamp_.assign(n, ~std::uint32_t{0});
face_stamp_.assign(gmap.cell_id_capacity(d), ~std::uint32_t{0});
auto& p_out = position.column().values();
const auto& p_rest = rest.column().values();
foreach_cell(gmap, kVertex, [&](Dart v) {
  const std::uint32_t vc = gmap.cell_id(kVertex, v);
  glm::dvec3 sum(0.0);
  std::uint32_t count = 0;
  foreach_dart_of_cell(gmap, kVertex, v, [&](Dart x) {
    const std::uint32_t f = gmap.cell_id(d, x);
    if (face_stamp_[f] == vc) return;
    face_stamp_[f] = vc;
    for (const std::uint32_t k : clusters.clusters_of_cell(f))
      for (const std::uint32_t p : clusters.points(k)) {
        if (p >= n || point_stamp_[p] == vc) continue;
        point_stamp_[p] = vc;
        sum += displacement_[p];
        ++count;
      }
  });
  const glm::dvec3 r(p_rest[vc]);
  p_out[vc] = glm::vec3(count ? r + sum / static_cast<double>(count) : r);
});
