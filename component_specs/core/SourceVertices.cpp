#include "SourceVertices.generated.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "morphomap/clusters/publish_clustering.hpp"
#include "morphomap/geometry/polygon_soup.hpp"
#include "morphomap/motion/rest_check.hpp"

namespace morphomap_pack_core {

namespace {

double largest(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

}  // namespace

class SourceVertices final : public SourceVerticesBase {
 public:
  // The members are scratch buffers, refilled by every run.
  static constexpr Persistence persistence_kind = Persistence::stateless;

 private:
  void execute(const Params& param, const Inlets& in, Outlets& out) override;
  /// Per vertex cell id: its source vertex, or kNone (a dead id).
  void read_sources();
  void check_rest(const Params& param, const FrameView& points, long long f) const;

  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<std::uint32_t> source_of_;
  std::uint32_t vertices_in_file_ = 0;
};

void SourceVertices::read_sources() {
  if (!gmap().has_attribute(kVertex, kSourceVertexAttribute))
    throw ComponentError("the map's vertices have no '" + kSourceVertexAttribute +
                         "' attribute: make the map with core.MeshFile, which gives each vertex "
                         "its index in the file, the index of its point in the file's cache");
  auto source = gmap().attribute<std::uint32_t>(kVertex, kSourceVertexAttribute);
  source_of_.assign(gmap().cell_id_capacity(kVertex), kNone);
  vertices_in_file_ = 0;
  foreach_cell(gmap(), kVertex, [&](Dart d) {
    const std::uint32_t s = source[d];
    source_of_[gmap().cell_id(kVertex, d)] = s;
    vertices_in_file_ = std::max(vertices_in_file_, s + 1);
  });
}

void SourceVertices::check_rest(const Params& param, const FrameView& points, long long f) const {
  auto position = gmap().attribute<glm::vec3>(kVertex, kPositionAttribute);
  morphomap::PositionBox mesh, cache;
  glm::dvec3 offset_sum(0.0);
  std::size_t n = 0;
  foreach_cell(gmap(), kVertex, [&](Dart d) {
    const glm::dvec3 x(position[d]);
    const glm::dvec3 p(points[source_of_[gmap().cell_id(kVertex, d)]]);
    mesh.add(x);
    cache.add(p);
    offset_sum += p - x;
    ++n;
  });
  const double diagonal = glm::length(mesh.size());
  const double allowed = param.tolerance * std::max(diagonal, 1e-12);
  const glm::dvec3 offset = offset_sum / double(std::max<std::size_t>(n, 1));
  const glm::dvec3 centres = cache.centre() - mesh.centre();
  const glm::dvec3 sizes = cache.size() - mesh.size();
  if (std::max(largest(centres), largest(sizes)) <= allowed && glm::length(offset) <= allowed)
    return;
  char share[64];
  std::snprintf(share, sizeof share, "%.1f %%", 100.0 * glm::length(centres) / diagonal);
  throw InputMismatchError(
      "the motion's frame " + std::to_string(f) + " is not the mesh at rest: mesh box " +
      morphomap::box_text(mesh) + ", cache box " + morphomap::box_text(cache) +
      "; centres apart by " + morphomap::vector_text(centres) + " (" + share +
      " of the mesh's diagonal), mean offset of a point from " + "its vertex " +
      morphomap::vector_text(offset) +
      ". Was the mesh moved, or the cache exported in other axes or units? Export both from the "
      "same object as it is; or set allow_offset to run it anyway (--set INSTANCE.allow_offset="
      "true)");
}

void SourceVertices::execute(const Params& param, const Inlets& /*in*/, Outlets& out) {
  const long long f = clustering_frame(motion(), frame(), param.frame);
  const FrameView points = motion().frame(static_cast<std::uint32_t>(f));
  read_sources();
  const std::uint32_t n = points.size();
  if (n != vertices_in_file_)
    throw InputMismatchError(
        "the motion has " + std::to_string(n) + " points per frame and the mesh " +
        std::to_string(vertices_in_file_) +
        " vertices: a cache of this mesh has one point per vertex, in the file's order (a cache "
        "of another mesh, or of the mesh after a modifier that changed its vertices?)");
  if (!param.allow_offset) check_rest(param, points, f);
  // cluster p = {point p; the vertex cells from the file's vertex p}: a counting sort by source
  std::vector<std::uint32_t> point_offsets(std::size_t{n} + 1), point_list(n),
      cell_offsets(std::size_t{n} + 1, 0);
  for (std::uint32_t p = 0; p < n; ++p) {
    point_offsets[p + 1] = p + 1;
    point_list[p] = p;
  }
  for (const std::uint32_t s : source_of_)
    if (s != kNone) ++cell_offsets[std::size_t{s} + 1];
  for (std::uint32_t p = 0; p < n; ++p) cell_offsets[p + 1] += cell_offsets[p];
  std::vector<std::uint32_t> cell_list(cell_offsets[n]);
  std::vector<std::uint32_t> cursor(cell_offsets.begin(), cell_offsets.end() - 1);
  for (std::size_t c = 0; c < source_of_.size(); ++c)
    if (source_of_[c] != kNone) cell_list[cursor[source_of_[c]]++] = static_cast<std::uint32_t>(c);
  publish_clustering(clusters(), gmap(), kVertex, std::move(point_offsets), std::move(point_list),
                     std::move(cell_offsets), std::move(cell_list), out.neighbour_pairs);
}

}  // namespace morphomap_pack_core

MORPHOMAP_COMPONENT(morphomap_pack_core::SourceVertices)
