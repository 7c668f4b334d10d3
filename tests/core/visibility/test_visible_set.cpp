/// Visible sets (SPEC.md "Visible set") on tiny maps whose answer is known, and the fast ray traversal
/// against the naive OctoMap reference.

#include "core/visibility/key_ray_traversal.h"
#include "core/visibility/naive_visible_set.h"
#include "core/visibility/region.h"
#include "core/visibility/visible_set.h"

#include "tests/core/test_support.h"
#include "tests/core/visibility/visibility_test_support.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace gaze {
namespace {

constexpr float kFree = -1.0f;
constexpr float kOccupied = 1.0f;
constexpr int K = DenseGrid::kKeyOffset;

/// @brief A pinhole of `n` × `n` pixels whose centre pixel looks exactly down the optical axis.
gaze_intrinsics_t pinhole(uint32_t n, double f, double max_range = 3.0) {
   const double c = (static_cast<double>(n) - 1.0) / 2.0;
   return gaze_intrinsics_t{n, n, f, f, c, c, 0.0, max_range};
}

/// @brief A 10 × 3 × 3 grid of 0.1 m voxels over x ∈ [0, 1), y, z ∈ [0, 0.3): a corridor along x at
/// (y, z) keys (1, 1), free, everything else unknown.
DenseGrid corridor() {
   DenseGrid grid(0.1, {0.0, 0.0, 0.0}, {0.95, 0.25, 0.25});
   EXPECT_EQ(grid.size()[0], 10);
   EXPECT_EQ(grid.size()[1], 3);
   for (long x = 0; x < 10; ++x) grid.at(grid.index(K + x, K + 1, K + 1)) = kFree;
   return grid;
}

float &cell(DenseGrid &grid, long x, long y, long z) { return grid.at(grid.index(K + x, K + y, K + z)); }

/// @brief The corridor camera: 0.5 m before the grid, looking along +x down the corridor.
gaze_pose_t corridor_camera() { return test::look_at({-0.5, 0.15, 0.15}, {1.0, 0.15, 0.15}); }

std::set<uint64_t> indices(const ViewVisibility &view) {
   std::set<uint64_t> out;
   for (const VisibleVoxel &v : view.voxels) out.insert(v.index);
   return out;
}

std::set<uint64_t> corridor_indices(const DenseGrid &grid, long first, long last) {
   std::set<uint64_t> out;
   for (long x = first; x <= last; ++x) out.insert(grid.index(K + x, K + 1, K + 1));
   return out;
}

VisibilityRequest rays(uint32_t w, uint32_t h) {
   VisibilityRequest request;
   request.ray_width = w;
   request.ray_height = h;
   return request;
}

TEST(VisibleSet, WallVoxelIsSeenAndVoxelsBehindItAreNot) {
   DenseGrid grid = corridor();
   cell(grid, 5, 1, 1) = kOccupied;
   const Region region = Region::key_box(grid, {K, K, K}, {K + 9, K + 2, K + 2});
   const VisibilityResult r = compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, rays(1, 1));
   ASSERT_EQ(r.views.size(), 1u);
   EXPECT_EQ(indices(r.views[0]), corridor_indices(grid, 0, 5));
   EXPECT_EQ(r.views[0].count(), 6u);
   EXPECT_EQ(r.views[0].class_counts[0], 5u);  // free
   EXPECT_EQ(r.views[0].class_counts[1], 1u);  // the wall
   EXPECT_EQ(r.views[0].voxels.back().voxel_class, VisibilityClass::kOccupied);
   EXPECT_EQ(r.views[0].voxels.back().log_odds, kOccupied);
   EXPECT_EQ(r.views[0].rays_cast, 1u);
}

TEST(VisibleSet, UnknownVoxelOccludesAndReportsThePrior) {
   DenseGrid grid = corridor();
   cell(grid, 3, 1, 1) = kUnknownLogOdds;
   const Region region = Region::key_box(grid, {K, K, K}, {K + 9, K + 2, K + 2});
   VisibilityRequest request = rays(1, 1);
   request.unknown_log_odds = 0.25f;
   const VisibilityResult r = compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, request);
   EXPECT_EQ(indices(r.views[0]), corridor_indices(grid, 0, 3));
   const VisibleVoxel &last = r.views[0].voxels.back();
   EXPECT_EQ(last.voxel_class, VisibilityClass::kUnknown);
   EXPECT_EQ(last.log_odds, 0.25f);
   EXPECT_EQ(r.views[0].class_counts[2], 1u);
}

TEST(VisibleSet, OccluderOutsideTheRegionStillOccludes) {
   DenseGrid grid = corridor();
   cell(grid, 2, 1, 1) = kOccupied;  // outside the region below
   const Region region = Region::key_box(grid, {K + 5, K, K}, {K + 9, K + 2, K + 2});
   VisibilityResult r = compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, rays(1, 1));
   EXPECT_EQ(r.views[0].count(), 0u);
   accumulate(r, [](float l) { return test::information_gain(l); });
   EXPECT_EQ(r.views[0].mean(), 0.0);  // D = 0 → u₂ = 0 (Eq. 13)

   cell(grid, 2, 1, 1) = kFree;
   r = compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, rays(1, 1));
   EXPECT_EQ(indices(r.views[0]), corridor_indices(grid, 5, 9));
}

TEST(VisibleSet, OutsideOccludersOption) {
   DenseGrid grid = corridor();
   cell(grid, 1, 1, 1) = kUnknownLogOdds;  // outside the region
   cell(grid, 3, 1, 1) = kOccupied;        // outside the region
   cell(grid, 8, 1, 1) = kUnknownLogOdds;  // inside: always occludes
   const Region region = Region::key_box(grid, {K + 5, K, K}, {K + 9, K + 2, K + 2});
   VisibilityRequest request = rays(1, 1);
   auto seen = [&](OutsideOccluders outside) {
      request.outside_occluders = outside;
      return indices(compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, request).views[0]);
   };
   EXPECT_TRUE(seen(OutsideOccluders::kNonFree).empty());
   EXPECT_TRUE(seen(OutsideOccluders::kOccupied).empty());
   EXPECT_EQ(seen(OutsideOccluders::kNone), corridor_indices(grid, 5, 8));
   cell(grid, 3, 1, 1) = kFree;
   EXPECT_TRUE(seen(OutsideOccluders::kNonFree).empty());
   EXPECT_EQ(seen(OutsideOccluders::kOccupied), corridor_indices(grid, 5, 8));
}

TEST(VisibleSet, VoxelSeenByManyRaysCountsOnce) {
   DenseGrid grid = corridor();
   cell(grid, 5, 1, 1) = kOccupied;
   const Region region = Region::key_box(grid, {K, K, K}, {K + 9, K + 2, K + 2});
   // 5 × 5 rays within ±2 mrad: all of them run down the corridor's voxels.
   const VisibilityResult r = compute_visible_sets(grid, region, pinhole(5, 1000.0), {corridor_camera()}, rays(5, 5));
   EXPECT_EQ(r.views[0].rays_cast, 25u);
   EXPECT_EQ(indices(r.views[0]), corridor_indices(grid, 0, 5));
   EXPECT_EQ(r.views[0].count(), 6u);
}

TEST(VisibleSet, ExplicitVoxelSetReportsOnlyItsMembers) {
   DenseGrid grid = corridor();
   cell(grid, 7, 1, 1) = kOccupied;
   const std::vector<VoxelKey> keys{{K + 1, K + 1, K + 1}, {K + 6, K + 1, K + 1}, {K + 8, K + 1, K + 1},
                                    {K + 1, K + 1, K + 1}, {K + 0, K + 0, K + 0}};
   const Region region = Region::voxels(grid, keys);
   EXPECT_EQ(region.size(), 4u);
   const VisibilityResult r = compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, rays(1, 1));
   EXPECT_EQ(indices(r.views[0]),
             (std::set<uint64_t>{grid.index(K + 1, K + 1, K + 1), grid.index(K + 6, K + 1, K + 1)}));
}

TEST(VisibleSet, MeanOfInformationGainIsU2) {
   DenseGrid grid = corridor();
   cell(grid, 1, 1, 1) = -0.4f;
   cell(grid, 4, 1, 1) = kUnknownLogOdds;
   const Region region = Region::key_box(grid, {K, K, K}, {K + 9, K + 2, K + 2});
   VisibilityResult r = compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, rays(1, 1));
   accumulate(r, [](float l, VisibilityClass) { return test::information_gain(l); });
   const double expected =
       (3 * test::information_gain(kFree) + test::information_gain(-0.4f) + test::information_gain(0.0f)) / 5.0;
   EXPECT_EQ(r.views[0].count(), 5u);
   EXPECT_NEAR(r.views[0].mean(), expected, 1e-15);
   EXPECT_NEAR(test::information_gain(0.0f), 0.0512, 5e-5);  // SPEC.md reference value I(0.5)
}

TEST(VisibleSet, RegionOutsideTheGridIsAnError) {
   const DenseGrid grid = corridor();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"outside the dense grid"},
                                  [&] { Region::box(grid, {0.0, 0.0, 0.0}, {1.5, 0.2, 0.2}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"outside the dense grid"},
                                  [&] { Region::voxels(grid, {VoxelKey{K + 10, K, K}}); }));
   const Region region = Region::box(grid, {0.0, 0.0, 0.0}, {0.95, 0.25, 0.25});
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"ray image"},
                                  [&] { compute_visible_sets(grid, region, pinhole(1, 1.0), {corridor_camera()}, rays(0, 4)); }));
}

// --- Exact traversal ---------------------------------------------------------------------------

std::vector<std::array<int, 3>> octomap_keys(const octomap::OcTree &tree, const RaySegment &s) {
   octomap::KeyRay ray;
   std::vector<std::array<int, 3>> out;
   const octomap::point3d o(s.origin[0], s.origin[1], s.origin[2]), e(s.end[0], s.end[1], s.end[2]);
   if (!tree.computeRayKeys(o, e, ray)) return out;
   for (const auto &k : ray) out.push_back({k[0], k[1], k[2]});
   const octomap::OcTreeKey ke = tree.coordToKey(e);
   out.push_back({ke[0], ke[1], ke[2]});
   return out;
}

std::vector<std::array<int, 3>> our_keys(const RaySegment &s, double resolution) {
   std::vector<std::array<int, 3>> out;
   for_each_ray_key(s, resolution, [&](const std::array<int, 3> &k) {
      out.push_back(k);
      return true;
   });
   return out;
}

TEST(KeyRayTraversal, VisitsExactlyTheKeysOfComputeRayKeys) {
   std::mt19937 rng(7);
   for (double resolution : {0.25, 0.1, 0.0025}) {
      octomap::OcTree tree(resolution);
      std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
      for (int i = 0; i < 3000; ++i) {
         RaySegment s;
         for (int a = 0; a < 3; ++a) {
            s.origin[a] = coord(rng);
            s.end[a] = coord(rng);
         }
         // Every third segment lies on voxel faces or runs along an axis.
         if (i % 3 == 1)
            for (int a = 0; a < 3; ++a) {
               s.origin[a] = static_cast<float>(std::round(s.origin[a] / resolution) * resolution);
               s.end[a] = static_cast<float>(std::round(s.end[a] / resolution) * resolution);
            }
         if (i % 3 == 2) s.end[i % 2] = s.origin[i % 2];
         ASSERT_EQ(our_keys(s, resolution), octomap_keys(tree, s)) << "segment " << i << " at resolution " << resolution;
      }
   }
}

TEST(KeyRayTraversal, SkipToMatchesStepping) {
   std::mt19937 rng(11);
   std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
   std::uniform_real_distribution<double> fraction(0.0, 0.9);
   for (int i = 0; i < 2000; ++i) {
      RaySegment s;
      for (int a = 0; a < 3; ++a) {
         s.origin[a] = coord(rng);
         s.end[a] = coord(rng) * 2.0f;
      }
      KeyRayTraversal stepped(s, 0.05), skipped(s, 0.05);
      if (stepped.single()) continue;
      const double t = fraction(rng) * stepped.length();
      while (stepped.exit_t() < t) stepped.advance();
      skipped.skip_to(t);
      ASSERT_EQ(stepped.key(), skipped.key()) << "segment " << i;
      ASSERT_NEAR(stepped.exit_t(), skipped.exit_t(), 1e-12);
   }
}

TEST(VisibleSet, RayAlongAVoxelFaceTakesTheUpperVoxel) {
   // 0.25 m voxels (exact in binary); the camera looks straight down with its optical centre on the face
   // x = 0.5 between keys x 1 and x 2. OctoMap puts a point on a face in the upper voxel (floor).
   DenseGrid grid(0.25, {0.0, 0.0, 0.0}, {0.9, 0.9, 0.9});  // 4 × 4 × 4
   for (long y = 0; y < 4; ++y)
      for (long z = 0; z < 4; ++z) {
         cell(grid, 1, y, z) = kOccupied;
         cell(grid, 2, y, z) = kFree;
      }
   gaze_pose_t down;
   down.position = {0.5, 0.625, 3.0};
   down.orientation = {1.0, 0.0, 0.0, 0.0};  // 180° about x: optical z → world −z
   const Region region = Region::key_box(grid, {K, K, K}, {K + 3, K + 3, K + 3});
   const gaze_intrinsics_t in = pinhole(1, 1.0, 4.0);
   const VisibilityResult r = compute_visible_sets(grid, region, in, {down}, rays(1, 1));
   std::set<uint64_t> column;
   for (long z = 0; z < 4; ++z) column.insert(grid.index(K + 2, K + 2, K + z));
   EXPECT_EQ(indices(r.views[0]), column);

   octomap::OcTree tree(0.25);
   test::copy_grid_to_tree(grid, tree);
   const VisibilityResult naive = naive_visible_sets(tree, grid, region, in, {down}, rays(1, 1));
   EXPECT_EQ(indices(naive.views[0]), column);
}

// --- Fast against naive -------------------------------------------------------------------------

void expect_same_sets(const VisibilityResult &fast, const VisibilityResult &naive) {
   ASSERT_EQ(fast.views.size(), naive.views.size());
   for (size_t v = 0; v < fast.views.size(); ++v) {
      const auto &a = fast.views[v].voxels;
      const auto &b = naive.views[v].voxels;
      ASSERT_EQ(a.size(), b.size()) << "view " << v;
      for (size_t i = 0; i < a.size(); ++i) {
         ASSERT_EQ(a[i].index, b[i].index) << "view " << v << " voxel " << i;
         ASSERT_EQ(a[i].log_odds, b[i].log_odds) << "view " << v << " voxel " << i;
         ASSERT_EQ(a[i].voxel_class, b[i].voxel_class) << "view " << v << " voxel " << i;
      }
      EXPECT_EQ(fast.views[v].class_counts, naive.views[v].class_counts);
   }
}

class RandomMap : public ::testing::Test {
protected:
   void SetUp() override {
      // 0.05 m voxels over [-0.3, 0.3)³: 12³ voxels, mostly free so rays run far.
      grid_ = DenseGrid(0.05, {-0.3, -0.3, -0.3}, {0.29, 0.29, 0.29});
      std::mt19937 rng(3);
      std::uniform_real_distribution<float> u(0.0f, 1.0f);
      for (size_t i = 0; i < grid_.voxel_count(); ++i) {
         const float x = u(rng);
         grid_.at(i) = x < 0.04f ? kUnknownLogOdds : (x < 0.08f ? 0.2f + 3.0f * u(rng) : -1.9f + 1.85f * u(rng));
      }
      tree_ = std::make_unique<octomap::OcTree>(0.05);
      test::copy_grid_to_tree(grid_, *tree_);
      for (int i = 0; i < 10; ++i) {
         const double a = 0.7 * i, e = 0.3 + 0.1 * i;
         const double d = 0.5 + 0.05 * i;
         views_.push_back(test::look_at({d * std::cos(a) * std::cos(e), d * std::sin(a) * std::cos(e), d * std::sin(e)},
                                        {0.01 * i, -0.02, 0.03}));
      }
      views_.push_back(test::look_at({0.1, 0.05, -0.12}, {-0.2, 0.1, 0.1}));  // inside the grid
      views_.push_back(test::look_at({0.0, 0.0, 0.0}, {0.3, 0.3, 0.0}));      // on a voxel corner
   }
   DenseGrid grid_;
   std::unique_ptr<octomap::OcTree> tree_;
   std::vector<gaze_pose_t> views_;
};

TEST_F(RandomMap, FastEqualsNaiveOverABox) {
   const Region region = Region::box(grid_, {-0.2, -0.15, -0.22}, {0.18, 0.2, 0.1});
   for (double max_range : {3.0, 0.6}) {  // 0.6 m: many rays end inside the region
      const gaze_intrinsics_t in{64, 48, 50.0, 50.0, 31.5, 23.5, 0.1, max_range};
      VisibilityRequest request = rays(40, 30);
      request.outside_occluders = max_range > 1.0 ? OutsideOccluders::kNonFree : OutsideOccluders::kOccupied;
      const VisibilityResult fast = compute_visible_sets(grid_, region, in, views_, request);
      const VisibilityResult naive = naive_visible_sets(*tree_, grid_, region, in, views_, request);
      expect_same_sets(fast, naive);
      size_t total = 0;
      for (const auto &view : fast.views) total += view.count();
      EXPECT_GT(total, 1000u) << "the test should see a fair part of the map";
   }
}

TEST_F(RandomMap, FastEqualsNaiveOverAnExplicitSet) {
   std::mt19937 rng(5);
   std::vector<VoxelKey> keys;
   const auto &lo = grid_.min_key();
   for (int i = 0; i < 600; ++i)
      keys.push_back({static_cast<uint16_t>(lo[0] + static_cast<int>(rng() % 12)), static_cast<uint16_t>(lo[1] + static_cast<int>(rng() % 12)),
                      static_cast<uint16_t>(lo[2] + static_cast<int>(rng() % 12))});
   const Region region = Region::voxels(grid_, keys);
   const gaze_intrinsics_t in{64, 48, 50.0, 50.0, 31.5, 23.5, 0.1, 2.0};
   VisibilityRequest request = rays(32, 24);
   for (OutsideOccluders outside : {OutsideOccluders::kNonFree, OutsideOccluders::kNone}) {
      request.outside_occluders = outside;
      const VisibilityResult fast = compute_visible_sets(grid_, region, in, views_, request);
      const VisibilityResult naive = naive_visible_sets(*tree_, grid_, region, in, views_, request);
      expect_same_sets(fast, naive);
   }
}

TEST_F(RandomMap, SumsDoNotDependOnTheThreadCount) {
   const Region region = Region::box(grid_, {-0.3, -0.3, -0.3}, {0.29, 0.29, 0.29});
   const gaze_intrinsics_t in{64, 48, 50.0, 50.0, 31.5, 23.5, 0.1, 3.0};
   VisibilityResult a;
   {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      a = compute_visible_sets(grid_, region, in, views_, rays(40, 30));
   }
   VisibilityResult b = compute_visible_sets(grid_, region, in, views_, rays(40, 30));
   expect_same_sets(a, b);
   accumulate(a, [](float l) { return test::information_gain(l); });
   accumulate(b, [](float l) { return test::information_gain(l); });
   for (size_t v = 0; v < a.views.size(); ++v) {
      EXPECT_EQ(a.views[v].sum, b.views[v].sum);
      double direct = 0.0;
      for (const VisibleVoxel &voxel : a.views[v].voxels) direct += test::information_gain(voxel.log_odds);
      EXPECT_EQ(a.views[v].sum, direct) << "the cache must not change the value";
   }
}

// --- Projection variant ---------------------------------------------------------------------------

TEST(ProjectionVisibleSet, WallHidesWhatIsBehindIt) {
   DenseGrid grid = corridor();
   for (long x = 0; x < 10; ++x)
      for (long y = 0; y < 3; ++y)
         for (long z = 0; z < 3; ++z) cell(grid, x, y, z) = x == 5 ? kOccupied : kFree;
   const Region region = Region::key_box(grid, {K, K, K}, {K + 9, K + 2, K + 2});
   VisibilityRequest request = rays(31, 31);
   request.method = VisibilityMethod::kProjection;
   const gaze_intrinsics_t in = pinhole(31, 15.0);
   std::set<uint64_t> front;
   for (long x = 0; x <= 5; ++x)
      for (long y = 0; y < 3; ++y)
         for (long z = 0; z < 3; ++z) front.insert(grid.index(K + x, K + y, K + z));

   const VisibilityResult box = compute_visible_sets(grid, region, in, {corridor_camera()}, request);
   EXPECT_EQ(box.method, VisibilityMethod::kProjection);
   EXPECT_EQ(indices(box.views[0]), front);
   EXPECT_EQ(box.views[0].class_counts[1], 9u);

   request.footprint = ProjectionFootprint::kCentre;
   const VisibilityResult centre = compute_visible_sets(grid, region, in, {corridor_camera()}, request);
   const std::set<uint64_t> seen = indices(centre.views[0]);
   EXPECT_TRUE(std::includes(seen.begin(), seen.end(), front.begin(), front.end()));

   // The ray traversal agrees on this map at a fine ray image.
   const VisibilityResult traced = compute_visible_sets(grid, region, in, {corridor_camera()}, rays(31, 31));
   EXPECT_EQ(indices(traced.views[0]), front);
}

TEST(ProjectionVisibleSet, OutsideTheFrustumIsNotSeen) {
   DenseGrid grid = corridor();
   const Region region = Region::key_box(grid, {K, K, K}, {K + 9, K + 2, K + 2});
   VisibilityRequest request = rays(4, 4);
   request.method = VisibilityMethod::kProjection;
   const gaze_pose_t away = test::look_at({-0.5, 0.15, 0.15}, {-1.5, 0.15, 0.15});
   const VisibilityResult r = compute_visible_sets(grid, region, pinhole(4, 4.0), {away}, request);
   EXPECT_EQ(r.views[0].count(), 0u);
}

} // namespace
} // namespace gaze
