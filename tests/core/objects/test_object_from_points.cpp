// object_from_points (core/objects/object_from_points.h): a cloud's occupied cells as boxes on a
// foot, in the resting-pose frame placed where the cloud is, the mass spread over them, refusals
// that name what is wrong.
#include "core/objects/object_from_points.h"

#include "core/common/error.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using gaze::test::throws_error;
using Eigen::Vector3d;

// Points on the side of a cylinder of radius r and height h standing on z = 0 at (x, y).
std::vector<Vector3d> cylinder_side(double x, double y, double r, double h, double spacing) {
   std::vector<Vector3d> points;
   const int around = static_cast<int>(std::ceil(2 * M_PI * r / spacing)), up = static_cast<int>(std::ceil(h / spacing));
   for (int k = 0; k <= up; ++k)
      for (int a = 0; a < around; ++a) {
         const double t = 2 * M_PI * a / around;
         points.emplace_back(x + r * std::cos(t), y + r * std::sin(t), h * k / up);
      }
   return points;
}

TEST(ObjectFromPoints, TheBoxesCoverEveryPointWhereTheObjectIsPlaced) {
   const auto points = cylinder_side(0.6, -0.1, 0.033, 0.12, 0.002);
   const gaze::CloudObject placed = gaze::object_from_points(points, 0.0, "can", 0.3, 0.005);
   const gaze::ObjectModel &m = placed.object;
   // The frame: the foot's underside, centred under the can, on the lowest grid line (z = 0 here).
   EXPECT_NEAR(placed.origin.x(), 0.6, 1e-3);
   EXPECT_NEAR(placed.origin.y(), -0.1, 1e-3);
   EXPECT_NEAR(placed.origin.z(), 0.0, 1e-12);
   EXPECT_EQ(m.id, "can");
   ASSERT_GE(m.pieces.size(), 2u);
   // The last piece is the foot, the only one on the table: half a cell thick, as wide as the can.
   const gaze::ConvexPiece &foot = m.pieces.back();
   EXPECT_EQ(foot.name, "foot");
   EXPECT_TRUE(foot.touches_table);
   EXPECT_NEAR(foot.size.x(), 0.033, 1e-3);
   EXPECT_NEAR(foot.size.y(), 0.033, 1e-3);
   EXPECT_NEAR(foot.size.z(), 0.00125, 1e-9);
   EXPECT_TRUE(foot.pose.translation().isApprox(Vector3d(0, 0, 0.00125), 1e-9));
   for (size_t i = 0; i + 1 < m.pieces.size(); ++i) EXPECT_FALSE(m.pieces[i].touches_table) << m.pieces[i].name;
   for (const Vector3d &p : points) {
      bool inside = false;
      for (const gaze::ConvexPiece &piece : m.pieces)
         inside = inside || ((p - placed.origin - piece.pose.translation()).cwiseAbs().array() <= piece.size.array() + 1e-12).all();
      ASSERT_TRUE(inside) << p.transpose();
   }
   // A shell: the centre of the can is empty, so the centre of mass is near the axis, not in a box.
   EXPECT_NEAR(m.centre_of_mass.x(), 0.0, 0.003);
   EXPECT_NEAR(m.centre_of_mass.y(), 0.0, 0.003);
   EXPECT_NEAR(m.centre_of_mass.z(), 0.06, 0.004);
   EXPECT_DOUBLE_EQ(m.mass, 0.3);
   // A thin-walled tube of radius ≈ r about its axis: I_zz ≈ m r², within the cell's thickness.
   EXPECT_NEAR(m.inertia(2, 2), 0.3 * 0.033 * 0.033, 0.3 * 0.033 * 0.033 * 0.25);
   // Merged: far fewer boxes than occupied cells (a 5 mm shell of this can has about 1000).
   EXPECT_LT(m.pieces.size(), 600u);
}

TEST(ObjectFromPoints, TheGridIsFixedInSpaceSoTheOrderOfThePointsChangesNothing) {
   auto points = cylinder_side(0.0, 0.0, 0.03, 0.05, 0.003);
   const gaze::ObjectModel a = gaze::object_from_points(points, 0.0, "a", 0.1, 0.004).object;
   std::reverse(points.begin(), points.end());
   const gaze::ObjectModel b = gaze::object_from_points(points, 0.0, "b", 0.1, 0.004).object;
   ASSERT_EQ(a.pieces.size(), b.pieces.size());
   for (size_t i = 0; i < a.pieces.size(); ++i) {
      EXPECT_EQ(a.pieces[i].size, b.pieces[i].size);
      EXPECT_EQ(a.pieces[i].pose.translation(), b.pieces[i].pose.translation());
   }
}

// The foot spans the whole cloud's footprint and stands on the support: a stand seen as a thin
// base ring and a post stands on it, its shell's centre of mass over the foot.
TEST(ObjectFromPoints, TheFootSpansTheFootprintFromTheSupportUp) {
   std::vector<Vector3d> points = cylinder_side(0.2, 0.3, 0.07, 0.012, 0.003);  // the base, 12 mm tall
   for (const Vector3d &p : cylinder_side(0.2, 0.3, 0.014, 0.25, 0.003)) points.push_back(p + Vector3d(0, 0, 0.012));
   for (Vector3d &p : points) p.z() += 0.004;  // the camera missed the lowest 4 mm
   const gaze::CloudObject placed = gaze::object_from_points(points, 0.0, "stand", 0.24, 0.005);
   const gaze::ConvexPiece &foot = placed.object.pieces.back();
   EXPECT_NEAR(foot.size.x(), 0.07, 1e-3);
   EXPECT_NEAR(foot.size.y(), 0.07, 1e-3);
   EXPECT_NEAR(2 * foot.size.z(), 0.004 + 0.0025, 1e-9);  // the support to half a cell above the lowest point
   EXPECT_NEAR(placed.origin.z(), 0.0, 1e-12);
   EXPECT_NEAR(foot.pose.translation().z() - foot.size.z(), 0.0, 1e-12);
   EXPECT_LT(placed.object.centre_of_mass.head<2>().norm(), 0.002);
}

TEST(ObjectFromPoints, CellsWithTooFewPointsAreLeftOut) {
   std::vector<Vector3d> points(5, Vector3d(0.001, 0.001, 0.001));
   points.emplace_back(0.101, 0.001, 0.001);  // a lone point 10 cm away
   EXPECT_EQ(gaze::object_from_points(points, 0.0, "p", 0.1, 0.01, 1).object.pieces.size(), 3u);  // two cells and the foot
   const gaze::CloudObject m = gaze::object_from_points(points, 0.0, "p", 0.1, 0.01, 2);
   ASSERT_EQ(m.object.pieces.size(), 2u);
   EXPECT_TRUE((m.origin + m.object.pieces[0].pose.translation()).isApprox(Vector3d(0.005, 0.005, 0.005)));
}

TEST(ObjectFromPoints, BadInputIsRefusedByName) {
   const std::vector<Vector3d> one{Vector3d(0, 0, 0)};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"no points"}, [] { gaze::object_from_points({}, 0.0, "x", 1, 0.01); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"id is empty"}, [&] { gaze::object_from_points(one, 0.0, "", 1, 0.01); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"mass"}, [&] { gaze::object_from_points(one, 0.0, "x", 0, 0.01); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"cell"}, [&] {
      gaze::object_from_points(one, 0.0, "x", 1, std::numeric_limits<double>::quiet_NaN());
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"support"}, [&] {
      gaze::object_from_points(one, std::numeric_limits<double>::infinity(), "x", 1, 0.01);
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"min_points"}, [&] { gaze::object_from_points(one, 0.0, "x", 1, 0.01, 0); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"point 1", "not finite"}, [] {
      gaze::object_from_points({Vector3d(0, 0, 0), Vector3d(0, std::numeric_limits<double>::infinity(), 0)}, 0.0, "x", 1, 0.01);
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"2^26 cells"}, [] {
      gaze::object_from_points({Vector3d(0, 0, 0), Vector3d(1e3, 1e3, 1e3)}, 0.0, "x", 1, 0.001);
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"holds 2 points"}, [&] { gaze::object_from_points(one, 0.0, "x", 1, 0.01, 2); }));
}

} // namespace
