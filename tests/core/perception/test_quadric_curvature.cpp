// The quadric fit behind the metric principal curvatures: exact surfaces, signs, degenerate input.
#include "core/perception/quadric_curvature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace gaze::perception_detail {
namespace {

using Points = std::vector<std::array<float, 3>>;

/// Grid samples (spacing 2.5 mm, radius r) of the height field h(x, y) over the tangent plane z = 0.
template <class Height>
Points patch(Height h, double r = 0.015) {
   Points out = {{0.0f, 0.0f, static_cast<float>(h(0.0, 0.0))}};
   for (double x = -r; x <= r + 1e-9; x += 0.0025)
      for (double y = -r; y <= r + 1e-9; y += 0.0025)
         if (x * x + y * y <= r * r && (x != 0.0 || y != 0.0))
            out.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(h(x, y))});
   return out;
}

bool fit(const Points &points, const std::array<float, 3> &normal, PrincipalCurvature &k, double r = 0.015) {
   std::vector<int> all(points.size());
   std::iota(all.begin(), all.end(), 0);
   return quadric_curvature(points, 0, normal, all.data(), all.size(), r, k);
}

TEST(QuadricCurvature, SphereSeenFromOutside) {
   // The quadric's bias is about +(r / 2R)² (the dropped quartic term): +2.3 % here, +5 % on the can.
   const double R = 0.05;  // surface below the top point, normal up (outward): convex, k = +1/R
   const Points p = patch([&](double x, double y) { return std::sqrt(R * R - x * x - y * y) - R; });
   PrincipalCurvature k;
   ASSERT_TRUE(fit(p, {0, 0, 1}, k));
   EXPECT_NEAR(k.k1, 1.0 / R, 0.04 / R);
   EXPECT_NEAR(k.k2, 1.0 / R, 0.04 / R);
   // Seen from inside (normal down) the same surface is concave: −1/R.
   ASSERT_TRUE(fit(p, {0, 0, -1}, k));
   EXPECT_NEAR(k.k1, -1.0 / R, 0.04 / R);
}

TEST(QuadricCurvature, CylinderAlongY) {
   const double R = 0.033;
   const Points p = patch([&](double x, double) { return std::sqrt(R * R - x * x) - R; });
   PrincipalCurvature k;
   ASSERT_TRUE(fit(p, {0, 0, 1}, k));
   EXPECT_NEAR(k.k1, 1.0 / R, 0.06 / R);
   EXPECT_NEAR(k.k2, 0.0, 0.5);
   EXPECT_NEAR(std::fabs(k.direction[0]), 1.0, 1e-3);  // k1 round the cylinder: along x
   EXPECT_GT(k.direction[0], 0.0f);                     // canonical sign
}

TEST(QuadricCurvature, SaddleAndPlane) {
   const Points saddle = patch([](double x, double y) { return 5.0 * (x * x - y * y); });  // κ = ±10 1/m
   PrincipalCurvature k;
   ASSERT_TRUE(fit(saddle, {0, 0, 1}, k));
   EXPECT_NEAR(k.k1, 10.0, 0.05);
   EXPECT_NEAR(k.k2, -10.0, 0.05);
   EXPECT_NEAR(std::fabs(k.direction[1]), 1.0, 1e-3);  // bends away from +z along y
   const Points plane = patch([](double x, double y) { return 0.1 * x + 0.2 * y; });
   ASSERT_TRUE(fit(plane, {0, 0, 1}, k));  // a tilted normal estimate is absorbed by the linear terms
   EXPECT_NEAR(k.k1, 0.0, 1e-3);
   EXPECT_NEAR(k.k2, 0.0, 1e-3);
}

TEST(QuadricCurvature, DegenerateNeighbourhoodsAreRefused) {
   PrincipalCurvature k;
   k.k1 = 42.0f;
   Points line;
   for (int i = 0; i < 20; ++i) line.push_back({0.001f * i, 0.0f, 0.0f});
   EXPECT_FALSE(fit(line, {0, 0, 1}, k));
   const Points few = {{0, 0, 0}, {0.001f, 0, 0}, {0, 0.001f, 0}};
   EXPECT_FALSE(fit(few, {0, 0, 1}, k));
   const Points p = patch([](double, double) { return 0.0; });
   EXPECT_FALSE(fit(p, {0, 0, 0}, k));  // no normal
   EXPECT_EQ(k.k1, 42.0f);               // untouched
}

} // namespace
} // namespace gaze::perception_detail
