#include "morphomap/geometry/rigid_fit.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace morphomap {

SymmetricEigen4 symmetric_eigen4(const double (&input)[4][4]) {
  double a[4][4], v[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      a[r][c] = input[r][c];
      v[r][c] = r == c ? 1.0 : 0.0;
    }
  // Cyclic Jacobi: each rotation zeroes one off-diagonal pair; a few sweeps reach round-off.
  for (int sweep = 0; sweep < 64; ++sweep) {
    double off = 0.0, scale = 0.0;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) (r == c ? scale : off) += a[r][c] * a[r][c];
    if (off <= 1e-30 * (scale + off) || off == 0.0) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 4; ++k) {  // a <- a J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // a <- J^T a (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {  // v <- v J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  SymmetricEigen4 out{};
  for (int k = 0; k < 4; ++k) {
    out.values[k] = a[k][k];
    for (int r = 0; r < 4; ++r) out.vectors[k][r] = v[r][k];
  }
  return out;
}

void RigidFit::clear() {
  *this = RigidFit{};
}

void RigidFit::add(const glm::dvec3& rest, const glm::dvec3& now) {
  ++count_;
  rest_sum_ += rest;
  now_sum_ += now;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) cross_[r][c] += rest[r] * now[c];
}

RigidTransform RigidFit::solve() const {
  RigidTransform out;
  if (count_ == 0) return out;
  const double n = static_cast<double>(count_);
  const glm::dvec3 rest_centre = rest_sum_ / n, now_centre = now_sum_ / n;
  // Centred cross-covariance S = sum (p - cp)(q - cq)^T = sum p q^T - n cp cq^T.
  double s[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s[r][c] = cross_[r][c] - n * rest_centre[r] * now_centre[c];
  const double xx = s[0][0], xy = s[0][1], xz = s[0][2], yx = s[1][0], yy = s[1][1], yz = s[1][2],
               zx = s[2][0], zy = s[2][1], zz = s[2][2];
  const double horn[4][4] = {{xx + yy + zz, yz - zy, zx - xz, xy - yx},
                             {yz - zy, xx - yy - zz, xy + yx, zx + xz},
                             {zx - xz, xy + yx, -xx + yy - zz, yz + zy},
                             {xy - yx, zx + xz, yz + zy, -xx - yy + zz}};
  const SymmetricEigen4 eigen = symmetric_eigen4(horn);
  // The largest eigenvalue; on a tie (degenerate input) the quaternion closest to the identity.
  int best = 0;
  for (int k = 1; k < 4; ++k) {
    const double gap = eigen.values[k] - eigen.values[best];
    const double tol = 1e-12 * (std::abs(eigen.values[best]) + 1e-300);
    if (gap > tol ||
        (gap >= -tol && std::abs(eigen.vectors[k][0]) > std::abs(eigen.vectors[best][0])))
      best = k;
  }
  double w = eigen.vectors[best][0], x = eigen.vectors[best][1], y = eigen.vectors[best][2],
         z = eigen.vectors[best][3];
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  w /= norm, x /= norm, y /= norm, z /= norm;
  glm::dmat3 r;  // glm is column-major: r[column][row]
  r[0][0] = w * w + x * x - y * y - z * z;
  r[1][0] = 2 * (x * y - w * z);
  r[2][0] = 2 * (x * z + w * y);
  r[0][1] = 2 * (x * y + w * z);
  r[1][1] = w * w - x * x + y * y - z * z;
  r[2][1] = 2 * (y * z - w * x);
  r[0][2] = 2 * (x * z - w * y);
  r[1][2] = 2 * (y * z + w * x);
  r[2][2] = w * w - x * x - y * y + z * z;
  out.rotation = r;
  out.translation = now_centre - r * rest_centre;
  return out;
}

RigidTransform fit_rigid(std::span<const glm::dvec3> rest, std::span<const glm::dvec3> now) {
  if (rest.size() != now.size())
    throw std::invalid_argument("fit_rigid: " + std::to_string(rest.size()) + " rest points but " +
                                std::to_string(now.size()) + " current points");
  RigidFit fit;
  for (std::size_t i = 0; i < rest.size(); ++i) fit.add(rest[i], now[i]);
  return fit.solve();
}

}  // namespace morphomap
