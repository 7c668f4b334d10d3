// One whole next-best-view step on the world model, as a pipeline runs it: integrate one 640×480
// view (map Λ and object cloud Γ: table removal, clustering, merge, normals, curvatures), rank the 34
// views of the paper's set by u₂ over the object box at 320×240 rays, and one safety query (Λ_c and κ
// of a 50-waypoint reach of the 15-DoF hand). Ours: gaze::World (dense mirror, oneTBB). Baseline, the
// naive pipeline on OctoMap alone: OcTree::insertPointCloud, then per view and ray computeRayKeys +
// search + a key set, then the key-set swept volume with search per key (no perception: the
// baseline is spared that part of the step).
//
// Scene: a mug (radius 4 cm, height 10 cm, handle) on a table, 2.5 mm voxels; the step's view is the
// second one, 0.5 m away, after a first view integrated untimed. Also prints memory: the heap the
// world model holds after both views (OcTree of record + dense mirror + Γ + integrator buffers)
// against the heap of insertPointCloud's OcTree of the same two views.
// Two BENCH lines: the step without perception (the work the naive pipeline does too, so the ratio
// is like for like) and the whole step with perception (same baseline: a conservative ratio).
// Ours runs GAZE_BENCH_REPS times (default 3), the baseline once (it takes 30 s to a minute);
// GAZE_BENCH_NO_BASELINE=1 skips it (the ratios are then meaningless).
#include "bench_timer.h"
#include "reach_trajectory.h"

#include "core/common/carmine.h"
#include "core/hand/naive_swept_volume.h"
#include "core/mapping/frame_to_cloud.h"
#include "core/views/view_set.h"
#include "core/visibility/naive_visible_set.h"
#include "core/world/world.h"
#include "tests/core/mapping/mapping_test_support.h"

#include <malloc.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#ifndef GAZE_BENCH_HAND_FILE
#error "GAZE_BENCH_HAND_FILE must name the hand description"
#endif

namespace {

constexpr double kResolution = 0.0025;

double now_ms() {
   return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
   std::sort(v.begin(), v.end());
   return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Bytes of heap in use (small blocks and mmapped ones).
double heap_bytes() {
   malloc_trim(0);
   const struct mallinfo2 m = mallinfo2();
   return static_cast<double>(m.uordblks + m.hblkhd);
}

octomap::Pointcloud to_octomap(const gaze::Scan &scan) {
   octomap::Pointcloud cloud;
   cloud.reserve(scan.points.size());
   for (const auto &p : scan.points) cloud.push_back(p[0], p[1], p[2]);
   return cloud;
}

struct StepTimes {
   double integrate = 0, rank = 0, safety = 0;
   double map = 0, perception = 0;  ///< the parts of integrate
   double total() const { return integrate + rank + safety; }
   /// The step without the perception part: what the naive pipeline does too.
   double map_rank_safety() const { return integrate - perception + rank + safety; }
};

struct StepResult {
   std::vector<double> u2;
   gaze_collision_estimate_t collision{};
   std::array<double, 3> box_min{}, box_max{};
};

size_t best_view(const std::vector<double> &u2) {
   return static_cast<size_t>(std::max_element(u2.begin(), u2.end()) - u2.begin());
}

} // namespace

int main() {
   const bool no_baseline = std::getenv("GAZE_BENCH_NO_BASELINE") != nullptr;
   const char *reps_env = std::getenv("GAZE_BENCH_REPS");
   const int reps = std::max(1, reps_env ? std::atoi(reps_env) : 3);

   const gaze::test::TabletopScene scene = gaze::test::TabletopScene::mug();
   const gaze_intrinsics_t carmine = gaze::carmine_intrinsics();
   const gaze::test::RenderedFrame first = gaze::test::render(scene, carmine, gaze::test::orbit_pose({0, 0, 0.05}, 0.5, 0.3, M_PI / 4));
   const gaze::test::RenderedFrame second = gaze::test::render(scene, carmine, gaze::test::orbit_pose({0, 0, 0.05}, 0.5, 2.4, M_PI / 4));
   gaze::WorldConfig config;
   config.hand = GAZE_BENCH_HAND_FILE;
   const gaze::ViewSet views = gaze::hemisphere_views();
   std::vector<gaze_pose_t> poses;
   for (const gaze_view_t &v : views.views()) poses.push_back(v.pose);
   const gaze::HandModel hand = gaze::HandModel::load(GAZE_BENCH_HAND_FILE);
   const gaze::bench::Trajectory reach = gaze::bench::approach(hand);

   gaze_visibility_query_t rank{};
   rank.views = views.views().data();
   rank.view_count = static_cast<uint32_t>(views.size());
   rank.ray_width = 320;
   rank.ray_height = 240;
   rank.intrinsics = carmine;
   rank.region = GAZE_REGION_OBJECT_BOX;
   rank.method = GAZE_VISIBILITY_RAY_CAST;
   rank.clamp_predicted_update = 1;
   gaze_swept_volume_query_t safety{};
   safety.trajectory = &reach.trajectory;
   safety.contacts = reach.contacts.data();
   safety.contact_count = static_cast<uint32_t>(reach.contacts.size());
   safety.contact_radius = -1;
   safety.p_free = -1;
   safety.p_unknown = -1;

   // Ours: a fresh world with the first view (untimed), then the timed step.
   std::vector<StepTimes> ours;
   StepResult ours_result;
   double world_heap = 0, world_tree = 0;
   uint64_t world_nodes = 0;
   for (int r = 0; r < reps; ++r) {
      const double heap_before = heap_bytes();
      auto world = std::make_unique<gaze::World>(config);
      world->integrate_depth(first.frame);
      StepTimes t;
      double t0 = now_ms();
      const gaze::IntegrationReport report = world->integrate_depth(second.frame);
      t.integrate = now_ms() - t0;
      t.map = report.map_ms;
      t.perception = report.perception_ms;
      std::vector<gaze_visibility_summary_t> summaries(views.size());
      t0 = now_ms();
      world->visible_set(rank, nullptr, summaries.data());
      t.rank = now_ms() - t0;
      t0 = now_ms();
      const gaze::SweptVolume swept = world->swept_volume(safety, nullptr);
      t.safety = now_ms() - t0;
      ours.push_back(t);
      ours_result.u2.clear();
      for (const auto &s : summaries) ours_result.u2.push_back(s.visible_count ? s.information_sum / s.visible_count : 0.0);
      ours_result.collision = swept.estimate();
      const gaze_world_info_t info = world->info();
      ours_result.box_min = {info.object_box_min.x, info.object_box_min.y, info.object_box_min.z};
      ours_result.box_max = {info.object_box_max.x, info.object_box_max.y, info.object_box_max.z};
      world_heap = heap_bytes() - heap_before;
      world_tree = static_cast<double>(world->tree().memoryUsage());
      world_nodes = world->tree().size();
   }
   std::vector<double> totals, integrate, ranking, safety_ms, mapping, perceiving, like_for_like;
   for (const StepTimes &t : ours) {
      like_for_like.push_back(t.map_rank_safety());
      mapping.push_back(t.map);
      perceiving.push_back(t.perception);
      totals.push_back(t.total());
      integrate.push_back(t.integrate);
      ranking.push_back(t.rank);
      safety_ms.push_back(t.safety);
   }
   std::printf("bench_nbv_step: 640x480 view of a mug from 0.5 m into a 2.5 mm world holding one view; rank %zu views "
               "at 320x240 rays by u2 over the object box; one safety query (%u waypoints, 15 DoF)\n",
               views.size(), reach.trajectory.waypoint_count);
   std::printf("  ours: step %.1f ms (median of %d) = integrate %.1f (map %.1f, perception %.1f) + rank %.1f + safety "
               "%.1f ms; best view %zu, |Lambda_c| %llu, p_collision literal %.6g, classified %.6g\n",
               median(totals), reps, median(integrate), median(mapping), median(perceiving), median(ranking),
               median(safety_ms), best_view(ours_result.u2),
               static_cast<unsigned long long>(ours_result.collision.swept_count), ours_result.collision.p_collision_literal,
               ours_result.collision.p_collision_classified);

   // Baseline: the same step on OctoMap alone.
   double baseline_ms = median(like_for_like);
   if (!no_baseline) {
      const double heap_before = heap_bytes();
      auto tree = std::make_unique<octomap::OcTree>(kResolution);
      const gaze::Scan first_scan = gaze::scan_from_depth_frame(first.frame);
      tree->insertPointCloud(to_octomap(first_scan), octomap::point3d(first_scan.origin[0], first_scan.origin[1], first_scan.origin[2]));
      const gaze::Scan scan = gaze::scan_from_depth_frame(second.frame);
      const octomap::Pointcloud cloud = to_octomap(scan);
      const gaze::DenseGrid box_grid(kResolution, config.workspace_min, config.workspace_max);  // bounds only
      std::array<double, 3> lo = ours_result.box_min, hi = ours_result.box_max;
      gaze::clip_box_to_grid(box_grid, lo, hi);  // as the world cuts its regions
      const gaze::Region region = gaze::Region::box(box_grid, lo, hi);
      gaze::VisibilityRequest request;
      request.ray_width = rank.ray_width;
      request.ray_height = rank.ray_height;
      gaze::SweptVolumeRequest sweep;
      sweep.contacts = reach.contacts.data();
      sweep.contact_count = reach.contacts.size();

      StepTimes t;
      double t0 = now_ms();
      tree->insertPointCloud(cloud, octomap::point3d(scan.origin[0], scan.origin[1], scan.origin[2]));
      t.integrate = now_ms() - t0;
      t0 = now_ms();
      gaze::VisibilityResult visible = gaze::naive_visible_sets(*tree, box_grid, region, carmine, poses, request);
      const gaze::SensorLogOdds sensor(config.sensor);
      gaze::accumulate(visible, [&](float l) { return gaze::information_gain(l, sensor, gaze::UpdateMode::clamped); });
      std::vector<double> u2;
      for (const gaze::ViewVisibility &v : visible.views) u2.push_back(v.count() ? v.sum / static_cast<double>(v.count()) : 0.0);
      t.rank = now_ms() - t0;
      t0 = now_ms();
      const gaze::SweptVolume swept = gaze::naive_swept_volume(hand, *tree, box_grid, reach.trajectory, sweep);
      t.safety = now_ms() - t0;
      const double tree_heap = heap_bytes() - heap_before;
      baseline_ms = t.total();

      double worst = 0;
      for (size_t i = 0; i < u2.size(); ++i)
         worst = std::max(worst, std::fabs(u2[i] - ours_result.u2[i]) / std::max(std::fabs(u2[i]), 1e-12));
      std::printf("  naive: step %.1f ms = insertPointCloud %.1f + rank %.1f + safety %.1f ms; best view %zu (ours %zu), "
                  "largest per-view u2 difference %.2e relative (the maps differ where insertPointCloud and our "
                  "integration differ, docs/world.md), |Lambda_c| %llu\n",
                  baseline_ms, t.integrate, t.rank, t.safety, best_view(u2), best_view(ours_result.u2), worst,
                  static_cast<unsigned long long>(swept.collision.swept_count));
      std::printf("  memory after both views: world model %.1f MB on the heap (its OcTree %.1f MB, %llu nodes); "
                  "insertPointCloud's OcTree %.1f MB on the heap (memoryUsage %.1f MB): %.2fx\n",
                  world_heap / 1e6, world_tree / 1e6, static_cast<unsigned long long>(world_nodes), tree_heap / 1e6,
                  tree->memoryUsage() / 1e6, world_heap / tree_heap);
   }
   std::printf("  ours without perception (the naive pipeline's work): %.1f ms; with it: %.1f ms\n", median(like_for_like),
               median(totals));
   gaze::bench::print_bench("nbv_step_map_rank34_safety", median(like_for_like), baseline_ms);
   gaze::bench::print_bench("nbv_step_with_perception", median(totals), baseline_ms);
   return 0;
}
