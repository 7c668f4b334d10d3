// object_from_mesh (core/objects/object_from_mesh.h): resting pose, one hull piece for a convex
// mesh, voxel boxes (at most max_boxes) otherwise, mass properties, refusals.
#include "core/objects/object_from_mesh.h"

#include "core/common/error.h"
#include "core/objects/mesh_builder.h"
#include "core/objects/mesh_file.h"
#include "core/objects/mesh_geometry.h"
#include "core/objects/paper_objects.h"
#include "tests/core/io/io_test_support.h"
#include "tests/core/objects/object_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace {

using gaze::ObjectModel;
using gaze::PieceShape;
using gaze::TriangleMesh;
using gaze::test::throws_error;
using Eigen::Vector3d;

Eigen::Isometry3d at(const Vector3d &t, double yaw = 0) {
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.linear() = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
   pose.translation() = t;
   return pose;
}

TriangleMesh moved(TriangleMesh m, const Eigen::Isometry3d &pose) {
   gaze::transform_mesh(m, pose);
   return m;
}

double box_volume(const ObjectModel &m) {
   double v = 0;
   for (const gaze::ConvexPiece &p : m.pieces) v += 8 * p.size.prod();
   return v;
}

void expect_physical(const ObjectModel &m, double mass, const char *what) {
   EXPECT_DOUBLE_EQ(m.mass, mass) << what;
   EXPECT_GT(m.density, 0.0) << what;
   EXPECT_LE((m.inertia - m.inertia.transpose()).cwiseAbs().maxCoeff(), 1e-12) << what;
   const Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.inertia).eigenvalues();
   EXPECT_GT(moments.minCoeff(), 0.0) << what;
   for (int k = 0; k < 3; ++k) EXPECT_GE(moments[(k + 1) % 3] + moments[(k + 2) % 3], moments[k] * (1 - 1e-9)) << what;
}

void expect_resting(const ObjectModel &m, const char *what) {
   const gaze::Aabb bounds = gaze::mesh_bounds(m.mesh);
   EXPECT_EQ(bounds.min.z(), 0.0) << what;
   EXPECT_LT(gaze::footprint_bounds(m.mesh).centre().head<2>().norm(), 1e-6) << what;
   for (const gaze::ConvexPiece &p : m.pieces) EXPECT_TRUE(bounds.contains(gaze::piece_bounds(p), 1e-6)) << what << " " << p.name;
}

TEST(ObjectFromMesh, ConvexMeshBecomesOneHullPieceOnTheTable) {
   const TriangleMesh box = moved(gaze::box_mesh({0.05, 0.03, 0.02}), at({0.4, -0.3, 0.7}, 0.5));
   const ObjectModel m = gaze::object_from_mesh(box, "block", 0.2);
   EXPECT_EQ(m.id, "block");
   ASSERT_EQ(m.pieces.size(), 1u);
   EXPECT_EQ(m.pieces[0].name, "hull");
   EXPECT_EQ(m.pieces[0].shape, PieceShape::mesh);
   EXPECT_EQ(m.pieces[0].vertices.size(), 24u);
   expect_resting(m, "block");
   expect_physical(m, 0.2, "block");
   EXPECT_LT((m.centre_of_mass - Vector3d(0, 0, 0.02)).norm(), 1e-6);
   EXPECT_NEAR(m.inertia(2, 2), 0.2 / 12 * (0.01 + 0.0036), 1e-8);
   EXPECT_NEAR(m.density, 0.2 / (0.1 * 0.06 * 0.04), 1e-2);
   EXPECT_FALSE(m.transparent);
   EXPECT_TRUE(m.parameters.empty());
   EXPECT_EQ(gaze::object_from_mesh(gaze::cylinder_mesh(0.03, 0, 0.1, 32), "can", 0.3).pieces.size(), 1u);
}

TEST(ObjectFromMesh, AnLShapeIsCutIntoAFewExactBoxes) {
   // L-shaped profile in x–z, 4 cm deep: exactly representable by two boxes on a 32-cell grid.
   Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
   frame.linear().col(0) = Vector3d::UnitX();
   frame.linear().col(1) = Vector3d::UnitZ();
   frame.linear().col(2) = -Vector3d::UnitY();
   const TriangleMesh l_shape =
      gaze::convex_prism_mesh({{0, 0}, {0.16, 0}, {0.16, 0.04}, {0.04, 0.04}, {0.04, 0.16}, {0, 0.16}}, frame, 0.04);
   const ObjectModel m = gaze::object_from_mesh(l_shape, "ell", 0.1);
   EXPECT_LE(m.pieces.size(), 3u);
   EXPECT_GE(m.pieces.size(), 2u);
   for (const gaze::ConvexPiece &p : m.pieces) {
      EXPECT_EQ(p.shape, PieceShape::box);
      EXPECT_EQ(p.name.rfind("voxel_", 0), 0u);
   }
   EXPECT_NEAR(box_volume(m), gaze::test::volume_of(m.mesh), 1e-9);
   expect_resting(m, "ell");
   expect_physical(m, 0.1, "ell");
}

TEST(ObjectFromMesh, HollowMugGetsAtMostSixtyFourBoxesAndKeepsItsCavity) {
   const ObjectModel paper = gaze::make_paper_object("mug1");
   const auto start = std::chrono::steady_clock::now();
   const ObjectModel m = gaze::object_from_mesh(moved(paper.mesh, at({1, 2, 3}, 1.0)), "mug_from_file", paper.mass);
   const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
   std::printf("[ measure  ] object_from_mesh(mug1, %zu triangles): %zu boxes in %.1f ms\n", m.mesh.triangle_count(), m.pieces.size(), ms);
   EXPECT_LE(m.pieces.size(), gaze::kMaxVoxelBoxes);
   EXPECT_GE(m.pieces.size(), 8u);
   expect_resting(m, "mug");
   expect_physical(m, paper.mass, "mug");
   // Mass properties come from the closed mesh: the same as the paper model's up to the yaw.
   const Eigen::Matrix3d r = Eigen::AngleAxisd(1.0, Vector3d::UnitZ()).toRotationMatrix();
   EXPECT_LT((m.inertia - r * paper.inertia * r.transpose()).cwiseAbs().maxCoeff(), 1e-3 * paper.inertia.norm());
   EXPECT_NEAR(m.centre_of_mass.z(), paper.centre_of_mass.z(), 1e-5);
   // The boxes hold roughly the wall's volume and leave the inside of the cup empty.
   const double ratio = box_volume(m) / gaze::test::volume_of(m.mesh);
   EXPECT_GT(ratio, 0.5);
   EXPECT_LT(ratio, 3.0);
   // The cup's axis is the footprint's centre, the origin.
   for (const gaze::ConvexPiece &p : m.pieces) {
      const Vector3d q = (p.pose.inverse() * Vector3d(0, 0, 0.06)).cwiseAbs();
      EXPECT_FALSE((q.array() < p.size.array()).all()) << p.name << " fills the cup";
   }
   // A smaller bound gives fewer, coarser boxes.
   EXPECT_LE(gaze::object_from_mesh(paper.mesh, "mug8", paper.mass, 8).pieces.size(), 8u);
}

TEST(ObjectFromMesh, EveryPaperMeshGivesAtMostSixtyFourPieces) {
   for (const std::string &id : gaze::paper_object_ids()) {
      const ObjectModel paper = gaze::make_paper_object(id);
      const ObjectModel m = gaze::object_from_mesh(paper.mesh, id, paper.mass);
      EXPECT_LE(m.pieces.size(), gaze::kMaxVoxelBoxes) << id;
      EXPECT_FALSE(m.pieces.empty()) << id;
      expect_resting(m, id.c_str());
      expect_physical(m, paper.mass, id.c_str());
      EXPECT_LT((m.centre_of_mass - paper.centre_of_mass).norm(), 1e-5) << id << ": already in the resting pose";
      // The boxes cover the mesh: every vertex lies in one (a hull covers it by definition).
      if (m.pieces[0].shape == PieceShape::mesh) continue;
      size_t outside = 0;
      for (size_t i = 0; i < m.mesh.vertex_count(); ++i) {
         const Vector3d p = gaze::vertex(m.mesh, i);
         bool in = false;
         for (const gaze::ConvexPiece &b : m.pieces)
            in = in || ((b.pose.inverse() * p).cwiseAbs().array() <= b.size.array() + 1e-6).all();
         outside += in ? 0 : 1;
      }
      EXPECT_EQ(outside, 0u) << id << ": vertices outside every box";
   }
}

TEST(ObjectFromMesh, InsideOutMeshIsTurnedOutwardAndUnusedVerticesAreIgnored) {
   TriangleMesh box = moved(gaze::box_mesh({0.05, 0.05, 0.05}), at({0, 0, 0.05}));
   gaze::flip_winding(box);
   box.vertices.insert(box.vertices.end(), {5.0f, 5.0f, -5.0f});  // used by no triangle
   const ObjectModel m = gaze::object_from_mesh(box, "flipped", 0.1);
   EXPECT_GT(gaze::test::volume_of(m.mesh), 0.0);
   EXPECT_EQ(m.mesh.vertex_count(), 8u);
   expect_resting(m, "flipped");
   expect_physical(m, 0.1, "flipped");
}

TEST(ObjectFromMesh, OpenMeshTakesItsMassPropertiesFromTheBoxes) {
   // box_mesh's faces are −x, +x, −y, +y, −z, +z, two triangles each: keep −x, −z and +z, so
   // every vertical ray still enters and leaves.
   const TriangleMesh full = moved(gaze::box_mesh({0.04, 0.02, 0.01}), at({0, 0, 0.01}));
   TriangleMesh open = full;
   open.triangles.assign(full.triangles.begin(), full.triangles.begin() + 6);
   open.triangles.insert(open.triangles.end(), full.triangles.end() - 12, full.triangles.end());
   ASSERT_FALSE(gaze::edge_report(open).closed());
   const ObjectModel m = gaze::object_from_mesh(open, "open", 0.05);
   EXPECT_NEAR(box_volume(m), 0.08 * 0.04 * 0.02, 1e-9);
   expect_physical(m, 0.05, "open");
   EXPECT_NEAR(m.inertia(2, 2), 0.05 / 12 * (0.0064 + 0.0016), 1e-8);
   // A single face is flat: it encloses nothing.
   TriangleMesh lid;
   lid.vertices = full.vertices;
   lid.triangles.assign(full.triangles.end() - 6, full.triangles.end());
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"'lid'", "flat"}, [&] { gaze::object_from_mesh(lid, "lid", 0.1); }));
}

TEST(ObjectFromMesh, LoadedFilesBecomeObjects) {
   gaze::test::TempDir dir;
   const ObjectModel paper = gaze::make_paper_object("guttering", 3);
   gaze::save_stl(paper.mesh, dir.file("gutter.stl"));
   const gaze::MeshReadResult read = gaze::load_mesh(dir.file("gutter.stl"));
   const ObjectModel m = gaze::object_from_mesh(read.mesh, "gutter", 0.18);
   EXPECT_LE(m.pieces.size(), gaze::kMaxVoxelBoxes);
   expect_resting(m, "gutter");
   expect_physical(m, 0.18, "gutter");
}

TEST(ObjectFromMesh, BadArgumentsAreRefusedNamingTheProblem) {
   const TriangleMesh box = gaze::box_mesh({0.05, 0.05, 0.05});
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"id is empty"}, [&] { gaze::object_from_mesh(box, "", 0.1); }));
   for (double mass : {0.0, -1.0, double(NAN), double(INFINITY)})
      EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"'b'", "mass must be finite and > 0"}, [&] { gaze::object_from_mesh(box, "b", mass); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"max_boxes"}, [&] { gaze::object_from_mesh(box, "b", 0.1, 0); }));
   TriangleMesh nan = box;
   nan.vertices[4] = NAN;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"'b'", "vertex 1", "non-finite"}, [&] { gaze::object_from_mesh(nan, "b", 0.1); }));
   TriangleMesh index = box;
   index.triangles[0] = 99;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"'b'", "vertex 99"}, [&] { gaze::object_from_mesh(index, "b", 0.1); }));
   TriangleMesh degenerate;
   degenerate.vertices = {0, 0, 0, 1, 0, 0, 2, 0, 0};
   degenerate.triangles = {0, 1, 2};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"no non-degenerate triangle"}, [&] { gaze::object_from_mesh(degenerate, "b", 0.1); }));
}

} // namespace
