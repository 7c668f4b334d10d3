// settle_on_surface (core/objects/cloud_surface.h): a noisy cloud's points moved onto the surface
// they sample along their normals, the two sides of a thin wall kept apart, an inset into the
// object, refusals that name what is wrong.
#include "core/objects/cloud_surface.h"

#include "core/common/error.h"
#include "core/objects/object_from_points.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using gaze::settle_on_surface;
using gaze::test::throws_error;
using Eigen::Vector3d;

// A 60 × 60 mm patch of the plane z = `height` every 2 mm, each point `noise` m up or down at random.
void noisy_plane(double height, double noise, const Vector3d &normal, unsigned seed, std::vector<Vector3d> &points,
                 std::vector<Vector3d> &normals) {
   std::mt19937 random(seed);
   std::uniform_real_distribution<double> offset(-noise, noise);
   for (double x = -0.03; x <= 0.03; x += 0.002)
      for (double y = -0.03; y <= 0.03; y += 0.002) {
         points.emplace_back(x, y, height + offset(random));
         normals.push_back(normal);
      }
}

double worst_height_error(const std::vector<Vector3d> &points, double height, double inner) {
   double worst = 0;
   for (const Vector3d &p : points)
      if (std::abs(p.x()) < inner && std::abs(p.y()) < inner) worst = std::max(worst, std::abs(p.z() - height));
   return worst;
}

TEST(CloudSurface, NoiseAlongTheNormalIsAveragedAway) {
   std::vector<Vector3d> points, normals;
   noisy_plane(0.025, 0.004, Vector3d::UnitZ(), 3, points, normals);
   EXPECT_GT(worst_height_error(points, 0.025, 0.02), 0.0035);  // the noise as seen
   const auto settled = settle_on_surface(points, normals, 0.006, 0.0);
   ASSERT_EQ(settled.size(), points.size());
   // ~28 neighbours within 6 mm: their mean of uniform ±4 mm noise has σ 0.44 mm, so the worst of
   // the 400 inner points is within 4.5σ.
   EXPECT_LT(worst_height_error(settled, 0.025, 0.02), 0.002);
   // The points move along the normal only.
   for (size_t i = 0; i < points.size(); ++i) {
      EXPECT_DOUBLE_EQ(settled[i].x(), points[i].x());
      EXPECT_DOUBLE_EQ(settled[i].y(), points[i].y());
   }
}

TEST(CloudSurface, TheTwoSidesOfAThinWallStayApart) {
   // A 3 mm wall: its outer side faces up, its inner side down, 3 mm apart (within the radius).
   std::vector<Vector3d> points, normals;
   noisy_plane(0.003, 0.0, Vector3d::UnitZ(), 1, points, normals);
   const size_t outer = points.size();
   noisy_plane(0.0, 0.0, -Vector3d::UnitZ(), 2, points, normals);
   const auto settled = settle_on_surface(points, normals, 0.006, 0.0);
   for (size_t i = 0; i < settled.size(); ++i) EXPECT_NEAR(settled[i].z(), i < outer ? 0.003 : 0.0, 1e-12) << i;
}

TEST(CloudSurface, TheInsetMovesIntoTheObjectAgainstTheNormal) {
   const std::vector<Vector3d> points{{0.1, 0.0, 0.0}, {0.0, 0.0, 0.2}, {0.0, 0.0, 0.5}};
   const std::vector<Vector3d> normals{{2.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}};  // not unit; zero
   const auto settled = settle_on_surface(points, normals, 0.0, 0.01);
   EXPECT_NEAR((settled[0] - Vector3d(0.09, 0.0, 0.0)).norm(), 0.0, 1e-12);
   EXPECT_NEAR((settled[1] - Vector3d(0.0, 0.0, 0.19)).norm(), 0.0, 1e-12);
   EXPECT_EQ(settled[2], points[2]);  // no normal: stays
}

// What a camera sees of a box on the table (90 × 50 × 25 mm: its faces on lines of the 5 mm grid,
// so the noise spreads its points over the cells on both sides), its top and four sides every 2 mm,
// each point up to ±4 mm off along the face's normal.
void noisy_box(std::vector<Vector3d> &points, std::vector<Vector3d> &normals) {
   const Vector3d half(0.045, 0.025, 0.0125), centre(0.0, 0.0, 0.0125);
   std::mt19937 random(5);
   std::uniform_real_distribution<double> offset(-0.004, 0.004);
   for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
         if (axis == 2 && sign < 0) continue;  // the underside, on the table, is never seen
         const int u = (axis + 1) % 3, v = (axis + 2) % 3;
         for (double a = -half[u]; a <= half[u]; a += 0.002)
            for (double b = -half[v]; b <= half[v]; b += 0.002) {
               Vector3d n = Vector3d::Zero(), p = centre;
               n[axis] = sign;
               p[axis] += sign * half[axis];
               p[u] += a;
               p[v] += b;
               if (p.z() < 0.005) continue;  // the table cut of Γ
               points.push_back(p + n * offset(random));
               normals.push_back(n);
            }
      }
}

// Whether `p` (the points' frame) lies in one of the shell's boxes (the foot left out).
bool in_shell(const gaze::CloudObject &stand_in, const Vector3d &p) {
   for (const gaze::ConvexPiece &piece : stand_in.object.pieces) {
      if (piece.name == "foot") continue;
      const Vector3d local = piece.pose.inverse() * (p - stand_in.origin);
      if ((local.cwiseAbs() - piece.size).maxCoeff() <= 0) return true;
   }
   return false;
}

// Why the lift check settles Γ first: the cells of the raw points stand a cell proud of the box's
// faces; the settled points, half a cell inside, fill the cells just inside the faces and no more.
TEST(CloudSurface, TheStandInOfSettledPointsFitsTheBoxTheRawOneStandsProud) {
   std::vector<Vector3d> points, normals;
   noisy_box(points, normals);
   const gaze::CloudObject raw = gaze::object_from_points(points, 0.0, "raw", 0.1, 0.005);
   const gaze::CloudObject settled =
      gaze::object_from_points(settle_on_surface(points, normals, 0.006, 0.0025), 0.0, "settled", 0.1, 0.005);
   // 2.5 mm outside the middle of the top, a side and an end; 1 mm inside them.
   const std::vector<Vector3d> outside{{0.0, 0.0, 0.0275}, {0.0, 0.0275, 0.012}, {0.0475, 0.0, 0.012}};
   const std::vector<Vector3d> inside{{0.0, 0.0, 0.024}, {0.0, 0.024, 0.012}, {0.044, 0.0, 0.012}};
   for (size_t i = 0; i < outside.size(); ++i) {
      EXPECT_TRUE(in_shell(raw, outside[i])) << i;
      EXPECT_FALSE(in_shell(settled, outside[i])) << i;
      EXPECT_TRUE(in_shell(settled, inside[i])) << i;
   }
}

TEST(CloudSurface, BadInputIsAnErrorNamingIt) {
   const std::vector<Vector3d> one{{0, 0, 0}};
   const std::vector<Vector3d> up{{0, 0, 1}};
   const double nan = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"1 points but 0 normals"}, [&] { settle_on_surface(one, {}, 0.005, 0); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"radius"}, [&] { settle_on_surface(one, up, -0.001, 0); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"radius"}, [&] { settle_on_surface(one, up, nan, 0); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"inset"}, [&] { settle_on_surface(one, up, 0.005, -1); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"point 0"},
                            [&] { settle_on_surface({{nan, 0, 0}}, up, 0.005, 0); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"point 0", "normal"},
                            [&] { settle_on_surface(one, {{0, nan, 1}}, 0.005, 0); }));
   EXPECT_TRUE(settle_on_surface({}, {}, 0.005, 0.001).empty());
}

} // namespace
