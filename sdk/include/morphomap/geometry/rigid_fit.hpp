#pragma once
// The rotation and translation that best carry one set of points onto another in the least-squares
// sense (Horn 1987, closed form with unit quaternions): the rotation is the eigenvector of the
// largest eigenvalue of a symmetric 4 x 4 matrix built from the cross-covariance, found here by
// cyclic Jacobi rotations, which are unconditionally stable on symmetric matrices and need no
// library (GLM has no eigen solver). Used by animators that move a fragment as a solid.

#include <span>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace morphomap {

/// x -> rotation x + translation.
struct RigidTransform {
  glm::dmat3 rotation{1.0};
  glm::dvec3 translation{0.0};
  glm::dvec3 apply(const glm::dvec3& x) const { return rotation * x + translation; }
};

/// The eigenvalues and eigenvectors of a symmetric 4 x 4 matrix (row-major a[r][c]).
struct SymmetricEigen4 {
  double values[4];
  double vectors[4][4];  // vectors[k] is the unit eigenvector of values[k]
};
SymmetricEigen4 symmetric_eigen4(const double (&a)[4][4]);

/// Accumulates point pairs (rest, now) and solves for the rigid transform rest -> now.
/// Fewer than three non-collinear pairs leave the rotation partly free: with one pair (or none)
/// the rotation is the identity; with collinear pairs it is the smallest one Horn's solution
/// gives, which is exact about every axis but the line's.
class RigidFit {
 public:
  void clear();
  void add(const glm::dvec3& rest, const glm::dvec3& now);
  std::size_t size() const { return count_; }
  RigidTransform solve() const;

 private:
  std::size_t count_ = 0;
  glm::dvec3 rest_sum_{0.0}, now_sum_{0.0};
  double cross_[3][3] = {};  // sum of rest_a * now_b, uncentred
};

/// Convenience over two spans of equal length.
RigidTransform fit_rigid(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> now);

}  // namespace morphomap
