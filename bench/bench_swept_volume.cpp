// Λ_c and κ (SPEC.md Alg. 4, Eqs. 15–16) of one reach-to-grasp trajectory of the DLR-HIT II-like hand
// (15 actuated DoF, data/hands/dlr_hit2_like.json): ours (row intervals + per-layer bitsets on the
// dense grid, oneTBB) against the naive key-set baseline (per sample and primitive: bounding-box keys
// by OcTree::coordToKeyChecked, contains() per voxel centre, octomap::KeySet, then OcTree::search per
// key; one thread).
//
// Scene: a mug (radius 4 cm, height 10 cm, 4 mm wall) on a table, 2.5 mm voxels. The map is
// synthetic but shaped like an observed one: mug wall and table top occupied, voxels in line of sight
// of two camera positions free, the rest (mug interior, its far side, below the table) unknown.
// The tree holds the values (setNodeValue) and the dense grid is read back from it, so both agree.
// Trajectory: 50 waypoints, the wrist 15 cm back along the approach (the finger direction, world +x)
// with the hand open, to a power grasp around the mug; contacts at the five fingertips.
//
// The runs interleave (baseline, ours on all threads, ours on one thread, repeated) so that a
// machine shared with other work loads each side alike: the baseline runs 5 times (GAZE_BENCH_QUICK=1:
// twice), ours 3 times as often; medians are reported. Besides wall time, the single-threaded runs
// report the thread's CPU time (CLOCK_THREAD_CPUTIME_ID), which does not count time spent
// descheduled: the most stable comparison on a busy machine. The BENCH line is wall time, ours on
// all threads. GAZE_BENCH_NO_BASELINE=1 skips the baseline (profiling; GAZE_BENCH_REPS sets ours' runs).
#include "bench_timer.h"
#include "reach_trajectory.h"

#include "core/hand/hand_model.h"
#include "core/hand/naive_swept_volume.h"
#include "core/hand/swept_volume.h"
#include "core/views/camera_frame.h"

#include <octomap/OcTree.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

#ifndef GAZE_BENCH_HAND_FILE
#error "GAZE_BENCH_HAND_FILE must name the hand description"
#endif

namespace {

constexpr double kMugRadius = 0.04, kMugHeight = 0.10, kWall = 0.004;

bool occupied(double x, double y, double z, double res) {
   const double r = std::sqrt(x * x + y * y);
   if (z < 0.0 && z >= -res) return true;                                         // table top
   if (z >= 0.0 && z <= kMugHeight && r <= kMugRadius && r >= kMugRadius - kWall) return true;  // wall
   return z >= 0.0 && z <= kWall && r <= kMugRadius;                               // bottom
}

/// Whether the segment from the camera `o` to p (stopping a voxel short) passes through the solid
/// mug cylinder or below the table.
bool occluded(const double o[3], double x, double y, double z, double res) {
   if (z < -res) return true;
   const double d[3] = {x - o[0], y - o[1], z - o[2]};
   const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
   const double t_end = 1.0 - 1.5 * res / length;
   double t0 = 0.0, t1 = t_end;
   // z slab [0, height]
   if (std::fabs(d[2]) < 1e-15) {
      if (o[2] < 0.0 || o[2] > kMugHeight) return false;
   } else {
      double a = (0.0 - o[2]) / d[2], b = (kMugHeight - o[2]) / d[2];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
   }
   if (t0 > t1) return false;
   const double qa = d[0] * d[0] + d[1] * d[1], qb = 2 * (o[0] * d[0] + o[1] * d[1]),
                qc = o[0] * o[0] + o[1] * o[1] - kMugRadius * kMugRadius;
   if (qa < 1e-18) return qc <= 0.0;
   const double disc = qb * qb - 4 * qa * qc;
   if (disc < 0.0) return false;
   const double s = std::sqrt(disc);
   return std::max(t0, (-qb - s) / (2 * qa)) <= std::min(t1, (-qb + s) / (2 * qa));
}

struct Scene {
   octomap::OcTree tree;
   gaze::DenseGrid grid;
   Scene(double res) : tree(res), grid(res, {-0.35, -0.20, -0.02}, {0.15, 0.20, 0.25}) {
      const double cameras[2][3] = {{-0.45, -0.30, 0.45}, {0.25, -0.50, 0.40}};
      const auto &k0 = grid.min_key();
      const auto &n = grid.size();
      for (int z = 0; z < n[2]; ++z)
         for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
               const long kx = k0[0] + x, ky = k0[1] + y, kz = k0[2] + z;
               const double cx = grid.centre_of(kx), cy = grid.centre_of(ky), cz = grid.centre_of(kz);
               float value;
               if (occupied(cx, cy, cz, res)) value = 3.5f;
               else if (!occluded(cameras[0], cx, cy, cz, res) || !occluded(cameras[1], cx, cy, cz, res)) value = -2.0f;
               else continue;
               tree.setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                                    static_cast<octomap::key_type>(kz)),
                                 value, true);
            }
      tree.updateInnerOccupancy();
      for (int z = 0; z < n[2]; ++z)
         for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
               const octomap::OcTreeKey key(static_cast<octomap::key_type>(k0[0] + x), static_cast<octomap::key_type>(k0[1] + y),
                                            static_cast<octomap::key_type>(k0[2] + z));
               if (const octomap::OcTreeNode *node = tree.search(key)) grid.at(grid.index(key[0], key[1], key[2])) = node->getLogOdds();
            }
   }
};

bool same_set(std::vector<gaze::VoxelKey> a, std::vector<gaze::VoxelKey> b) {
   const auto order = [](const gaze::VoxelKey &x, const gaze::VoxelKey &y) {
      return std::tie(x[2], x[1], x[0]) < std::tie(y[2], y[1], y[0]);
   };
   std::sort(a.begin(), a.end(), order);
   std::sort(b.begin(), b.end(), order);
   return a == b;
}

double relative(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-300}); }

double thread_cpu_ms() {
   timespec t{};
   clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
   return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/// Wall and thread-CPU milliseconds of one call.
template <class Body>
std::pair<double, double> time_once(Body &&body) {
   const auto w0 = std::chrono::steady_clock::now();
   const double c0 = thread_cpu_ms();
   body();
   const double c1 = thread_cpu_ms();
   return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count(), c1 - c0};
}

double median(std::vector<double> v) {
   std::sort(v.begin(), v.end());
   return v.empty() ? 0.0 : v[v.size() / 2];
}

} // namespace

int main() {
   const bool quick = std::getenv("GAZE_BENCH_QUICK") != nullptr;
   const bool no_baseline = std::getenv("GAZE_BENCH_NO_BASELINE") != nullptr;
   const double res = 0.0025;

   const auto t0 = std::chrono::steady_clock::now();
   const gaze::HandModel hand = gaze::HandModel::load(GAZE_BENCH_HAND_FILE);
   const Scene scene(res);
   const gaze::bench::Trajectory t = gaze::bench::approach(hand);
   gaze::SweptVolumeRequest request;
   request.contacts = t.contacts.data();
   request.contact_count = t.contacts.size();
   const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
   std::printf("scene: %zu tree leaves, grid %d x %d x %d at %.4f m, setup %.1f s\n", scene.tree.getNumLeafNodes(),
               scene.grid.size()[0], scene.grid.size()[1], scene.grid.size()[2], res, setup_s);

   gaze::SweptVolume ours, naive;
   const int baseline_reps = no_baseline ? 0 : (quick ? 2 : 5);
   const char *reps_env = std::getenv("GAZE_BENCH_REPS");
   const int ours_reps = reps_env ? std::max(1, std::atoi(reps_env)) : std::max(9, 3 * baseline_reps);
   std::vector<double> ours_wall, ours_1t_wall, ours_1t_cpu, naive_wall, naive_cpu;
   for (int r = 0; r < ours_reps; ++r) {
      if (r % 3 == 0 && r / 3 < baseline_reps) {
         const auto tn = time_once([&] { naive = gaze::naive_swept_volume(hand, scene.tree, scene.grid, t.trajectory, request); });
         naive_wall.push_back(tn.first);
         naive_cpu.push_back(tn.second);
      }
      ours_wall.push_back(time_once([&] { ours = gaze::swept_volume(hand, scene.grid, t.trajectory, request); }).first);
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      const auto t1 = time_once([&] { gaze::swept_volume(hand, scene.grid, t.trajectory, request); });
      ours_1t_wall.push_back(t1.first);
      ours_1t_cpu.push_back(t1.second);
   }
   const double ours_ms = median(ours_wall), ours_1t_ms = median(ours_1t_wall), ours_cpu_ms = median(ours_1t_cpu);
   const gaze_collision_estimate_t e = ours.estimate();
   std::printf("trajectory: %u waypoints -> %llu samples of %zu primitives; |Lambda_c| = %llu (unknown %llu, free %llu, "
               "occupied %llu; %llu outside the grid, %llu excluded near %zu contacts)\n",
               t.trajectory.waypoint_count, static_cast<unsigned long long>(ours.sample_count), hand.primitive_count(),
               static_cast<unsigned long long>(e.swept_count), static_cast<unsigned long long>(e.unknown_count),
               static_cast<unsigned long long>(e.free_count), static_cast<unsigned long long>(e.occupied_count),
               static_cast<unsigned long long>(ours.outside_grid_count), static_cast<unsigned long long>(ours.excluded_count),
               t.contacts.size());
   std::printf("kappa literal %.9g (p_collision %.9g), classified %.9g (p_collision %.9g)\n", e.kappa_literal,
               e.p_collision_literal, e.kappa_classified, e.p_collision_classified);
   std::printf("ours: %.3f ms wall on %d threads; one thread %.3f ms wall, %.3f ms CPU (medians of %d)\n", ours_ms,
               tbb::this_task_arena::max_concurrency(), ours_1t_ms, ours_cpu_ms, ours_reps);
   if (no_baseline) {
      gaze::bench::print_bench("swept_volume", ours_ms, ours_ms);
      return 0;
   }
   const double naive_ms = median(naive_wall), naive_cpu_ms = median(naive_cpu);
   const bool identical = same_set(ours.voxels, naive.voxels) && ours.excluded_count == naive.excluded_count;
   const double dk_literal = relative(ours.collision.kappa_literal, naive.collision.kappa_literal);
   const double dk_classified = relative(ours.collision.kappa_classified, naive.collision.kappa_classified);
   std::printf("naive: %.1f ms wall, %.1f ms CPU (medians of %d); identical voxel set: %s; kappa relative difference "
               "literal %.2e, classified %.2e\n",
               naive_ms, naive_cpu_ms, baseline_reps, identical ? "yes" : "NO", dk_literal, dk_classified);
   std::printf("ratios: %.1f wall (all threads), %.1f wall (one thread), %.1f CPU (one thread)\n", naive_ms / ours_ms,
               naive_ms / ours_1t_ms, naive_cpu_ms / ours_cpu_ms);
   gaze::bench::print_bench("swept_volume", ours_ms, naive_ms);
   return identical && dk_literal <= 1e-9 && dk_classified <= 1e-9 ? 0 : 1;
}
