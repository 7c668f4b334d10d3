// Integrating one 640×480 depth frame of a mug on a table, seen from 0.5 m, into a 2.5 mm map:
// ours (frame → scan, then DenseIntegrator: dense mirror and OcTree of record) against
// OcTree::insertPointCloud(cloud, origin) with its defaults (maxrange −1, lazy_eval false,
// discretize false), each into an empty map, in the same process on the same frame.
// Also prints how the classified voxel sets of the two maps differ, and their memory.
// GAZE_BENCH_REPS (default 3) sets the repetitions of each side; the figures are medians.
#include "bench_timer.h"

#include "core/mapping/dense_integrator.h"
#include "core/mapping/frame_to_cloud.h"
#include "tests/core/mapping/mapping_test_support.h"

#include <tbb/info.h>

#include <malloc.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace {

constexpr double kResolution = 0.0025;

double median(std::vector<double> v) {
   std::sort(v.begin(), v.end());
   return v[v.size() / 2];
}

double cpu_now_ms() {
   timespec t;
   clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
   return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

/// CPU time of the whole process (all threads) during the last time_ms call: on a shared machine the
/// wall time includes waiting for the cores, the CPU time does not.
double last_cpu_ms = 0;

template <class Body>
double time_ms(Body &&body) {
   const double cpu = cpu_now_ms();
   const auto start = std::chrono::steady_clock::now();
   body();
   const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
   last_cpu_ms = cpu_now_ms() - cpu;
   return wall;
}

octomap::Pointcloud to_octomap(const gaze::Scan &scan) {
   octomap::Pointcloud cloud;
   cloud.reserve(scan.points.size());
   for (const auto &p : scan.points) cloud.push_back(p[0], p[1], p[2]);
   return cloud;
}

void print_runs(const char *what, const std::vector<double> &runs, const std::vector<double> &cpu = {}) {
   std::printf("  %s: median %.1f ms, runs", what, median(runs));
   for (double t : runs) std::printf(" %.1f", t);
   if (!cpu.empty()) std::printf(" (CPU time, all threads: median %.1f ms)", median(cpu));
   std::printf("\n");
}

void print_difference(const char *when, const octomap::OcTree &ours, const octomap::OcTree &reference) {
   const auto d = gaze::test::compare_classes(ours, reference);
   std::printf("  %s: %llu of %llu classified voxels differ (%.4f %%)\n"
               "    free %llu (ours) vs %llu (insertPointCloud): sets differ by %.4f %% (%llu only ours, %llu only theirs)\n"
               "    occupied %llu vs %llu: sets differ by %.4f %%; identical log-odds in %.4f %% of voxels known to both\n",
               when, static_cast<unsigned long long>(d.differing), static_cast<unsigned long long>(d.classified),
               d.percent(), static_cast<unsigned long long>(d.free_a), static_cast<unsigned long long>(d.free_b),
               d.free_percent(), static_cast<unsigned long long>(d.free_only_a),
               static_cast<unsigned long long>(d.free_only_b), static_cast<unsigned long long>(d.occupied_a),
               static_cast<unsigned long long>(d.occupied_b), d.occupied_percent(),
               100.0 * d.equal_values / std::max<uint64_t>(1, d.classified - d.differing));
}

/// Freeing a tree leaves its hundreds of thousands of small blocks in glibc's fastbins; the next large
/// allocation then consolidates them all, which cost up to a second inside whichever side ran next.
/// Settle that debt outside the timed regions, for both sides.
void settle_allocator() { malloc_trim(0); }

/// The map a world model would own: the dense box over the workspace and the OcTree of record.
struct Map {
   gaze::DenseGrid grid{kResolution, {-0.25, -0.25, -0.05}, {0.25, 0.25, 0.30}};
   octomap::OcTree tree{kResolution};
   void clear() {
      std::fill(grid.data(), grid.data() + grid.voxel_count(), gaze::kUnknownLogOdds);
      tree.clear();
      settle_allocator();
   }
};

} // namespace

int main() {
   const char *reps_env = std::getenv("GAZE_BENCH_REPS");
   const int reps = std::max(1, reps_env ? std::atoi(reps_env) : 3);
   const gaze::test::TabletopScene scene = gaze::test::TabletopScene::mug();
   const gaze_intrinsics_t carmine = gaze::test::scaled_carmine(1.0);
   std::vector<gaze::test::RenderedFrame> frames;
   for (int v = 0; v < 3; ++v)
      frames.push_back(gaze::test::render(scene, carmine, gaze::test::orbit_pose({0, 0, 0.05}, 0.5, 0.3 + v * 2.1, M_PI / 4)));
   const gaze::Scan first = gaze::scan_from_depth_frame(frames[0].frame);
   const octomap::Pointcloud first_cloud = to_octomap(first);
   const octomap::point3d first_origin(first.origin[0], first.origin[1], first.origin[2]);
   std::printf("bench_integrate: 640x480 frame of a mug on a table from 0.5 m, %zu valid points, %llu invalid; "
               "%.1f mm voxels; dense box [-0.25, 0.25]^2 x [-0.05, 0.30] m; %d threads\n",
               first.points.size(), static_cast<unsigned long long>(first.dropped), kResolution * 1e3,
               tbb::info::default_concurrency());

   // Ours: frame → scan → dense grid + OcTree, each run into an empty map. The integrator lives as long
   // as the map (its mark buffer is allocated by the first call, which is not timed).
   Map map;
   gaze::DenseIntegrator integrator(map.grid, map.tree, gaze::MappingSensorModel{});
   integrator.integrate(first);
   gaze::IntegrationStats stats;
   std::vector<double> ours_ms, ours_cpu, convert_ms;
   for (int r = 0; r < reps; ++r) {
      map.clear();
      ours_ms.push_back(time_ms([&] { stats = integrator.integrate(gaze::scan_from_depth_frame(frames[0].frame)); }));
      ours_cpu.push_back(last_cpu_ms);
      convert_ms.push_back(time_ms([&] { (void)gaze::scan_from_depth_frame(frames[0].frame); }));
   }
   std::printf("  ours: %llu rays, %llu free + %llu occupied voxels, mark volume %llu voxels, near field %s\n",
               static_cast<unsigned long long>(stats.rays), static_cast<unsigned long long>(stats.free_voxels),
               static_cast<unsigned long long>(stats.occupied_voxels),
               static_cast<unsigned long long>(stats.scan_volume_voxels), stats.near_field ? "on" : "off");
   print_runs("ours (frame -> scan -> grid + tree)", ours_ms, ours_cpu);
   print_runs("  of which frame -> scan", convert_ms);

   // For the record: the same without the near field (every ray traced from the origin).
   {
      Map plain;
      gaze::DenseIntegratorOptions options;
      options.near_field = false;
      gaze::DenseIntegrator tracing(plain.grid, plain.tree, gaze::MappingSensorModel{}, options);
      tracing.integrate(first);
      std::vector<double> runs, cpu;
      for (int r = 0; r < reps; ++r) {
         plain.clear();
         runs.push_back(time_ms([&] { tracing.integrate(gaze::scan_from_depth_frame(frames[0].frame)); }));
         cpu.push_back(last_cpu_ms);
      }
      print_runs("ours without the near field", runs, cpu);
   }

   // Baseline: insertPointCloud with default settings into an empty tree.
   std::vector<double> baseline_ms, baseline_cpu;
   octomap::OcTree reference(kResolution);
   for (int r = 0; r < reps; ++r) {
      reference.clear();
      settle_allocator();
      baseline_ms.push_back(time_ms([&] { reference.insertPointCloud(first_cloud, first_origin); }));
      baseline_cpu.push_back(last_cpu_ms);
   }
   print_runs("insertPointCloud", baseline_ms, baseline_cpu);
   std::printf("  CPU-time ratio (load-independent): %.1f\n", median(baseline_cpu) / median(ours_cpu));

   std::printf("  memory: dense grid %.1f MB (%zu voxels); our OcTree %.1f MB (%zu nodes); insertPointCloud's "
               "OcTree %.1f MB (%zu nodes)\n",
               map.grid.voxel_count() * sizeof(float) / 1e6, map.grid.voxel_count(), map.tree.memoryUsage() / 1e6,
               map.tree.size(), reference.memoryUsage() / 1e6, reference.size());
   const auto mismatch = gaze::test::compare_grid_tree(map.grid, map.tree);
   std::printf("  dense grid vs our OcTree: %llu mismatches in %llu voxels (%llu known)\n",
               static_cast<unsigned long long>(mismatch.mismatches), static_cast<unsigned long long>(mismatch.voxels),
               static_cast<unsigned long long>(mismatch.known));
   print_difference("after 1 view", map.tree, reference);

   // Two more views into both maps (no longer empty).
   settle_allocator();
   std::vector<double> later_ms, later_cpu, later_baseline_ms;
   for (int v = 1; v < 3; ++v) {
      later_ms.push_back(time_ms([&] { integrator.integrate(gaze::scan_from_depth_frame(frames[v].frame)); }));
      later_cpu.push_back(last_cpu_ms);
      const gaze::Scan scan = gaze::scan_from_depth_frame(frames[v].frame);
      const octomap::Pointcloud cloud = to_octomap(scan);
      const octomap::point3d origin(scan.origin[0], scan.origin[1], scan.origin[2]);
      settle_allocator();
      later_baseline_ms.push_back(time_ms([&] { reference.insertPointCloud(cloud, origin); }));
   }
   std::printf("  views 2 and 3 into the non-empty maps: ours %.1f, %.1f ms (CPU %.1f, %.1f ms); insertPointCloud %.1f, "
               "%.1f ms\n",
               later_ms[0], later_ms[1], later_cpu[0], later_cpu[1], later_baseline_ms[0], later_baseline_ms[1]);
   const auto mismatch3 = gaze::test::compare_grid_tree(map.grid, map.tree);
   std::printf("  dense grid vs our OcTree after 3 views: %llu mismatches; our OcTree %.1f MB, insertPointCloud's %.1f MB\n",
               static_cast<unsigned long long>(mismatch3.mismatches), map.tree.memoryUsage() / 1e6,
               reference.memoryUsage() / 1e6);
   print_difference("after 3 views", map.tree, reference);

   gaze::bench::print_bench("integrate_frame_640x480_2p5mm", median(ours_ms), median(baseline_ms));
   return mismatch.mismatches == 0 && mismatch3.mismatches == 0 ? 0 : 1;
}
