#include "morphomap/clusters/local_rbf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace morphomap {

namespace {

/// sum_i w_i |x - x_i|^3 over points and weights given as columns, `count` a whole number of
/// kKernelLanes: two points at a time where the target has SSE2 (every x86-64), one otherwise.
glm::dvec3 cubic_sum(const std::array<const double*, 3>& p, const std::array<const double*, 3>& w,
                     std::size_t count, const glm::dvec3& x) {
#if defined(__SSE2__)
  const __m128d x0 = _mm_set1_pd(x.x), x1 = _mm_set1_pd(x.y), x2 = _mm_set1_pd(x.z);
  __m128d s0 = _mm_setzero_pd(), s1 = _mm_setzero_pd(), s2 = _mm_setzero_pd();
  for (std::size_t i = 0; i < count; i += 2) {
    const __m128d e0 = _mm_sub_pd(x0, _mm_loadu_pd(p[0] + i));
    const __m128d e1 = _mm_sub_pd(x1, _mm_loadu_pd(p[1] + i));
    const __m128d e2 = _mm_sub_pd(x2, _mm_loadu_pd(p[2] + i));
    const __m128d r2 =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(e0, e0), _mm_mul_pd(e1, e1)), _mm_mul_pd(e2, e2));
    const __m128d r3 = _mm_mul_pd(r2, _mm_sqrt_pd(r2));
    s0 = _mm_add_pd(s0, _mm_mul_pd(_mm_loadu_pd(w[0] + i), r3));
    s1 = _mm_add_pd(s1, _mm_mul_pd(_mm_loadu_pd(w[1] + i), r3));
    s2 = _mm_add_pd(s2, _mm_mul_pd(_mm_loadu_pd(w[2] + i), r3));
  }
  const auto lanes = [](__m128d v) { return _mm_cvtsd_f64(_mm_add_sd(v, _mm_unpackhi_pd(v, v))); };
  return {lanes(s0), lanes(s1), lanes(s2)};
#else
  glm::dvec3 s(0.0);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec3 e = x - glm::dvec3(p[0][i], p[1][i], p[2][i]);
    const double r2 = e.x * e.x + e.y * e.y + e.z * e.z;
    s += glm::dvec3(w[0][i], w[1][i], w[2][i]) * (r2 * std::sqrt(r2));
  }
  return s;
#endif
}

double cube_of_distance(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 e = a - b;
  const double r = std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
  return r * r * r;
}

double monomial(const glm::dvec3& x, unsigned l) {
  return l == 0 ? 1.0 : x[static_cast<int>(l) - 1];
}

/// In-place LU with partial pivoting of the n x n row-major matrix; false on a zero pivot.
bool lu_factor(double* a, std::uint32_t* pivot, std::size_t n) {
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t best = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[best * n + c])) best = r;
    pivot[c] = static_cast<std::uint32_t>(best);
    if (!(std::abs(a[best * n + c]) > 1e-300)) return false;
    if (best != c)
      for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[best * n + k]);
    const double inv = 1.0 / a[c * n + c];
    for (std::size_t r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] * inv;
      a[r * n + c] = f;
      if (f == 0.0) continue;
      for (std::size_t k = c + 1; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
    }
  }
  return true;
}

void lu_solve(const double* a, const std::uint32_t* pivot, std::size_t n, glm::dvec3* b) {
  for (std::size_t c = 0; c < n; ++c)
    if (pivot[c] != c) std::swap(b[c], b[pivot[c]]);
  for (std::size_t r = 1; r < n; ++r)
    for (std::size_t k = 0; k < r; ++k) b[r] -= a[r * n + k] * b[k];
  for (std::size_t r = n; r-- > 0;) {
    for (std::size_t k = r + 1; k < n; ++k) b[r] -= a[r * n + k] * b[k];
    b[r] /= a[r * n + r];
  }
}

/// Keeps, of list[own, end), the `nearest` points nearest the centre of list[0, own) at rest (ties:
/// lowest index), in ascending order.
void keep_nearest(std::vector<std::uint32_t>& list, std::size_t own, std::uint32_t nearest,
                  const FrameView& rest) {
  if (nearest == 0 || own == 0 || list.size() - own <= nearest) return;
  glm::dvec3 centre(0.0);
  for (std::size_t i = 0; i < own; ++i) centre += glm::dvec3(rest[list[i]]);
  centre /= static_cast<double>(own);
  const auto d2 = [&](std::uint32_t p) {
    const glm::dvec3 e = glm::dvec3(rest[p]) - centre;
    return e.x * e.x + e.y * e.y + e.z * e.z;
  };
  const auto closer = [&](std::uint32_t a, std::uint32_t b) {
    const double da = d2(a), db = d2(b);
    return da < db || (da == db && a < b);
  };
  const auto first = list.begin() + static_cast<std::ptrdiff_t>(own);
  std::nth_element(first, first + nearest - 1, list.end(), closer);
  list.resize(own + nearest);
  std::sort(first, list.end());
}

/// The neighbourhood of every cluster: its own points, then those of the clusters that share a cell
/// with it (ascending; with `nearest`, the nearest of them), each point once and below the rest
/// frame's size. In parallel over clusters.
std::vector<std::vector<std::uint32_t>> neighbourhoods(const Clusters& clusters,
                                                       const FrameView& rest,
                                                       std::uint32_t nearest) {
  const std::uint32_t n_points = rest.size();
  const std::size_t zones = clusters.size();
  std::vector<std::vector<std::uint32_t>> near(zones);
  struct Stamps {
    std::vector<std::uint32_t> cluster, point;
  };
  tbb::enumerable_thread_specific<Stamps> stamps;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, zones, 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      Stamps& s = stamps.local();
                      if (s.cluster.size() != zones) s.cluster.assign(zones, 0);
                      if (s.point.size() != n_points) s.point.assign(n_points, 0);
                      std::vector<std::uint32_t> others;
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        const auto mark = static_cast<std::uint32_t>(k + 1);
                        auto& list = near[k];
                        const auto take = [&](std::uint32_t p) {
                          if (p < n_points && s.point[p] != mark) {
                            s.point[p] = mark;
                            list.push_back(p);
                          }
                        };
                        for (const std::uint32_t p : clusters.points(k)) take(p);
                        s.cluster[k] = mark;
                        others.clear();
                        for (const std::uint32_t c : clusters.cells(k))
                          for (const std::uint32_t j : clusters.clusters_of_cell(c))
                            if (s.cluster[j] != mark) {
                              s.cluster[j] = mark;
                              others.push_back(j);
                            }
                        std::sort(others.begin(), others.end());
                        const std::size_t own = list.size();
                        for (const std::uint32_t j : others)
                          for (const std::uint32_t p : clusters.points(j)) take(p);
                        keep_nearest(list, own, nearest, rest);
                      }
                    });
  return near;
}

}  // namespace

/// The neighbourhoods concatenated in cluster order into points_, one Fit per cluster.
void LocalRbfs::lay_out_neighbourhoods(const Clusters& clusters,
                                       const std::vector<std::vector<std::uint32_t>>& near) {
  fits_.assign(near.size(), Fit{});
  points_.clear();
  for (std::size_t k = 0; k < near.size(); ++k) {
    Fit& f = fits_[k];
    f.first_point = static_cast<std::uint32_t>(points_.size());
    points_.insert(points_.end(), near[k].begin(), near[k].end());
    f.points = static_cast<std::uint32_t>(near[k].size());
    if (!near[k].empty() && !clusters.points(k).empty()) f.anchor_point = near[k].front();
  }
  scaled_.assign(points_.size(), glm::dvec3(0.0));
}

/// Centres and scales a neighbourhood (into scaled_) and drops exact duplicates, which would make
/// the system singular.
void LocalRbfs::centre_and_deduplicate(Fit& f, const FrameView& rest_points) {
  glm::dvec3 sum(0.0);
  for (std::uint32_t i = 0; i < f.points; ++i)
    sum += glm::dvec3(rest_points[points_[f.first_point + i]]);
  f.centre = sum / static_cast<double>(f.points);
  double radius = 0.0;
  for (std::uint32_t i = 0; i < f.points; ++i) {
    const glm::dvec3 e = glm::dvec3(rest_points[points_[f.first_point + i]]) - f.centre;
    radius = std::max(radius, std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z));
  }
  f.inverse_scale = radius > 0.0 ? 1.0 / radius : 1.0;
  std::uint32_t kept = 0;
  for (std::uint32_t i = 0; i < f.points; ++i) {
    const std::uint32_t p = points_[f.first_point + i];
    const glm::dvec3 x = (glm::dvec3(rest_points[p]) - f.centre) * f.inverse_scale;
    bool duplicate = false;
    for (std::uint32_t j = 0; j < kept && !duplicate; ++j)
      duplicate = scaled_[f.first_point + j] == x;
    if (duplicate) continue;
    points_[f.first_point + kept] = p;
    scaled_[f.first_point + kept] = x;
    ++kept;
  }
  f.points = kept;
}

/// The kept points of every neighbourhood at rest, as columns padded to whole lanes (the padding
/// repeats a point with a zero weight, so it adds exactly 0), for evaluate().
void LocalRbfs::lay_out_kernel_points(const FrameView& rest_points) {
  std::size_t total = 0;
  for (Fit& f : fits_) {
    f.first_kernel = static_cast<std::uint32_t>(total);
    f.kernel_points = (f.points + kKernelLanes - 1) / kKernelLanes * kKernelLanes;
    total += f.kernel_points;
  }
  for (auto* column : {&kernel_x_, &kernel_y_, &kernel_z_, &kernel_wx_, &kernel_wy_, &kernel_wz_})
    column->assign(total, 0.0);
  for (const Fit& f : fits_)
    for (std::uint32_t i = 0; i < f.kernel_points; ++i) {
      const glm::dvec3 x(rest_points[points_[f.first_point + std::min(i, f.points - 1)]]);
      kernel_x_[f.first_kernel + i] = x.x;
      kernel_y_[f.first_kernel + i] = x.y;
      kernel_z_[f.first_kernel + i] = x.z;
    }
}

/// Room for every cluster's system: an n x n matrix, n pivots and n coefficients, n = points + 4.
void LocalRbfs::allocate_systems() {
  std::uint64_t matrix = 0, coefficient = 0;
  std::uint32_t pivot = 0;
  for (auto& f : fits_) {
    const std::uint64_t n = f.points + 4;
    f.first_matrix = matrix;
    f.first_pivot = pivot;
    f.first_coefficient = coefficient;
    matrix += n * n;
    pivot += static_cast<std::uint32_t>(n);
    coefficient += n;
  }
  lu_.assign(matrix, 0.0);
  pivot_.assign(pivot, 0);
  coefficients_.assign(coefficient, glm::dvec3(0.0));
}

/// The kept polynomial terms (Gram-Schmidt on the columns (1, x, y, z) over the points, into q),
/// then the system [phi Q; Q^T 0] factored in place; a degenerate one leaves the cluster moving
/// by its anchor only.
void LocalRbfs::factor_system(Fit& f, std::vector<double>& q) {
  const std::size_t m = f.points;
  const glm::dvec3* x = scaled_.data() + f.first_point;
  q.assign(4 * m, 0.0);  // kept orthonormal polynomial columns, m entries each
  f.terms = 0;
  for (unsigned l = 0; l < 4; ++l) {
    double* v = q.data() + f.terms * m;
    double coeff[4] = {0.0, 0.0, 0.0, 0.0};
    coeff[l] = 1.0;
    for (std::size_t i = 0; i < m; ++i) v[i] = monomial(x[i], l);
    for (std::uint32_t j = 0; j < f.terms; ++j) {
      const double* u = q.data() + j * m;
      double dot = 0.0;
      for (std::size_t i = 0; i < m; ++i) dot += u[i] * monomial(x[i], l);
      for (std::size_t i = 0; i < m; ++i) v[i] -= dot * u[i];
      for (unsigned t = 0; t < 4; ++t) coeff[t] -= dot * f.basis[j][t];
    }
    double norm = 0.0;
    for (std::size_t i = 0; i < m; ++i) norm += v[i] * v[i];
    norm = std::sqrt(norm);
    if (!(norm > 1e-7 * std::sqrt(static_cast<double>(m)))) continue;
    for (std::size_t i = 0; i < m; ++i) v[i] /= norm;
    for (unsigned t = 0; t < 4; ++t) f.basis[f.terms][t] = coeff[t] / norm;
    ++f.terms;
  }
  const std::size_t n = m + f.terms;
  double* a = lu_.data() + f.first_matrix;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) a[i * n + j] = cube_of_distance(x[i], x[j]);
    for (std::size_t j = 0; j < f.terms; ++j) {
      a[i * n + m + j] = q[j * m + i];
      a[(m + j) * n + i] = q[j * m + i];
    }
  }
  if (!lu_factor(a, pivot_.data() + f.first_pivot, n)) {
    f.terms = 0;  // degenerate: the cluster moves by its anchor only
    f.points = 0;
  }
}

bool LocalRbfs::fit(const Clusters& clusters, const FrameView& rest_points, std::uint32_t nearest) {
  if (clusters.membership_revision() == clusters_revision_ && rest_points.size() == point_count_ &&
      nearest == nearest_)
    return false;
  clusters_revision_ = clusters.membership_revision();
  point_count_ = rest_points.size();
  nearest_ = nearest;
  lay_out_neighbourhoods(clusters, neighbourhoods(clusters, rest_points, nearest));
  for (auto& f : fits_)
    if (f.points != 0) centre_and_deduplicate(f, rest_points);
  lay_out_kernel_points(rest_points);
  allocate_systems();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, fits_.size(), 8),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::vector<double> q;
                      for (std::size_t k = r.begin(); k != r.end(); ++k)
                        if (fits_[k].points != 0) factor_system(fits_[k], q);
                    });
  return true;
}

void LocalRbfs::solve(std::span<const glm::dvec3> point_displacement) {
  const std::size_t n_points = point_displacement.size();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, fits_.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        Fit& f = fits_[k];
                        f.anchor = f.anchor_point < n_points ? point_displacement[f.anchor_point]
                                                             : glm::dvec3(0.0);
                        const std::size_t m = f.points, n = m + f.terms;
                        if (m == 0) continue;
                        glm::dvec3* b = coefficients_.data() + f.first_coefficient;
                        for (std::size_t i = 0; i < m; ++i) {
                          const std::uint32_t p = points_[f.first_point + i];
                          b[i] = p < n_points ? point_displacement[p] - f.anchor : glm::dvec3(0.0);
                        }
                        for (std::size_t j = m; j < n; ++j) b[j] = glm::dvec3(0.0);
                        lu_solve(lu_.data() + f.first_matrix, pivot_.data() + f.first_pivot, n, b);
                        to_world(f);
                      }
                    });
}

/// The solved coefficients in world coordinates: with u = (x - centre) s, |u - u_i|^3 is
/// s^3 |x - x_i|^3 and the polynomial in u an affine function of x.
void LocalRbfs::to_world(Fit& f) {
  const std::size_t m = f.points;
  const glm::dvec3* c = coefficients_.data() + f.first_coefficient;
  const double s = f.inverse_scale, s3 = s * s * s;
  for (std::size_t i = 0; i < m; ++i) {
    const glm::dvec3 w = c[i] * s3;
    kernel_wx_[f.first_kernel + i] = w.x;
    kernel_wy_[f.first_kernel + i] = w.y;
    kernel_wz_[f.first_kernel + i] = w.z;
  }
  glm::dvec3 in_u[4] = {};  // the polynomial's monomial coefficients in u
  for (std::uint32_t j = 0; j < f.terms; ++j)
    for (unsigned l = 0; l < 4; ++l) in_u[l] += c[m + j] * f.basis[j][l];
  f.affine[0] = in_u[0];
  for (unsigned l = 1; l < 4; ++l) {
    f.affine[l] = in_u[l] * s;
    f.affine[0] -= in_u[l] * (s * f.centre[static_cast<int>(l) - 1]);
  }
}

glm::dvec3 LocalRbfs::evaluate(const Fit& f, const glm::dvec3& x) const {
  // the interpolant minus its anchor
  if (f.points == 0) return glm::dvec3(0.0);
  const glm::dvec3 s = f.affine[0] + x.x * f.affine[1] + x.y * f.affine[2] + x.z * f.affine[3];
  const std::size_t at = f.first_kernel;
  return s + cubic_sum({kernel_x_.data() + at, kernel_y_.data() + at, kernel_z_.data() + at},
                       {kernel_wx_.data() + at, kernel_wy_.data() + at, kernel_wz_.data() + at},
                       f.kernel_points, x);
}

void LocalRbfs::blend(const VertexZones& zones, std::span<const glm::vec3> rest,
                      std::span<glm::vec3> position) const {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, zones.vertex_count(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      const auto usable = [&](std::uint32_t k) {
                        return k < fits_.size() && fits_[k].anchor_point != ~std::uint32_t{0};
                      };
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const std::uint32_t vc = zones.vertex(i);
                        const auto ks = zones.clusters(i);
                        const auto ws = zones.weights(i);
                        std::size_t heaviest = ks.size();
                        for (std::size_t j = 0; j < ks.size(); ++j)
                          if (usable(ks[j]) && (heaviest == ks.size() || ws[j] > ws[heaviest]))
                            heaviest = j;
                        if (heaviest == ks.size()) {
                          position[vc] = rest[vc];
                          continue;
                        }
                        const glm::dvec3 x(rest[vc]);
                        const glm::dvec3 a = fits_[ks[heaviest]].anchor;
                        glm::dvec3 sum(0.0);
                        double total = 0.0;
                        for (std::size_t j = 0; j < ks.size(); ++j) {
                          if (!usable(ks[j])) continue;
                          const Fit& f = fits_[ks[j]];
                          sum += static_cast<double>(ws[j]) * ((f.anchor - a) + evaluate(f, x));
                          total += ws[j];
                        }
                        position[vc] = glm::vec3(x + a + sum / total);
                      }
                    });
}

}  // namespace morphomap
