#pragma once
// Clustered radial basis functions: one small RBF interpolant of the point displacements per
// cluster, blended over the map with the vertex weights of VertexZones
// (docs/design/0009-resolution-decoupling.md).
//
// Cluster k's interpolant is fitted on its neighbourhood: the points of k, then those of every
// cluster that shares a cell with k (ascending, each once), at their rest positions; with
// `nearest` > 0 only that many of the latter, the nearest the centre of k's points at rest (ties:
// lowest index), so that a vertex pays for a few points per cluster it follows, not for every
// point around (a local RBF). After a tear
// the zones are pruned, so clusters on either side share no cell and no interpolant reaches
// across. Kernel: the polyharmonic cubic phi(r) = r^3 with a linear polynomial,
//     s_k(x) = a_k + sum_i lambda_i |x - x_i|^3 + c . (1, x, y, z)
// (a_k: the displacement of k's first point). It has no shape parameter to tune, it is
// conditionally positive definite of order 2 (the system is regular for distinct points that
// determine the kept polynomial terms), and it reproduces every affine displacement field —
// translations and rotations of the rest shape — up to rounding. Polynomial terms the points do
// not determine (a flat or straight neighbourhood) are dropped, by Gram-Schmidt on the points.
// Coordinates are centred and scaled per neighbourhood. The LU factors depend only on the rest
// positions and are kept until the clusters change; a frame costs one back-substitution per
// cluster and the blend.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morphomap/clusters/clusters.hpp"
#include "morphomap/clusters/vertex_zones.hpp"
#include "morphomap/motion/afs.hpp"

namespace morphomap {

class LocalRbfs {
 public:
  /// Refits when the clusters' memberships, the rest frame's point count or `nearest` changed;
  /// true if it did.
  bool fit(const Clusters& clusters, const FrameView& rest_points, std::uint32_t nearest = 0);
  /// Per frame: the coefficients of every cluster for these point displacements.
  void solve(std::span<const glm::dvec3> point_displacement);
  /// Every vertex moves by D(v) = A + sum_k w_k(v) (s_k(r(v)) - A) / sum_k w_k(v), A the anchor
  /// a_k of its heaviest cluster; a vertex with no cluster stays at rest.
  void blend(const VertexZones& zones, std::span<const glm::vec3> rest,
             std::span<glm::vec3> position) const;

  std::size_t size() const { return fits_.size(); }
  /// The neighbourhood of cluster k (points, the first one being k's own first point).
  std::span<const std::uint32_t> neighbourhood(std::size_t k) const {
    return {points_.data() + fits_[k].first_point, fits_[k].points};
  }

 private:
  struct Fit {
    std::uint32_t first_point = 0, points = 0;          // into points_
    std::uint32_t first_kernel = 0, kernel_points = 0;  // into kernel_*_, padded
    std::uint32_t terms = 0;                            // polynomial terms kept (0..4)
    std::uint64_t first_matrix = 0;                     // into lu_ (size n^2, n = points + terms)
    std::uint32_t first_pivot = 0;                      // into pivot_ (size n)
    std::uint64_t first_coefficient = 0;                // into coefficients_ (n per cluster)
    glm::dvec3 centre{0.0};
    double inverse_scale = 1.0;
    double basis[4][4] = {};  // kept term j = sum_l basis[j][l] * (1, x, y, z)[l]
    std::uint32_t anchor_point = ~std::uint32_t{0};  // k's first point; none: k is ignored
    glm::dvec3 anchor{0.0};
    // per frame, in world coordinates: the polynomial part P(x) = affine[0] + sum_l x_l affine[l+1]
    glm::dvec3 affine[4] = {};
  };
  glm::dvec3 evaluate(const Fit& fit, const glm::dvec3& x) const;
  void to_world(Fit& f);
  // the steps of fit()
  void lay_out_neighbourhoods(const Clusters& clusters,
                              const std::vector<std::vector<std::uint32_t>>& near);
  void centre_and_deduplicate(Fit& f, const FrameView& rest_points);
  void lay_out_kernel_points(const FrameView& rest_points);
  void allocate_systems();
  void factor_system(Fit& f, std::vector<double>& q);

  std::uint64_t clusters_revision_ = ~std::uint64_t{0};
  std::uint32_t point_count_ = 0;
  std::uint32_t nearest_ = 0;
  std::vector<Fit> fits_;
  std::vector<std::uint32_t> points_;
  std::vector<glm::dvec3> scaled_;  // per neighbourhood entry: centred, scaled rest position
  std::vector<double> lu_;
  std::vector<std::uint32_t> pivot_;
  std::vector<glm::dvec3> coefficients_;  // lambda_i then c_j, per cluster
  // per kept neighbourhood point, as columns padded per cluster to whole lanes: the rest
  // position, and per frame lambda_i / scale^3 (r^3 is homogeneous, so the kernel is evaluated on
  // unscaled distances; the padding weighs 0)
  static constexpr std::uint32_t kKernelLanes = 2;
  std::vector<double> kernel_x_, kernel_y_, kernel_z_, kernel_wx_, kernel_wy_, kernel_wz_;
};

}  // namespace morphomap
