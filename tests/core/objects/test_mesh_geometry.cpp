// Mesh measures and builders (core/objects/mesh_geometry.h, mesh_builder.h, object_model.h): mass
// properties against closed forms, edge topology on broken meshes, convexity, degenerate
// triangles, every builder closed and outward, piece bounds, the resting-pose offset.
#include "core/objects/mesh_builder.h"
#include "core/objects/mesh_geometry.h"
#include "core/objects/object_model.h"

#include "core/common/error.h"
#include "tests/core/objects/object_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using gaze::TriangleMesh;
using gaze::test::throws_error;
using Eigen::Vector2d;
using Eigen::Vector3d;

Eigen::Isometry3d at(const Vector3d &t, const Eigen::Matrix3d &r = Eigen::Matrix3d::Identity()) {
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.linear() = r;
   pose.translation() = t;
   return pose;
}

TriangleMesh moved_box(const Vector3d &half, const Eigen::Isometry3d &pose) {
   TriangleMesh m = gaze::box_mesh(half);
   gaze::transform_mesh(m, pose);
   return m;
}

void expect_closed_outward(const TriangleMesh &m, const char *what) {
   const gaze::test::EdgeCheck edges = gaze::test::check_edges(m);
   EXPECT_EQ(edges.unmatched, 0u) << what;
   EXPECT_EQ(edges.repeated, 0u) << what;
   EXPECT_TRUE(gaze::edge_report(m).closed()) << what;
   EXPECT_GT(gaze::test::volume_of(m), 0.0) << what;
   EXPECT_FALSE(gaze::test::smallest_area(m).second) << what;
   EXPECT_GT(gaze::test::smallest_area(m).first, 0.0) << what;
}

TEST(ObjectMeshGeometry, BoxMassPropertiesMatchTheClosedForm) {
   const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
   const Vector3d half(0.05, 0.1, 0.15), centre(0.2, -0.1, 0.4);
   const gaze::MassProperties mp = gaze::mesh_mass_properties(moved_box(half, at(centre, r)), 1000.0);
   EXPECT_NEAR(mp.volume, 0.1 * 0.2 * 0.3, 1e-9);
   EXPECT_NEAR(mp.mass, 6.0, 1e-5);
   EXPECT_LT((mp.centre_of_mass - centre).norm(), 1e-6);
   const Eigen::Matrix3d local = Vector3d(6.0 / 12 * (0.04 + 0.09), 6.0 / 12 * (0.01 + 0.09), 6.0 / 12 * (0.01 + 0.04)).asDiagonal();
   EXPECT_LT((mp.inertia - r * local * r.transpose()).cwiseAbs().maxCoeff(), 1e-6);
   // The box formula and combine() agree with the mesh.
   const gaze::MassProperties boxed = gaze::box_mass_properties(half, at(centre, r), 1000.0);
   EXPECT_LT((boxed.inertia - mp.inertia).cwiseAbs().maxCoeff(), 1e-6);
   const gaze::MassProperties twice = gaze::combine(boxed, gaze::box_mass_properties(half, at(centre + Vector3d(1, 0, 0), r), 1000.0));
   EXPECT_NEAR(twice.mass, 12.0, 1e-9);
   EXPECT_NEAR(twice.centre_of_mass.x(), centre.x() + 0.5, 1e-12);
   EXPECT_NEAR(twice.inertia(1, 1), 2 * boxed.inertia(1, 1) + 12.0 * 0.25, 1e-9);  // parallel axis
}

TEST(ObjectMeshGeometry, CylinderMassPropertiesConvergeToTheClosedForm) {
   const double r = 0.03, h = 0.1;
   const gaze::MassProperties mp = gaze::mesh_mass_properties(gaze::cylinder_mesh(r, 0, h, 256), 1000.0);
   const double m = 1000.0 * M_PI * r * r * h;
   EXPECT_NEAR(mp.mass / m, 1.0, 1e-3);
   EXPECT_NEAR(mp.centre_of_mass.z(), h / 2, 1e-7);
   EXPECT_NEAR(mp.inertia(2, 2) / (m * r * r / 2), 1.0, 2e-3);
   EXPECT_NEAR(mp.inertia(0, 0) / (m * (3 * r * r + h * h) / 12), 1.0, 2e-3);
}

TEST(ObjectMeshGeometry, MassPropertiesRefuseAnInsideOutMesh) {
   TriangleMesh m = gaze::box_mesh({0.1, 0.1, 0.1});
   gaze::flip_winding(m);
   EXPECT_LT(gaze::signed_volume(m), 0.0);
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"no positive volume"}, [&] { gaze::mesh_mass_properties(m, 1.0); }));
}

TEST(ObjectMeshGeometry, EdgeReportFindsHolesFlipsAndNonManifoldEdges) {
   const TriangleMesh box = gaze::box_mesh({0.1, 0.1, 0.1});
   EXPECT_TRUE(gaze::edge_report(box).closed());
   EXPECT_EQ(gaze::edge_report(box).edges, 18u);

   TriangleMesh hole = box;
   hole.triangles.resize(hole.triangles.size() - 3);
   EXPECT_EQ(gaze::edge_report(hole).boundary_edges, 3u);

   TriangleMesh flipped = box;
   std::swap(flipped.triangles[1], flipped.triangles[2]);
   EXPECT_EQ(gaze::edge_report(flipped).misoriented_edges, 3u);

   // The tests' own checker agrees.
   EXPECT_EQ(gaze::test::check_edges(box).unmatched, 0u);
   EXPECT_EQ(gaze::test::check_edges(hole).unmatched, 3u);
   EXPECT_GT(gaze::test::check_edges(flipped).unmatched + gaze::test::check_edges(flipped).repeated, 0u);

   TriangleMesh fin = box;
   fin.triangles.insert(fin.triangles.end(), {box.triangles[0], box.triangles[2], box.triangles[1]});
   EXPECT_GE(gaze::edge_report(fin).non_manifold_edges, 1u);
   EXPECT_FALSE(gaze::edge_report(fin).closed());
   EXPECT_GT(gaze::test::check_edges(fin).repeated, 0u);
}

TEST(ObjectMeshGeometry, DegenerateTrianglesAreFoundAndDropped) {
   TriangleMesh m;
   m.vertices = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
   m.triangles = {0, 1, 2, 0, 0, 1, 0, 1, 3};  // good, repeated index, collinear
   EXPECT_FALSE(gaze::is_degenerate_triangle(m, 0));
   EXPECT_TRUE(gaze::is_degenerate_triangle(m, 1));
   EXPECT_TRUE(gaze::is_degenerate_triangle(m, 2));
   EXPECT_EQ(gaze::drop_degenerate_triangles(m), 2u);
   EXPECT_EQ(m.triangles, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(ObjectMeshGeometry, ConvexityOfABoxACylinderAndAnLShape) {
   EXPECT_TRUE(gaze::is_convex(gaze::box_mesh({0.1, 0.2, 0.3})));
   EXPECT_TRUE(gaze::is_convex(gaze::cylinder_mesh(0.03, 0, 0.1, 48)));
   const TriangleMesh l_shape = gaze::convex_prism_mesh({{0, 0}, {0.1, 0}, {0.1, 0.02}, {0.02, 0.02}, {0.02, 0.1}, {0, 0.1}},
                                                        Eigen::Isometry3d::Identity(), 0.05);
   EXPECT_FALSE(gaze::is_convex(l_shape));
   TriangleMesh two = gaze::box_mesh({0.1, 0.1, 0.1});
   gaze::append_mesh(two, moved_box({0.1, 0.1, 0.1}, at({1, 0, 0})));
   EXPECT_FALSE(gaze::is_convex(two)) << "two boxes are not one convex body";
}

TEST(ObjectMeshGeometry, CheckMeshNamesTheBadVertexOrIndex) {
   TriangleMesh m = gaze::box_mesh({0.1, 0.1, 0.1});
   EXPECT_NO_THROW(gaze::check_mesh(m, "box"));
   TriangleMesh nan = m;
   nan.vertices[7] = NAN;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"box", "vertex 2", "non-finite"}, [&] { gaze::check_mesh(nan, "box"); }));
   TriangleMesh index = m;
   index.triangles[4] = 8;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"triangle 1", "vertex 8", "[0, 8)"}, [&] { gaze::check_mesh(index, "box"); }));
   TriangleMesh partial = m;
   partial.vertices.pop_back();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"multiple of 3"}, [&] { gaze::check_mesh(partial, "box"); }));
}

TEST(ObjectMeshBuilder, EveryBuilderGivesAClosedOutwardMesh) {
   expect_closed_outward(gaze::box_mesh({0.01, 0.02, 0.03}), "box");
   expect_closed_outward(gaze::cylinder_mesh(0.02, -0.01, 0.05, 24), "cylinder");
   expect_closed_outward(gaze::lathe_mesh({{0, 0}, {0.03, 0}, {0.03, 0.1}, {0.027, 0.1}, {0.027, 0.004}, {0, 0.004}}, 32), "cup lathe");
   // Given clockwise, the lathe profile still winds outward.
   expect_closed_outward(gaze::lathe_mesh({{0, 0.1}, {0.03, 0.1}, {0.03, 0}, {0, 0}}, 16), "reversed lathe");
   std::array<Vector3d, 8> sheared;
   for (int i = 0; i < 8; ++i) sheared[i] = Vector3d((i & 1) ? 0.1 : 0, (i & 2) ? 0.02 : 0, (i & 4) ? 0.03 : 0) + Vector3d((i & 4) ? 0.02 : 0, 0, 0);
   expect_closed_outward(gaze::hexahedron_mesh(sheared), "sheared hexahedron");
   expect_closed_outward(gaze::convex_prism_mesh({{0, 0}, {0.1, 0}, {0.05, 0.08}}, at({1, 2, 3}), 0.01), "triangle prism");
   std::vector<Vector2d> outer, inner;
   for (int k = 0; k <= 16; ++k) {
      const double a = M_PI * k / 16;
      outer.emplace_back(0.05 * std::cos(a), 0.05 * std::sin(a));
      inner.emplace_back(0.045 * std::cos(a), 0.045 * std::sin(a));
   }
   expect_closed_outward(gaze::strip_prism_mesh(outer, inner, Eigen::Isometry3d::Identity(), 0.2), "half-ring strip");
   expect_closed_outward(gaze::strip_prism_mesh(inner, outer, Eigen::Isometry3d::Identity(), 0.2), "half-ring strip, sides swapped");
   std::vector<std::vector<Vector3d>> rings;
   for (int s = 0; s < 4; ++s) {
      std::vector<Vector3d> ring;
      for (const Vector2d &q : gaze::superellipse_points(0.03 - 0.005 * s, 0.02, 4.0, 20)) ring.emplace_back(q.x(), q.y(), 0.05 * s);
      rings.push_back(ring);
   }
   expect_closed_outward(gaze::loft_mesh(rings), "loft");
   std::vector<Vector3d> path;
   for (int k = 0; k <= 20; ++k) path.emplace_back(0.04 * std::cos(M_PI * k / 20), 0, 0.04 * std::sin(M_PI * k / 20));
   expect_closed_outward(gaze::tube_mesh(path, Vector3d::UnitY(), 0.004, 0.006, 12), "tube");
}

TEST(ObjectMeshBuilder, SuperellipsePointsLieOnTheCurve) {
   for (double n : {2.0, 4.0}) {
      const auto points = gaze::superellipse_points(0.05, 0.03, n, 36);
      ASSERT_EQ(points.size(), 36u);
      EXPECT_NEAR(points[0].x(), 0.05, 1e-15);
      for (const Vector2d &p : points) EXPECT_NEAR(std::pow(std::abs(p.x() / 0.05), n) + std::pow(std::abs(p.y() / 0.03), n), 1.0, 1e-9);
   }
}

TEST(ObjectMeshBuilder, BadInputIsRefusedNamingTheBuilder) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"lathe_mesh", "axis"}, [] { gaze::lathe_mesh({{0.01, 0}, {0.02, 0}, {0, 1}}, 8); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"lathe_mesh", "r > 0"}, [] { gaze::lathe_mesh({{0, 0}, {0, 0.5}, {0, 1}}, 8); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"box_mesh"}, [] { gaze::box_mesh({0.1, 0, 0.1}); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"loft_mesh", "number of points"}, [] {
      gaze::loft_mesh({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}}});
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"prism_mesh", "no volume"}, [] {
      gaze::convex_prism_mesh({{0, 0}, {1, 0}, {2, 0}}, Eigen::Isometry3d::Identity(), 1.0);
   }));
}

TEST(ObjectModelPieces, BoundsAreExactForEveryShape) {
   const Eigen::Matrix3d tilt = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();  // local z → x
   const gaze::Aabb box = gaze::piece_bounds(gaze::box_piece("b", {0.01, 0.02, 0.03}, at({1, 0, 0}, tilt)));
   EXPECT_LT((box.min - Vector3d(0.97, -0.02, -0.01)).norm(), 1e-12);
   EXPECT_LT((box.max - Vector3d(1.03, 0.02, 0.01)).norm(), 1e-12);
   const gaze::Aabb cylinder = gaze::piece_bounds(gaze::cylinder_piece("c", 0.01, 0.05, at({0, 0, 0}, tilt)));
   EXPECT_LT((cylinder.max - Vector3d(0.05, 0.01, 0.01)).norm(), 1e-12);
   const gaze::Aabb capsule = gaze::piece_bounds(gaze::capsule_piece("k", 0.01, 0.05, at({0, 0, 0}, tilt)));
   EXPECT_LT((capsule.max - Vector3d(0.06, 0.01, 0.01)).norm(), 1e-12);
   const gaze::Aabb sphere = gaze::piece_bounds(gaze::sphere_piece("s", 0.02, at({0, 0, 1})));
   EXPECT_LT((sphere.min - Vector3d(-0.02, -0.02, 0.98)).norm(), 1e-12);
   const gaze::Aabb hull = gaze::piece_bounds(gaze::mesh_piece("m", {0, 0, 0, 0.1f, 0.2f, 0.3f, -0.1f, 0, 0}));
   EXPECT_NEAR(hull.min.x(), -0.1, 1e-7);
   EXPECT_NEAR(hull.max.z(), 0.3, 1e-7);
   EXPECT_STREQ(gaze::piece_shape_name(gaze::PieceShape::cylinder), "cylinder");
}

TEST(ObjectModelPieces, PlaceOnTableMovesMeshPiecesAndCentreOfMassTogether) {
   gaze::ObjectModel m;
   m.mesh = moved_box({0.05, 0.02, 0.01}, at({0.3, -0.2, 0.5}));
   m.pieces.push_back(gaze::box_piece("box", {0.05, 0.02, 0.01}, at({0.3, -0.2, 0.5})));
   m.pieces.push_back(gaze::mesh_piece("hull", m.mesh.vertices));
   m.centre_of_mass = {0.3, -0.2, 0.5};
   EXPECT_LT((gaze::table_offset(m.mesh) - Vector3d(-0.3, 0.2, -0.49)).norm(), 1e-7);
   gaze::place_on_table(m);
   const gaze::Aabb bounds = gaze::mesh_bounds(m.mesh);
   EXPECT_NEAR(bounds.min.z(), 0.0, 1e-12);
   EXPECT_LT(bounds.centre().head<2>().norm(), 1e-7);
   EXPECT_LT((m.centre_of_mass - Vector3d(0, 0, 0.01)).norm(), 1e-7);
   EXPECT_LT((m.pieces[0].pose.translation() - Vector3d(0, 0, 0.01)).norm(), 1e-7);
   EXPECT_LT((gaze::piece_bounds(m.pieces[1]).min - bounds.min).norm(), 1e-7);
}

} // namespace
