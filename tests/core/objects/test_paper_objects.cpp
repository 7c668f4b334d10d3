// The paper's 14 objects (core/objects/paper_objects.h): every object for seed 0 (paper14) and five
// other seeds is a closed outward mesh of the documented size (docs/objects.md) with physical mass
// properties, convex pieces over the mesh (rings of wall boxes for hollow ones), in its resting
// pose; builds are deterministic per seed.
#include "core/objects/paper_objects.h"

#include "core/common/error.h"
#include "core/objects/mesh_geometry.h"
#include "tests/core/objects/object_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using gaze::ObjectModel;
using gaze::PieceShape;
using gaze::test::throws_error;

const uint64_t kSeeds[] = {0, 1, 2, 3, 42, 123456789};

struct Built {
   std::string id;
   uint64_t seed;
   ObjectModel model;
};

/// Every object for every seed, built once.
const std::vector<Built> &all_models() {
   static const std::vector<Built> models = [] {
      std::vector<Built> out;
      for (const std::string &id : gaze::paper_object_ids())
         for (uint64_t seed : kSeeds) out.push_back({id, seed, gaze::make_paper_object(id, seed)});
      return out;
   }();
   return models;
}

std::string label(const Built &b) { return b.id + " seed " + std::to_string(b.seed); }

/// Bounding-box size (x, y, z) in mm at seed 0, as in docs/objects.md.
const std::map<std::string, Eigen::Vector3d> kPaper14Size = {
    {"bowl_small", {130, 130, 60}},  {"bucket", {200, 223.5, 275.4}}, {"chopsticks", {230, 18, 8}},
    {"coke", {66, 66, 122}},         {"cup1", {85, 85, 100}},         {"dustpan", {325, 235, 95.9}},
    {"glass2", {76, 76, 120}},       {"guttering", {300, 115, 57.5}}, {"jug", {163.3, 120, 194}},
    {"mrmuscle", {113.5, 60, 260}},  {"mug1", {114, 82, 95}},         {"rennie", {100, 55, 25}},
    {"stand2", {140, 140, 260}},     {"toothpaste", {190, 45, 35}}};

const std::set<std::string> kHollow = {"mug1", "cup1", "glass2", "bowl_small", "bucket", "jug", "guttering", "dustpan"};

/// Distance from `p` (object frame) to a piece; a mesh piece is taken as its bounding box.
double distance_to_piece(const gaze::ConvexPiece &piece, const Eigen::Vector3d &p) {
   if (piece.shape == PieceShape::mesh) {
      const gaze::Aabb box = gaze::piece_bounds(piece);
      return (p - p.cwiseMax(box.min).cwiseMin(box.max)).norm();
   }
   const Eigen::Vector3d q = piece.pose.inverse() * p;
   const Eigen::Vector3d &s = piece.size;
   switch (piece.shape) {
   case PieceShape::box: return (q.cwiseAbs() - s).cwiseMax(0.0).norm();
   case PieceShape::cylinder:
      return std::hypot(std::max(0.0, std::hypot(q.x(), q.y()) - s[0]), std::max(0.0, std::abs(q.z()) - s[1]));
   case PieceShape::capsule: return std::max(0.0, (q - Eigen::Vector3d(0, 0, std::clamp(q.z(), -s[1], s[1]))).norm() - s[0]);
   case PieceShape::sphere: return std::max(0.0, q.norm() - s[0]);
   default: return INFINITY;
   }
}

TEST(PaperObject, ListsTheFourteenIdsOfThePaper) {
   const std::vector<std::string> expected = {"bowl_small", "bucket", "chopsticks", "coke",   "cup1",   "dustpan", "glass2",
                                              "guttering",  "jug",    "mrmuscle",   "mug1",   "rennie", "stand2",  "toothpaste"};
   EXPECT_EQ(gaze::paper_object_ids(), expected);
   for (const std::string &id : expected) EXPECT_TRUE(kPaper14Size.count(id)) << id;
}

TEST(PaperObject, EveryObjectBuildsForSeedZeroAndFiveOthers) {
   ASSERT_EQ(all_models().size(), 14u * 6u);
   for (const Built &b : all_models()) {
      EXPECT_EQ(b.model.id, b.id);
      EXPECT_GT(b.model.mesh.triangle_count(), 0u) << label(b);
      EXPECT_FALSE(b.model.pieces.empty()) << label(b);
      EXPECT_FALSE(b.model.parameters.empty()) << label(b);
   }
}

TEST(PaperObject, MeshesAreClosedOutwardAndWithoutDegenerateTriangles) {
   for (const Built &b : all_models()) {
      const gaze::TriangleMesh &m = b.model.mesh;
      ASSERT_EQ(m.vertices.size() % 3, 0u);
      ASSERT_EQ(m.triangles.size() % 3, 0u);
      for (uint32_t i : m.triangles) ASSERT_LT(i, m.vertex_count()) << label(b);
      for (float v : m.vertices) ASSERT_TRUE(std::isfinite(v)) << label(b);
      const gaze::test::EdgeCheck edges = gaze::test::check_edges(m);
      EXPECT_EQ(edges.unmatched, 0u) << label(b) << ": edges without their reverse (holes or flipped triangles)";
      EXPECT_EQ(edges.repeated, 0u) << label(b) << ": directed edges used twice (non-manifold)";
      // Outward: every closed part encloses a positive volume.
      for (const auto &part : gaze::test::components(m)) EXPECT_GT(gaze::test::volume_of(m, part), 0.0) << label(b);
      const auto [area, repeats] = gaze::test::smallest_area(m);
      EXPECT_FALSE(repeats) << label(b);
      EXPECT_GT(area, 1e-8) << label(b) << ": smallest triangle " << area * 1e6 << " mm²";
   }
}

TEST(PaperObject, Paper14SizesMatchTheTableAndSeedsStayWithinTheirSpread) {
   for (const Built &b : all_models()) {
      const auto [lo, hi] = gaze::test::bounds_of(b.model.mesh);
      const Eigen::Vector3d size = (hi - lo) * 1000.0, nominal = kPaper14Size.at(b.id);
      for (int k = 0; k < 3; ++k) {
         if (b.seed == 0) {
            EXPECT_NEAR(size[k], nominal[k], 1.0) << label(b) << " axis " << k;
         } else {
            EXPECT_GE(size[k], 0.85 * nominal[k] - 1.0) << label(b) << " axis " << k;
            EXPECT_LE(size[k], 1.15 * nominal[k] + 1.0) << label(b) << " axis " << k;
         }
      }
   }
}

TEST(PaperObject, CokeIsACanOf66By122Millimetres) {
   const ObjectModel coke = gaze::make_paper_object("coke");
   const auto [lo, hi] = gaze::test::bounds_of(coke.mesh);
   EXPECT_NEAR((hi.x() - lo.x()) * 1000, 66.0, 1.0);
   EXPECT_NEAR((hi.y() - lo.y()) * 1000, 66.0, 1.0);
   EXPECT_NEAR((hi.z() - lo.z()) * 1000, 122.0, 1.0);
   EXPECT_NEAR(coke.mass, 0.35, 0.03);  // a full 330 ml can
}

TEST(PaperObject, MassAndInertiaArePhysical) {
   for (const Built &b : all_models()) {
      const ObjectModel &m = b.model;
      EXPECT_GE(m.mass, gaze::kPaperObjectMinMass) << label(b);
      EXPECT_LE(m.mass, gaze::kPaperObjectMaxMass) << label(b);
      EXPECT_NEAR(m.density * gaze::test::volume_of(m.mesh), m.mass, 1e-6 * m.mass) << label(b) << ": density × volume = mass";
      EXPECT_TRUE(m.inertia.allFinite()) << label(b);
      EXPECT_LE((m.inertia - m.inertia.transpose()).cwiseAbs().maxCoeff(), 1e-12) << label(b) << ": symmetric";
      const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.inertia).eigenvalues();
      EXPECT_GT(moments.minCoeff(), 0.0) << label(b) << ": positive definite";
      for (int k = 0; k < 3; ++k)
         EXPECT_GE(moments[(k + 1) % 3] + moments[(k + 2) % 3], moments[k] * (1 - 1e-9)) << label(b) << ": triangle inequality";
      // A solid's inertia is bounded by its mass and extent: I ≤ m · (largest extent)².
      const auto [lo, hi] = gaze::test::bounds_of(m.mesh);
      EXPECT_LT(moments.maxCoeff(), m.mass * (hi - lo).squaredNorm()) << label(b);
   }
}

TEST(PaperObject, DensitiesAreTheStatedOnesAtPaper14) {
   const std::map<std::string, double> stated = {{"bowl_small", 2300}, {"bucket", 950}, {"chopsticks", 2700}, {"coke", 900},
                                                 {"cup1", 1050},       {"dustpan", 950}, {"glass2", 2500},    {"guttering", 1400},
                                                 {"jug", 950},         {"mrmuscle", 300}, {"mug1", 2300},     {"rennie", 600},
                                                 {"stand2", 700},      {"toothpaste", 1000}};
   for (const Built &b : all_models())
      if (b.seed == 0) {
         EXPECT_DOUBLE_EQ(b.model.density, stated.at(b.id)) << b.id;
      }
}

TEST(PaperObject, RestsOnTheTableWithItsFootprintCentredAndItsCentreOfMassAboveIt) {
   for (const Built &b : all_models()) {
      const ObjectModel &m = b.model;
      const auto [lo, hi] = gaze::test::bounds_of(m.mesh);
      EXPECT_EQ(lo.z(), 0.0) << label(b) << ": lowest point on the table";
      Eigen::Vector2d foot_lo(INFINITY, INFINITY), foot_hi(-INFINITY, -INFINITY);
      for (size_t i = 0; i < m.mesh.vertex_count(); ++i) {
         const Eigen::Vector3d p = gaze::test::corner(m.mesh, static_cast<uint32_t>(i));
         if (p.z() > 1e-3) continue;
         foot_lo = foot_lo.cwiseMin(p.head<2>());
         foot_hi = foot_hi.cwiseMax(p.head<2>());
      }
      EXPECT_LT(((foot_lo + foot_hi) / 2).norm(), 1e-4) << label(b) << ": footprint centred on the origin";
      const Eigen::Vector3d c = m.centre_of_mass;
      EXPECT_TRUE(c.x() > foot_lo.x() && c.x() < foot_hi.x() && c.y() > foot_lo.y() && c.y() < foot_hi.y())
         << label(b) << ": centre of mass (" << c.transpose() << ") over the footprint";
      EXPECT_GT(c.z(), 0.0) << label(b);
      EXPECT_LT(c.z(), hi.z()) << label(b);
   }
}

TEST(PaperObject, PiecesAreValidAndLieWithinTheMeshBoundsGrownByThreeMillimetres) {
   for (const Built &b : all_models()) {
      const gaze::Aabb bounds = gaze::mesh_bounds(b.model.mesh);
      std::set<std::string> names;
      for (const gaze::ConvexPiece &p : b.model.pieces) {
         EXPECT_TRUE(names.insert(p.name).second) << label(b) << ": duplicate piece name " << p.name;
         EXPECT_TRUE(p.pose.matrix().allFinite()) << label(b) << " " << p.name;
         EXPECT_NEAR(std::abs(p.pose.linear().determinant() - 1.0), 0.0, 1e-9) << label(b) << " " << p.name;
         if (p.shape == PieceShape::mesh) {
            EXPECT_GE(p.vertices.size(), 12u) << label(b) << " " << p.name;
         } else {
            EXPECT_TRUE(p.vertices.empty()) << label(b) << " " << p.name;
            EXPECT_GT(p.size[0], 0.0) << label(b) << " " << p.name;
            if (p.shape != PieceShape::sphere) {
               EXPECT_GT(p.size[1], 0.0) << label(b) << " " << p.name;
            }
            if (p.shape == PieceShape::box) {
               EXPECT_GT(p.size[2], 0.0) << label(b) << " " << p.name;
            }
         }
         EXPECT_TRUE(bounds.contains(gaze::piece_bounds(p), 0.003)) << label(b) << ": piece " << p.name << " sticks out";
      }
   }
}

TEST(PaperObject, PiecesCoverEveryMeshVertexWithinThreeMillimetres) {
   for (const Built &b : all_models()) {
      size_t uncovered = 0;
      double worst = 0;
      for (size_t i = 0; i < b.model.mesh.vertex_count(); ++i) {
         const Eigen::Vector3d p = gaze::test::corner(b.model.mesh, static_cast<uint32_t>(i));
         double nearest = INFINITY;
         for (const gaze::ConvexPiece &piece : b.model.pieces) nearest = std::min(nearest, distance_to_piece(piece, p));
         worst = std::max(worst, nearest);
         uncovered += nearest > 0.003 ? 1 : 0;
      }
      EXPECT_EQ(uncovered, 0u) << label(b) << ": farthest vertex " << worst * 1000 << " mm from every piece";
   }
}

TEST(PaperObject, HollowObjectsHaveRingsOfWallPiecesAndAnEmptyCavity) {
   for (const Built &b : all_models()) {
      if (!kHollow.count(b.id)) continue;
      size_t walls = 0;
      for (const gaze::ConvexPiece &p : b.model.pieces) walls += p.name.rfind("wall", 0) == 0 ? 1 : 0;
      EXPECT_GE(walls, 8u) << label(b);
      // A point well inside the cavity is clear of every piece: the pieces are a shell, not a hull.
      const auto [lo, hi] = gaze::test::bounds_of(b.model.mesh);
      Eigen::Vector3d cavity(0, 0, 0.5 * (hi.z() - lo.z()));
      if (b.id == "bucket") cavity.z() = 0.3 * (hi.z() - lo.z());  // below the upright handle's arc
      if (b.id == "dustpan") cavity.z() = 0.02;                   // above the floor, between the side plates
      if (b.id == "guttering") cavity.z() = 0.6 * (hi.z() - lo.z());
      for (const gaze::ConvexPiece &p : b.model.pieces)
         EXPECT_GT(distance_to_piece(p, cavity), 0.005) << label(b) << ": piece " << p.name << " fills the cavity";
   }
   for (const std::string id : {"chopsticks", "coke", "mrmuscle", "rennie", "stand2", "toothpaste"}) {
      const ObjectModel m = gaze::make_paper_object(id);
      EXPECT_LE(m.pieces.size(), 8u) << id << ": a solid object is a few pieces";
   }
}

TEST(PaperObject, OnlyTheGlassIsTransparent) {
   for (const Built &b : all_models()) EXPECT_EQ(b.model.transparent, b.id == "glass2") << label(b);
}

bool same_bits(const ObjectModel &a, const ObjectModel &b) {
   if (a.mesh.vertices.size() != b.mesh.vertices.size() || a.mesh.triangles != b.mesh.triangles) return false;
   if (std::memcmp(a.mesh.vertices.data(), b.mesh.vertices.data(), a.mesh.vertices.size() * sizeof(float)) != 0) return false;
   if (a.pieces.size() != b.pieces.size()) return false;
   for (size_t i = 0; i < a.pieces.size(); ++i) {
      const gaze::ConvexPiece &p = a.pieces[i], &q = b.pieces[i];
      if (p.name != q.name || p.shape != q.shape || p.vertices.size() != q.vertices.size()) return false;
      if (std::memcmp(p.size.data(), q.size.data(), sizeof(double) * 3) != 0) return false;
      if (std::memcmp(p.pose.data(), q.pose.data(), sizeof(double) * 16) != 0) return false;
      if (!p.vertices.empty() && std::memcmp(p.vertices.data(), q.vertices.data(), p.vertices.size() * sizeof(float)) != 0) return false;
   }
   return std::memcmp(&a.mass, &b.mass, sizeof(double)) == 0 && std::memcmp(a.inertia.data(), b.inertia.data(), 9 * sizeof(double)) == 0 &&
          std::memcmp(a.centre_of_mass.data(), b.centre_of_mass.data(), 3 * sizeof(double)) == 0 && a.parameters == b.parameters;
}

TEST(PaperObject, SameSeedGivesABitIdenticalModelAndAnotherSeedAnotherModel) {
   for (const Built &b : all_models()) {
      EXPECT_TRUE(same_bits(b.model, gaze::make_paper_object(b.id, b.seed))) << label(b);
      EXPECT_FALSE(same_bits(b.model, gaze::make_paper_object(b.id, b.seed + 1000))) << label(b);
   }
   // The default seed is the paper14 set, and every seeded parameter differs from its paper14 value.
   for (const std::string &id : gaze::paper_object_ids()) {
      EXPECT_TRUE(same_bits(gaze::make_paper_object(id), gaze::make_paper_object(id, 0))) << id;
      const ObjectModel base = gaze::make_paper_object(id), varied = gaze::make_paper_object(id, 7);
      ASSERT_EQ(base.parameters.size(), varied.parameters.size()) << id;
      for (size_t i = 0; i < base.parameters.size(); ++i) {
         const auto &[name, value] = base.parameters[i];
         EXPECT_EQ(name, varied.parameters[i].first);
         if (name == "density" || name == "mass" || name == "neck_length") continue;
         const double ratio = varied.parameters[i].second / value;
         EXPECT_NE(ratio, 1.0) << id << "." << name;
         EXPECT_LE(std::abs(ratio - 1.0), 0.15) << id << "." << name;
      }
   }
}

TEST(PaperObject, UnknownIdIsNotFoundAndListsTheKnownIds) {
   EXPECT_TRUE(throws_error(GAZE_ERROR_NOT_FOUND, {"'mug2'", "unknown id", "bowl_small", "mug1", "toothpaste"},
                            [] { gaze::make_paper_object("mug2"); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_NOT_FOUND, {"''"}, [] { gaze::make_paper_object("", 3); }));
}

TEST(PaperObject, BuildingAllFourteenTakesMilliseconds) {
   const int rounds = 20;
   const auto start = std::chrono::steady_clock::now();
   size_t triangles = 0;
   for (int r = 0; r < rounds; ++r)
      for (const std::string &id : gaze::paper_object_ids()) triangles += gaze::make_paper_object(id, static_cast<uint64_t>(r)).mesh.triangle_count();
   const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / rounds;
   std::printf("[ measure  ] all 14 paper objects: %.2f ms per set (%zu triangles per set)\n", ms, triangles / rounds);
   RecordProperty("all14_ms", std::to_string(ms));
   EXPECT_LT(ms, 500.0);
}

} // namespace
