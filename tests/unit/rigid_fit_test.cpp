// Horn's fit against motions built from known rotations (glm::rotate, an independent code path).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "morphomap/geometry/rigid_fit.hpp"

namespace morphomap {
namespace {

glm::dmat3 rotation(double angle, glm::dvec3 axis) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, glm::normalize(axis)));
}

double largest_difference(const glm::dmat3& a, const glm::dmat3& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

TEST(SymmetricEigen4, DecomposesASymmetricMatrix) {
  const double a[4][4] = {{4, 1, -2, 2}, {1, 2, 0, 1}, {-2, 0, 3, -2}, {2, 1, -2, -1}};
  const auto e = symmetric_eigen4(a);
  for (int k = 0; k < 4; ++k)
    for (int r = 0; r < 4; ++r) {
      double av = 0.0;
      for (int c = 0; c < 4; ++c) av += a[r][c] * e.vectors[k][c];
      EXPECT_NEAR(av, e.values[k] * e.vectors[k][r], 1e-12);
    }
  // trace is preserved
  EXPECT_NEAR(e.values[0] + e.values[1] + e.values[2] + e.values[3], 8.0, 1e-12);
}

TEST(RigidFit, RecoversKnownRotationsAndTranslations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const glm::dmat3 r = rotation(u(rng) * 1.5, {u(rng), u(rng), u(rng) + 0.01});
    const glm::dvec3 t{u(rng) * 5, u(rng) * 5, u(rng) * 5};
    std::vector<glm::dvec3> rest, now;
    for (int i = 0; i < 3 + trial % 5; ++i) {
      rest.emplace_back(u(rng), u(rng), u(rng));
      now.push_back(r * rest.back() + t);
    }
    const RigidTransform fit = fit_rigid(rest, now);
    EXPECT_LT(largest_difference(fit.rotation, r), 1e-9) << "trial " << trial;
    EXPECT_LT(glm::length(fit.translation - t), 1e-9) << "trial " << trial;
  }
}

TEST(RigidFit, HalfTurnIsFound) {
  // 180 degrees: the quaternion's scalar part is 0, the case where naive trace formulas fail
  const glm::dmat3 r = rotation(glm::pi<double>(), {0, 0, 1});
  const std::vector<glm::dvec3> rest{{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
  std::vector<glm::dvec3> now;
  for (const auto& p : rest) now.push_back(r * p);
  EXPECT_LT(largest_difference(fit_rigid(rest, now).rotation, r), 1e-9);
}

TEST(RigidFit, OnePointIsATranslation) {
  const std::vector<glm::dvec3> rest{{1, 2, 3}}, now{{4, 4, 4}};
  const RigidTransform fit = fit_rigid(rest, now);
  EXPECT_LT(largest_difference(fit.rotation, glm::dmat3(1.0)), 1e-12);
  EXPECT_LT(glm::length(fit.apply(rest[0]) - now[0]), 1e-12);
}

TEST(RigidFit, NoisyCopyFitsNoWorseThanTheTrueMotion) {
  // least squares: the fit's residual is never larger than the residual of the true motion
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  const glm::dmat3 r = rotation(0.7, {1, 2, 3});
  const glm::dvec3 t{0.5, -1.0, 2.0};
  std::vector<glm::dvec3> rest, now;
  for (int i = 0; i < 20; ++i) {
    rest.emplace_back(i % 3, i / 3 % 3, i / 9);
    now.push_back(r * rest.back() + t + glm::dvec3(noise(rng), noise(rng), noise(rng)));
  }
  const RigidTransform fit = fit_rigid(rest, now);
  double fit_residual = 0.0, true_residual = 0.0;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const glm::dvec3 a = fit.apply(rest[i]) - now[i], b = r * rest[i] + t - now[i];
    fit_residual += glm::dot(a, a);
    true_residual += glm::dot(b, b);
  }
  EXPECT_LE(fit_residual, true_residual + 1e-12);
  EXPECT_LT(largest_difference(fit.rotation, r), 0.02);
  EXPECT_NEAR(glm::determinant(fit.rotation), 1.0, 1e-12);
}

TEST(RigidFit, RefusesSpansOfDifferentLengths) {
  const std::vector<glm::dvec3> rest{{0, 0, 0}, {1, 0, 0}}, now{{0, 0, 0}};
  EXPECT_THROW(fit_rigid(rest, now), std::invalid_argument);
}

}  // namespace
}  // namespace morphomap
