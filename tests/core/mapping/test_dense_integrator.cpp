#include "core/mapping/dense_integrator.h"
#include "core/mapping/frame_to_cloud.h"

#include "tests/core/mapping/mapping_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace gaze {
namespace {

using test::compare_classes;
using test::compare_grid_tree;

constexpr double kResolution = 0.01;  // coarse, so that the OctoMap reference stays fast

/// Three 160 × 120 views of the mug at 0.5 m, 45° elevation, 120° apart.
std::vector<Scan> three_views() {
   const test::TabletopScene scene = test::TabletopScene::mug();
   const gaze_intrinsics_t k = test::scaled_carmine(0.25);
   std::vector<Scan> scans;
   for (int v = 0; v < 3; ++v) {
      const auto rendered = test::render(scene, k, test::orbit_pose({0, 0, 0.05}, 0.5, v * 2 * M_PI / 3 + 0.3, M_PI / 4));
      scans.push_back(scan_from_depth_frame(rendered.frame));
   }
   return scans;
}

/// A dense box smaller than the frusta, so rays leave it (the cameras are outside it too).
DenseGrid workspace_grid(double resolution = kResolution) {
   return DenseGrid(resolution, {-0.2, -0.2, -0.05}, {0.2, 0.2, 0.25});
}

octomap::Pointcloud to_octomap(const Scan &scan) {
   octomap::Pointcloud cloud;
   for (const auto &p : scan.points) cloud.push_back(p[0], p[1], p[2]);
   return cloud;
}

TEST(DenseIntegrator, GridEqualsTreeVoxelForVoxelAfterThreeViews) {
   DenseGrid grid = workspace_grid();
   octomap::OcTree tree(kResolution);
   DenseIntegrator integrator(grid, tree, MappingSensorModel{});
   for (const Scan &scan : three_views()) {
      const IntegrationStats stats = integrator.integrate(scan);
      EXPECT_EQ(stats.rays, scan.points.size());
      EXPECT_TRUE(stats.near_field);
      EXPECT_GT(stats.free_voxels, 0u);
      EXPECT_GT(stats.occupied_voxels, 0u);
      EXPECT_EQ(stats.voxels_outside_volume, 0u);
      const auto m = compare_grid_tree(grid, tree);
      EXPECT_EQ(m.mismatches, 0u) << "of " << m.voxels << " voxels, " << m.known << " known";
      EXPECT_GT(m.known, 1000u);
   }
   // The tree also holds what the rays saw outside the dense box.
   uint64_t outside = 0;
   test::for_each_voxel(tree, [&](const octomap::OcTreeKey &k, const octomap::OcTreeNode *) {
      if (!grid.contains(k[0], k[1], k[2])) ++outside;
   });
   EXPECT_GT(outside, 1000u);
}

TEST(DenseIntegrator, SlowPathOutsideTheVolumeGivesTheSameMap) {
   // A cap of one voxel marks in the dense box only; a cap of 300 000 voxels in the box that also holds
   // the cameras (at 1 cm the rays span about a million); the rest goes through sorted keys.
   for (uint64_t cap : {uint64_t{1}, uint64_t{300000}}) {
      DenseGrid grid_fast = workspace_grid(), grid_slow = workspace_grid();
      octomap::OcTree tree_fast(kResolution), tree_slow(kResolution);
      DenseIntegrator fast(grid_fast, tree_fast, MappingSensorModel{});
      DenseIntegratorOptions options;
      options.max_scan_volume_voxels = cap;
      DenseIntegrator slow(grid_slow, tree_slow, MappingSensorModel{}, options);
      for (const Scan &scan : three_views()) {
         const IntegrationStats a = fast.integrate(scan), b = slow.integrate(scan);
         EXPECT_EQ(a.free_voxels, b.free_voxels);
         EXPECT_EQ(a.occupied_voxels, b.occupied_voxels);
         EXPECT_EQ(a.voxels_outside_volume, 0u);
         EXPECT_GT(b.voxels_outside_volume, 0u);
         EXPECT_LT(b.scan_volume_voxels, a.scan_volume_voxels);
         if (cap > 1) {
            EXPECT_GT(b.scan_volume_voxels, grid_slow.voxel_count());
         }
      }
      EXPECT_EQ(compare_grid_tree(grid_slow, tree_slow).mismatches, 0u);
      const auto d = compare_classes(tree_fast, tree_slow);
      EXPECT_EQ(d.differing, 0u);
      EXPECT_EQ(d.equal_values, d.free_a + d.occupied_a);  // every value identical, not only the classes
      for (size_t i = 0; i < grid_fast.voxel_count(); ++i) {
         const float a = grid_fast.at(i), b = grid_slow.at(i);
         ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << "voxel " << i;
      }
   }
}

TEST(DenseIntegrator, ClassesWithinTwoTenthsPercentOfInsertPointCloud) {
   DenseGrid grid = workspace_grid();
   octomap::OcTree ours(kResolution), reference(kResolution);
   DenseIntegrator integrator(grid, ours, MappingSensorModel{});
   for (const Scan &scan : three_views()) {
      integrator.integrate(scan);
      reference.insertPointCloud(to_octomap(scan), octomap::point3d(scan.origin[0], scan.origin[1], scan.origin[2]), -1.0,
                                 false, false);
   }
   const auto d = compare_classes(ours, reference);
   std::printf("[ mapping ] vs insertPointCloud after 3 views at %.3f m: %llu of %llu classified voxels differ "
               "(%.4f %%); free sets differ by %.4f %% (only in ours %llu, only in OctoMap's %llu), occupied sets by "
               "%.4f %%; equal log-odds %llu\n",
               kResolution, static_cast<unsigned long long>(d.differing), static_cast<unsigned long long>(d.classified),
               d.percent(), d.free_percent(), static_cast<unsigned long long>(d.free_only_a),
               static_cast<unsigned long long>(d.free_only_b), d.occupied_percent(),
               static_cast<unsigned long long>(d.equal_values));
   RecordProperty("differing_voxels", std::to_string(d.differing));
   RecordProperty("classified_voxels", std::to_string(d.classified));
   EXPECT_GT(d.classified, 10000u);
   EXPECT_LT(d.percent(), 0.2);
   EXPECT_LT(d.free_percent(), 0.2);
   EXPECT_LT(d.occupied_percent(), 0.2);
}

TEST(DenseIntegrator, FineResolutionAlsoAgreesWithInsertPointCloud) {
   // One 40 × 30 view at 2.5 mm: the resolution of the map of record, small enough for OctoMap.
   const double resolution = 0.0025;
   const auto rendered = test::render(test::TabletopScene::mug(), test::scaled_carmine(0.0625),
                                      test::orbit_pose({0, 0, 0.05}, 0.5, 0.7, M_PI / 4));
   const Scan scan = scan_from_depth_frame(rendered.frame);
   DenseGrid grid(resolution, {-0.1, -0.1, -0.02}, {0.1, 0.1, 0.15});  // around the mug
   octomap::OcTree ours(resolution), reference(resolution);
   DenseIntegrator(grid, ours, MappingSensorModel{}).integrate(scan);
   reference.insertPointCloud(to_octomap(scan), octomap::point3d(scan.origin[0], scan.origin[1], scan.origin[2]));
   EXPECT_EQ(compare_grid_tree(grid, ours).mismatches, 0u);
   const auto d = compare_classes(ours, reference);
   std::printf("[ mapping ] vs insertPointCloud, one 40x30 view at 2.5 mm: %llu of %llu differ (%.4f %%); free only in "
               "ours %llu, only in OctoMap's %llu\n",
               static_cast<unsigned long long>(d.differing), static_cast<unsigned long long>(d.classified), d.percent(),
               static_cast<unsigned long long>(d.free_only_a), static_cast<unsigned long long>(d.free_only_b));
   EXPECT_LT(d.percent(), 0.2);
}

TEST(DenseIntegrator, MaxRangeMarksFreeUpToTheRangeAndNoHit) {
   MappingSensorModel model;
   model.max_range = 0.3;
   DenseGrid grid(kResolution, {-0.1, -0.1, -0.1}, {1.0, 0.1, 0.1});
   octomap::OcTree ours(kResolution), reference(kResolution);
   DenseIntegrator integrator(grid, ours, model);
   Scan scan;
   scan.origin = {0.005f, 0.005f, 0.005f};
   scan.points = {{0.805f, 0.0351f, 0.0149f}, {0.205f, 0.005f, 0.005f}};  // 0.8 m (truncated) and 0.2 m
   const IntegrationStats stats = integrator.integrate(scan);
   EXPECT_EQ(stats.rays, 2u);
   EXPECT_EQ(stats.truncated_rays, 1u);
   EXPECT_EQ(stats.occupied_voxels, 1u);  // only the short ray's end
   octomap::Pointcloud cloud = to_octomap(scan);
   reference.insertPointCloud(cloud, octomap::point3d(scan.origin[0], scan.origin[1], scan.origin[2]), model.max_range);
   const auto d = compare_classes(ours, reference);
   EXPECT_EQ(d.differing, 0u);
   EXPECT_EQ(d.occupied_a, 1u);
   // Free up to 0.3 m along the long ray, nothing beyond.
   auto along = [&](double metres) {  // the voxel of the point `metres` along the long ray
      const double d[3] = {0.8, 0.0301, 0.0099}, length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      return grid.at(grid.index(grid.key_of(0.005 + d[0] / length * metres), grid.key_of(0.005 + d[1] / length * metres),
                                grid.key_of(0.005 + d[2] / length * metres)));
   };
   EXPECT_TRUE(DenseGrid::known(along(0.25)));
   EXPECT_LT(along(0.25), 0.0f);
   EXPECT_FALSE(DenseGrid::known(along(0.32)));
   EXPECT_FALSE(DenseGrid::known(along(0.6)));
   EXPECT_FALSE(DenseGrid::known(grid.at(grid.index(grid.key_of(0.805), grid.key_of(0.0351), grid.key_of(0.0149)))));
   EXPECT_EQ(test::voxel_class(ours, ours.coordToKey(0.205, 0.005, 0.005)), 2);
   EXPECT_EQ(compare_grid_tree(grid, ours).mismatches, 0u);
}

TEST(DenseIntegrator, RepeatedViewsClampLikeOctoMap) {
   // Six identical scans: log-odds saturate at the clamps (five misses reach −2, five hits 3.51).
   DenseGrid grid = workspace_grid();
   octomap::OcTree ours(kResolution), reference(kResolution);
   DenseIntegrator integrator(grid, ours, MappingSensorModel{});
   const Scan scan = three_views().front();
   for (int i = 0; i < 6; ++i) {
      integrator.integrate(scan);
      reference.insertPointCloud(to_octomap(scan), octomap::point3d(scan.origin[0], scan.origin[1], scan.origin[2]));
   }
   EXPECT_EQ(compare_grid_tree(grid, ours).mismatches, 0u);
   const auto d = compare_classes(ours, reference);
   EXPECT_LT(d.percent(), 0.2);
   const float lo = ours.getClampingThresMinLog(), hi = ours.getClampingThresMaxLog();
   uint64_t at_lo = 0, at_hi = 0;
   for (size_t i = 0; i < grid.voxel_count(); ++i) {
      const float v = grid.at(i);
      if (!DenseGrid::known(v)) continue;
      EXPECT_GE(v, lo);
      EXPECT_LE(v, hi);
      at_lo += v == lo;
      at_hi += v == hi;
   }
   EXPECT_GT(at_lo, 1000u);
   EXPECT_GT(at_hi, 10u);
}

/// Integrates `scans` into a fresh map with and without the near field and expects identical maps.
void expect_near_field_changes_nothing(const std::vector<Scan> &scans, const MappingSensorModel &model,
                                       double resolution) {
   DenseGrid with_grid = workspace_grid(resolution), without_grid = workspace_grid(resolution);
   octomap::OcTree with_tree(resolution), without_tree(resolution);
   DenseIntegratorOptions off;
   off.near_field = false;
   DenseIntegrator with(with_grid, with_tree, model), without(without_grid, without_tree, model, off);
   for (const Scan &scan : scans) {
      const IntegrationStats a = with.integrate(scan), b = without.integrate(scan);
      EXPECT_TRUE(a.near_field);
      EXPECT_FALSE(b.near_field);
      EXPECT_EQ(a.free_voxels, b.free_voxels);
      EXPECT_EQ(a.occupied_voxels, b.occupied_voxels);
   }
   const auto d = compare_classes(with_tree, without_tree);
   EXPECT_EQ(d.differing, 0u) << "of " << d.classified;
   EXPECT_EQ(d.equal_values, d.free_a + d.occupied_a);
   EXPECT_EQ(compare_grid_tree(with_grid, with_tree).mismatches, 0u);
}

TEST(DenseIntegrator, NearFieldGivesTheVoxelsTracingGives) {
   expect_near_field_changes_nothing(three_views(), MappingSensorModel{}, kResolution);
   // Finer voxels: the near field spans many more of them, and pixel footprints are small.
   expect_near_field_changes_nothing(three_views(), MappingSensorModel{}, 0.004);
   // Truncated rays bound the near field by their truncated ends.
   MappingSensorModel short_range;
   short_range.max_range = 0.55;
   expect_near_field_changes_nothing(three_views(), short_range, kResolution);
}

TEST(DenseIntegrator, WritesOverAPrunedTree) {
   // Prune the tree between scans (as writeBinary does): the writer must expand and update pruned nodes.
   DenseGrid grid = workspace_grid();
   octomap::OcTree ours(kResolution), reference(kResolution);
   DenseIntegrator integrator(grid, ours, MappingSensorModel{});
   for (const Scan &scan : three_views()) {
      integrator.integrate(scan);
      ours.prune();
      reference.insertPointCloud(to_octomap(scan), octomap::point3d(scan.origin[0], scan.origin[1], scan.origin[2]));
   }
   EXPECT_EQ(compare_grid_tree(grid, ours).mismatches, 0u);
   EXPECT_LT(compare_classes(ours, reference).percent(), 0.2);
}

TEST(DenseGrid, KeysAgreeWithOctoMapOnVoxelBoundaries) {
   for (double resolution : {0.0025, 0.01, 0.003}) {
      const DenseGrid grid(resolution, {-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1});
      const octomap::OcTree tree(resolution);
      for (int i = -2000; i <= 2000; ++i)
         for (double nudge : {0.0, 1e-12, -1e-12}) {
            const double x = i * resolution + nudge;
            ASSERT_EQ(grid.key_of(x), static_cast<long>(tree.coordToKey(x))) << "x = " << x;
         }
   }
}

TEST(DenseIntegrator, EmptyScanIsValidAndChangesNothing) {
   DenseGrid grid = workspace_grid();
   octomap::OcTree tree(kResolution);
   DenseIntegrator integrator(grid, tree, MappingSensorModel{});
   Scan scan;
   scan.origin = {0.1f, 0.2f, 0.3f};
   const IntegrationStats stats = integrator.integrate(scan);
   EXPECT_EQ(stats.rays, 0u);
   EXPECT_EQ(stats.free_voxels + stats.occupied_voxels, 0u);
   EXPECT_EQ(tree.size(), 0u);
   EXPECT_EQ(compare_grid_tree(grid, tree).known, 0u);
}

TEST(DenseIntegrator, NonFinitePointsAreDroppedAndCounted) {
   const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
   const float positions[] = {0.1f, 0.0f, 0.0f, nan, 0.0f, 0.0f, 0.0f, inf, 0.0f, 0.0f, 0.1f, -inf, 0.0f, 0.1f, 0.05f};
   gaze_cloud_t cloud{};
   cloud.count = 5;
   cloud.stride = 3 * sizeof(float);
   cloud.positions = positions;
   cloud.sensor_origin = {0.0, 0.0, 0.2};
   const Scan scan = scan_from_cloud(cloud);
   EXPECT_EQ(scan.points.size(), 2u);
   EXPECT_EQ(scan.dropped, 3u);

   DenseGrid grid = workspace_grid();
   octomap::OcTree tree(kResolution);
   DenseIntegrator integrator(grid, tree, MappingSensorModel{});
   IntegrationStats stats = integrator.integrate(scan);
   EXPECT_EQ(stats.rays, 2u);
   EXPECT_EQ(stats.dropped, 3u);

   // A hand-made scan with a non-finite point, and one far outside the map's key range.
   Scan raw;
   raw.origin = {0.0f, 0.0f, 0.2f};
   raw.points = {{0.1f, 0.0f, 0.0f}, {nan, 0.0f, 0.0f}, {1e30f, 0.0f, 0.0f}};
   stats = integrator.integrate(raw);
   EXPECT_EQ(stats.rays, 1u);
   EXPECT_EQ(stats.dropped, 2u);
   EXPECT_EQ(compare_grid_tree(grid, tree).mismatches, 0u);
}

TEST(DenseIntegrator, NonFiniteOriginIsRejected) {
   const float positions[] = {0.1f, 0.0f, 0.0f};
   gaze_cloud_t cloud{};
   cloud.count = 1;
   cloud.stride = 3 * sizeof(float);
   cloud.positions = positions;
   cloud.sensor_origin = {0.0, std::nan(""), 0.2};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"cloud.sensor_origin", "not finite"},
                                  [&] { scan_from_cloud(cloud); }));
   cloud.sensor_origin = {0.0, 0.0, 0.2};
   cloud.stride = 4;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"cloud.stride"}, [&] { scan_from_cloud(cloud); }));
   cloud.stride = 12;
   cloud.positions = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"cloud.positions"}, [&] { scan_from_cloud(cloud); }));

   DenseGrid grid = workspace_grid();
   octomap::OcTree tree(kResolution);
   DenseIntegrator integrator(grid, tree, MappingSensorModel{});
   Scan scan;
   scan.points = {{0.1f, 0.0f, 0.0f}};
   scan.origin = {std::numeric_limits<float>::infinity(), 0.0f, 0.0f};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"scan.origin", "not finite"},
                                  [&] { integrator.integrate(scan); }));
   scan.origin = {1e9f, 0.0f, 0.0f};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"scan.origin", "outside"},
                                  [&] { integrator.integrate(scan); }));
   EXPECT_EQ(tree.size(), 0u);
}

TEST(DenseIntegrator, RejectsBadModelAndMismatchedMap) {
   DenseGrid grid = workspace_grid();
   octomap::OcTree tree(kResolution), coarse(0.02);
   MappingSensorModel model;
   model.prob_hit = 0.4;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"sensor model", "prob_hit"},
                                  [&] { DenseIntegrator(grid, tree, model); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"grid", "resolution"},
                                  [&] { DenseIntegrator(grid, coarse, MappingSensorModel{}); }));
}

TEST(FrameToCloud, InvalidPixelsAreDroppedAndCounted) {
   gaze_intrinsics_t k{4, 2, 100.0, 100.0, 1.5, 0.5, 0.35, 1.4};
   const float nan = std::numeric_limits<float>::quiet_NaN();
   // Row stride of 6 floats: the two padding floats per row must never be read as pixels.
   const float depth[] = {0.5f, 0.0f, nan, 0.2f, -7.0f, -7.0f,  // 0.2 < min_range
                          1.5f, 1.4f, 0.35f, 0.8f, -7.0f, -7.0f}; // 1.5 > max_range
   gaze_depth_frame_t frame{};
   frame.intrinsics = k;
   frame.camera_pose = {{0.1, 0.2, 0.3}, {0, 0, 0, 1}};
   frame.depth = depth;
   frame.row_stride = 6 * sizeof(float);
   const Scan scan = scan_from_depth_frame(frame);
   EXPECT_EQ(scan.points.size(), 4u);
   EXPECT_EQ(scan.dropped, 4u);
   EXPECT_FLOAT_EQ(scan.origin[0], 0.1f);
   // Pixel (0, 0) at depth 0.5: x = (0 − 1.5) / 100 · 0.5, y = (0 − 0.5) / 100 · 0.5, identity rotation.
   EXPECT_NEAR(scan.points[0][0], 0.1 - 0.0075, 1e-6);
   EXPECT_NEAR(scan.points[0][1], 0.2 - 0.0025, 1e-6);
   EXPECT_NEAR(scan.points[0][2], 0.3 + 0.5, 1e-6);

   frame.row_stride = 3 * sizeof(float);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"frame.row_stride"}, [&] { scan_from_depth_frame(frame); }));
   frame.row_stride = 6 * sizeof(float);
   frame.depth = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"frame.depth"}, [&] { scan_from_depth_frame(frame); }));
   frame.depth = depth;
   frame.camera_pose.orientation = {0, 0, 0, 2};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"frame.camera_pose"}, [&] { scan_from_depth_frame(frame); }));
}

TEST(FrameToCloud, RenderedPointsLieOnTheScene) {
   const auto rendered = test::render(test::TabletopScene::mug(), test::scaled_carmine(0.125),
                                      test::orbit_pose({0, 0, 0.05}, 0.5, 1.0, M_PI / 4));
   const Scan scan = scan_from_depth_frame(rendered.frame);
   ASSERT_GT(scan.points.size(), 1000u);
   uint64_t on_table = 0, on_mug = 0;
   for (const auto &p : scan.points) {
      if (std::fabs(p[2]) < 1e-4) ++on_table;
      else if (std::hypot(p[0], p[1]) < 0.0401 || p[0] > 0.0379) ++on_mug;
   }
   EXPECT_EQ(on_table + on_mug, scan.points.size());
   EXPECT_GT(on_mug, 100u);
}

} // namespace
} // namespace gaze
