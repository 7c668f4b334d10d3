// The placement: the same seed gives the same pose, the draw stays within its bounds and fills them,
// the formula of docs/scene.md holds, and the object stays upright.
#include "core/scene/placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace gaze {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Placement, TheSameSeedGivesTheSamePoseAndAnotherSeedAnother) {
   const gaze_pose_t pose{{0.1, -0.05, 0.0}, {0, 0, 0, 1}};
   const ObjectPlacement a{42, -1.0, 2.0, 0.05};
   const gaze_pose_t p1 = placed_pose(pose, a), p2 = placed_pose(pose, a);
   EXPECT_EQ(p1.position.x, p2.position.x);
   EXPECT_EQ(p1.position.y, p2.position.y);
   EXPECT_EQ(p1.orientation.z, p2.orientation.z);
   EXPECT_EQ(p1.orientation.w, p2.orientation.w);
   ObjectPlacement b = a;
   b.seed = 43;
   const gaze_pose_t p3 = placed_pose(pose, b);
   EXPECT_NE(p1.position.x, p3.position.x);
   EXPECT_NE(p1.orientation.z, p3.orientation.z);
   // The first output of splitmix64 from state 0 (Vigna's reference value) fixes the stream.
   const PlacementDraw zero = placement_draw({0, 0.0, 1.0, 0.0});
   EXPECT_DOUBLE_EQ(zero.yaw, static_cast<double>(0xe220a8397b1dcdafULL >> 11) * 0x1.0p-53);
}

TEST(Placement, DrawsStayWithinTheirBoundsAndFillThem) {
   const gaze_pose_t pose{{0.2, 0.3, 0.0}, {0, 0, 0, 1}};
   const double yaw_min = -0.5, yaw_max = 1.25, r = 0.04;
   double lowest = 1e9, highest = -1e9, mean_r2 = 0.0, mean_x = 0.0, mean_y = 0.0, far = 0.0;
   const int n = 20000;
   for (int seed = 0; seed < n; ++seed) {
      const ObjectPlacement p{static_cast<uint64_t>(seed), yaw_min, yaw_max, r};
      const PlacementDraw d = placement_draw(p);
      ASSERT_GE(d.yaw, yaw_min);
      ASSERT_LT(d.yaw, yaw_max);
      const double rho2 = d.dx * d.dx + d.dy * d.dy;
      ASSERT_LE(std::sqrt(rho2), r * (1 + 1e-12));
      lowest = std::min(lowest, d.yaw);
      highest = std::max(highest, d.yaw);
      far = std::max(far, std::sqrt(rho2));
      mean_r2 += rho2 / n;
      mean_x += d.dx / n;
      mean_y += d.dy / n;
      const gaze_pose_t placed = placed_pose(pose, p);
      ASSERT_NEAR(placed.position.x, pose.position.x + d.dx, 1e-15);
      ASSERT_NEAR(placed.position.y, pose.position.y + d.dy, 1e-15);
      ASSERT_EQ(placed.position.z, pose.position.z);
      // From the identity: q_z(yaw) = (0, 0, sin(yaw/2), cos(yaw/2)).
      ASSERT_NEAR(placed.orientation.z, std::sin(0.5 * d.yaw), 1e-15);
      ASSERT_NEAR(placed.orientation.w, std::cos(0.5 * d.yaw), 1e-15);
   }
   // Uniform over the interval and over the disc: E[ρ²] = r²/2, E[dx] = E[dy] = 0.
   EXPECT_LT(lowest - yaw_min, 0.01);
   EXPECT_LT(yaw_max - highest, 0.01);
   EXPECT_GT(far, 0.999 * r);
   EXPECT_NEAR(mean_r2, 0.5 * r * r, 0.02 * r * r);
   EXPECT_NEAR(mean_x, 0.0, 0.01 * r);
   EXPECT_NEAR(mean_y, 0.0, 0.01 * r);
}

TEST(Placement, TurnsAboutTheWorldVerticalSoAnUprightObjectStaysUpright) {
   // An object lying on its side (90° about x): after the yaw its local x axis is still horizontal
   // and its local z still maps to the same height; the yaw composes on the world side.
   const double h = std::sqrt(0.5);
   const gaze_pose_t side{{0, 0, 0.03}, {h, 0, 0, h}};
   const ObjectPlacement p{7, kPi / 2, kPi / 2, 0.0};  // exactly +90° about z
   const gaze_pose_t out = placed_pose(side, p);
   // q_z(90°) ⊗ q_x(90°) = (0.5, 0.5, 0.5, 0.5).
   EXPECT_NEAR(out.orientation.x, 0.5, 1e-15);
   EXPECT_NEAR(out.orientation.y, 0.5, 1e-15);
   EXPECT_NEAR(out.orientation.z, 0.5, 1e-15);
   EXPECT_NEAR(out.orientation.w, 0.5, 1e-15);
   EXPECT_EQ(out.position.z, 0.03);
   EXPECT_EQ(out.position.x, 0.0);
   const gaze_quat_t &q = out.orientation;
   EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-15);
}

} // namespace
} // namespace gaze
