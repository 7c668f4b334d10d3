// Ranking 34 views by u₂ (SPEC.md Eqs. 13–14) over the object box of a mug on a table: the visibility
// engine (dense grid, exact 3D DDA, oneTBB on 2 threads) against the naive reference (per ray-pixel
// OcTree::computeRayKeys + search + a key hash set, one thread). Also the projection variant.
//
// Scene: a mug (radius 4 cm, height 10 cm, with a handle) on a table, 2.5 mm voxels, two 640 × 480
// Carmine views from 0.5 m integrated with OctoMap's insertPointCloud; the dense grid is filled from
// the tree by search(), so both hold identical values. Views: two hemispheres (0.45 m and 0.65 m),
// 17 views each, looking at the object. u₂ uses a local I(s) (Eqs. 7–12, OctoMap defaults, clamped).
//
// The baseline runs 3 times at 320 × 240 and once at 640 × 480 (GAZE_BENCH_QUICK=1: once each);
// ours 9 times (5 for the one-thread and projection figures); medians are reported.
// GAZE_BENCH_NO_BASELINE=1 skips the baseline (for profiling; the ratios are then meaningless).
#include "bench_timer.h"

#include "core/common/carmine.h"
#include "core/visibility/naive_visible_set.h"
#include "core/visibility/ray_camera.h"
#include "core/visibility/region.h"
#include "core/visibility/visible_set.h"
#include "tests/core/visibility/visibility_test_support.h"

#include <octomap/OcTree.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using Vec = std::array<double, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
   double t0 = kInf, t1 = -kInf;
   bool empty() const { return !(t0 <= t1); }
};

Interval intersect(Interval a, Interval b) { return {std::max(a.t0, b.t0), std::min(a.t1, b.t1)}; }

Interval slab(double o, double d, double lo, double hi) {
   if (d == 0.0) return (o >= lo && o <= hi) ? Interval{-kInf, kInf} : Interval{};
   double a = (lo - o) / d, b = (hi - o) / d;
   if (a > b) std::swap(a, b);
   return {a, b};
}

Interval box_interval(const Vec &o, const Vec &d, const Vec &lo, const Vec &hi) {
   return intersect(intersect(slab(o[0], d[0], lo[0], hi[0]), slab(o[1], d[1], lo[1], hi[1])), slab(o[2], d[2], lo[2], hi[2]));
}

/// @brief The part of the ray inside a vertical cylinder about (0, 0) of `radius` between z0 and z1.
Interval cylinder_interval(const Vec &o, const Vec &d, double radius, double z0, double z1) {
   const double a = d[0] * d[0] + d[1] * d[1], b = 2 * (o[0] * d[0] + o[1] * d[1]), c = o[0] * o[0] + o[1] * o[1] - radius * radius;
   Interval side;
   if (a < 1e-18) side = c <= 0 ? Interval{-kInf, kInf} : Interval{};
   else {
      const double disc = b * b - 4 * a * c;
      if (disc < 0) return {};
      const double s = std::sqrt(disc);
      side = {(-b - s) / (2 * a), (-b + s) / (2 * a)};
   }
   return intersect(side, slab(o[2], d[2], z0, z1));
}

/// @brief First t ≥ 0 in A \ B, or +∞.
double first_hit(Interval a, Interval b) {
   if (a.empty()) return kInf;
   double t = std::max(a.t0, 0.0);
   if (!b.empty() && t >= b.t0 && t < b.t1) t = b.t1;
   return t <= a.t1 ? t : kInf;
}

/// @brief The scene: mug body (open cup), handle (a rectangular loop) and table top at z = 0.
double cast(const Vec &o, const Vec &d) {
   const double body = first_hit(cylinder_interval(o, d, 0.04, 0.0, 0.10), cylinder_interval(o, d, 0.036, 0.006, 0.11));
   const double handle = first_hit(box_interval(o, d, {0.038, -0.006, 0.02}, {0.066, 0.006, 0.08}),
                                   box_interval(o, d, {0.044, -0.007, 0.028}, {0.060, 0.007, 0.072}));
   const double table = first_hit(box_interval(o, d, {-0.5, -0.5, -0.02}, {0.5, 0.5, 0.0}), Interval{});
   return std::min({body, handle, table});
}

/// @brief Integrates one simulated 640 × 480 depth frame into the tree.
void capture(octomap::OcTree &tree, const gaze_pose_t &pose, const gaze_intrinsics_t &in) {
   const gaze::RayCamera camera(in, pose, in.width, in.height);
   const auto &r = camera.rotation();
   octomap::Pointcloud cloud;
   for (uint32_t row = 0; row < in.height; ++row)
      for (uint32_t col = 0; col < in.width; ++col) {
         const double dx = (col - in.cx) / in.fx, dy = (row - in.cy) / in.fy;
         Vec d{r[0] * dx + r[1] * dy + r[2], r[3] * dx + r[4] * dy + r[5], r[6] * dx + r[7] * dy + r[8]};
         const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
         for (double &c : d) c /= n;
         const double t = cast(camera.position(), d);
         const double depth = t / n;  // along the optical axis
         if (!(depth >= in.min_range && depth <= in.max_range)) continue;
         const Vec &p = camera.position();
         cloud.push_back(static_cast<float>(p[0] + t * d[0]), static_cast<float>(p[1] + t * d[1]),
                         static_cast<float>(p[2] + t * d[2]));
      }
   const Vec &p = camera.position();
   tree.insertPointCloud(cloud, octomap::point3d(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])),
                         -1.0, false, true);
}

/// @brief Two hemispheres of 17 views each, looking at `target`.
std::vector<gaze_pose_t> view_set(const Vec &target) {
   std::vector<gaze_pose_t> views;
   const double golden = M_PI * (3.0 - std::sqrt(5.0));
   const double z_lo = std::sin(15.0 * M_PI / 180), z_hi = std::sin(75.0 * M_PI / 180);
   for (double radius : {0.45, 0.65})
      for (int i = 0; i < 17; ++i) {
         const double z = z_lo + (i + 0.5) / 17.0 * (z_hi - z_lo);
         const double a = i * golden + (radius > 0.5 ? golden / 2 : 0.0);
         const double h = std::sqrt(1 - z * z);
         views.push_back(gaze::test::look_at(
             {target[0] + radius * h * std::cos(a), target[1] + radius * h * std::sin(a), target[2] + radius * z}, target));
      }
   return views;
}

struct Ranking {
   std::vector<double> u2;
   size_t best = 0;
};

Ranking rank(const gaze::VisibilityResult &result) {
   Ranking r;
   for (const auto &view : result.views) r.u2.push_back(view.mean());
   for (size_t v = 1; v < r.u2.size(); ++v)
      if (r.u2[v] > r.u2[r.best]) r.best = v;  // ties to the lower index
   return r;
}

double max_absolute_difference(const Ranking &a, const Ranking &b) {
   double worst = 0.0;
   for (size_t v = 0; v < a.u2.size(); ++v) worst = std::max(worst, std::fabs(a.u2[v] - b.u2[v]));
   return worst;
}

double max_relative_difference(const Ranking &a, const Ranking &b) {
   double worst = 0.0;
   for (size_t v = 0; v < a.u2.size(); ++v) {
      const double scale = std::max(std::fabs(b.u2[v]), 1e-12);
      worst = std::max(worst, std::fabs(a.u2[v] - b.u2[v]) / scale);
   }
   return worst;
}

/// @brief Mean over views of |A ∩ B| / |A ∪ B| of the visible sets.
double mean_jaccard(const gaze::VisibilityResult &a, const gaze::VisibilityResult &b) {
   double total = 0.0;
   for (size_t v = 0; v < a.views.size(); ++v) {
      const auto &x = a.views[v].voxels;
      const auto &y = b.views[v].voxels;
      size_t i = 0, j = 0, common = 0;
      while (i < x.size() && j < y.size()) {
         if (x[i].index == y[j].index) ++common, ++i, ++j;
         else if (x[i].index < y[j].index) ++i;
         else ++j;
      }
      const size_t uni = x.size() + y.size() - common;
      total += uni == 0 ? 1.0 : static_cast<double>(common) / static_cast<double>(uni);
   }
   return total / static_cast<double>(a.views.size());
}

double information_gain(float l) { return gaze::test::information_gain(l); }

} // namespace

int main() {
   const bool quick = std::getenv("GAZE_BENCH_QUICK") != nullptr;
   const int baseline_reps_320 = quick ? 1 : 3;  // the naive baseline takes tens of seconds per ranking
   const double resolution = 0.0025;
   const gaze_intrinsics_t carmine = gaze::carmine_intrinsics();

   // The map: two views at 0.5 m.
   auto t0 = std::chrono::steady_clock::now();
   octomap::OcTree tree(resolution);
   const Vec target{0.013, 0.0, 0.05};
   for (const auto &eye : {Vec{0.5 * std::cos(0.8), 0.0, 0.5 * std::sin(0.8)},
                           Vec{0.5 * std::cos(0.6) * std::cos(1.9), 0.5 * std::cos(0.6) * std::sin(1.9), 0.5 * std::sin(0.6)}})
      capture(tree, gaze::test::look_at(eye, target), carmine);
   gaze::DenseGrid grid(resolution, {-0.2, -0.2, -0.03}, {0.2, 0.2, 0.25});
   {
      const auto &lo = grid.min_key();
      const auto &n = grid.size();
      for (int z = 0; z < n[2]; ++z)
         for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
               const octomap::OcTreeKey key(static_cast<octomap::key_type>(lo[0] + x), static_cast<octomap::key_type>(lo[1] + y),
                                            static_cast<octomap::key_type>(lo[2] + z));
               const octomap::OcTreeNode *node = tree.search(key);
               if (node) grid.at(grid.index(key[0], key[1], key[2])) = node->getLogOdds();
            }
   }
   // Λ_object: the mug's bounding box padded by 1 cm.
   const gaze::Region region = gaze::Region::box(grid, {-0.05, -0.05, -0.01}, {0.076, 0.05, 0.11});
   const std::vector<gaze_pose_t> views = view_set(target);
   const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
   std::printf("scene: %zu tree nodes, grid %d x %d x %d, region %u voxels, %zu views, setup %.1f s\n", tree.size(),
               grid.size()[0], grid.size()[1], grid.size()[2], region.size(), views.size(), setup_s);

   tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);

   auto ours_rank = [&](gaze::VisibilityRequest request) {
      gaze::VisibilityResult result = gaze::compute_visible_sets(grid, region, carmine, views, request);
      gaze::accumulate(result, information_gain);
      return result;
   };
   auto naive_rank = [&](const gaze::VisibilityRequest &request) {
      gaze::VisibilityResult result = gaze::naive_visible_sets(tree, grid, region, carmine, views, request);
      for (auto &view : result.views) {
         view.sum = 0.0;
         for (const auto &voxel : view.voxels) view.sum += information_gain(voxel.log_odds);
      }
      return result;
   };

   int status = 0;
   for (const auto &size : {std::array<uint32_t, 2>{320, 240}, std::array<uint32_t, 2>{640, 480}}) {
      gaze::VisibilityRequest request;
      request.ray_width = size[0];
      request.ray_height = size[1];
      const std::string tag = std::to_string(size[0]) + "x" + std::to_string(size[1]);

      gaze::VisibilityResult ours, naive;
      // Process CPU time per ranking next to wall time: on a shared machine the wall time of the
      // 2-thread run says little about scaling, the CPU time says whether threads add overhead.
      std::clock_t cpu0 = std::clock();
      const double ours_ms = gaze::bench::median_ms(9, 1, [&] { ours = ours_rank(request); });
      const double ours_cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / 9;
      double ours_1t_ms, ours_1t_cpu_ms;
      {
         tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
         cpu0 = std::clock();
         ours_1t_ms = gaze::bench::median_ms(5, 1, [&] { ours = ours_rank(request); });
         ours_1t_cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / 5;
      }
      const int naive_reps = size[0] == 320 ? baseline_reps_320 : 1;
      cpu0 = std::clock();
      const double naive_ms = std::getenv("GAZE_BENCH_NO_BASELINE")
                                  ? 1.0
                                  : gaze::bench::median_ms(naive_reps, 1, [&] { naive = naive_rank(request); });
      const double naive_cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / naive_reps;
      if (naive.views.empty()) naive = ours;
      const Ranking a = rank(ours), b = rank(naive);
      size_t identical = 0, d_min = SIZE_MAX, d_max = 0, blind = 0;
      for (size_t v = 0; v < views.size(); ++v) {
         bool same = ours.views[v].voxels.size() == naive.views[v].voxels.size();
         for (size_t i = 0; same && i < ours.views[v].voxels.size(); ++i)
            same = ours.views[v].voxels[i].index == naive.views[v].voxels[i].index;
         identical += same ? 1 : 0;
         d_min = std::min<size_t>(d_min, ours.views[v].count());
         d_max = std::max<size_t>(d_max, ours.views[v].count());
         blind += ours.views[v].count() == 0 ? 1 : 0;
      }
      const double rel = max_relative_difference(a, b);
      std::printf("%s: best view ours %zu (u2 %.6f) naive %zu (u2 %.6f); max relative u2 difference %.3g; "
                  "identical visible sets in %zu of %zu views; D %zu to %zu (D = 0 in %zu views); CPU per ranking: ours %.1f ms with 2 threads, %.1f ms with 1 (wall %.1f ms), "
                  "naive %.0f ms\n",
                  tag.c_str(), a.best, a.u2[a.best], b.best, b.u2[b.best], rel, identical, views.size(), d_min, d_max,
                  blind, ours_cpu_ms, ours_1t_cpu_ms, ours_1t_ms, naive_cpu_ms);
      if (a.best != b.best || rel > 1e-4) {
         std::fprintf(stderr, "bench_visibility: %s disagrees with the naive reference\n", tag.c_str());
         status = 1;
      }
      gaze::bench::print_bench(("visibility_rank34_u2_" + tag).c_str(), ours_ms, naive_ms);
      gaze::bench::print_bench(("visibility_rank34_u2_" + tag + "_1thread").c_str(), ours_1t_ms, naive_ms);

      // With unobserved space outside the box see-through (OutsideOccluders::kOccupied), for comparison.
      {
         gaze::VisibilityRequest occupied_only = request;
         occupied_only.outside_occluders = gaze::OutsideOccluders::kOccupied;
         const gaze::VisibilityResult r = ours_rank(occupied_only);
         const Ranking o = rank(r);
         size_t blind_o = 0;
         for (const auto &view : r.views) blind_o += view.count() == 0 ? 1 : 0;
         std::printf("%s outside_occluders=occupied: best view %zu (u2 %.6f), D = 0 in %zu views\n", tag.c_str(), o.best,
                     o.u2[o.best], blind_o);
      }

      // The projection (z-buffer) variant at the same ray image, against the same baseline.
      for (auto footprint : {gaze::ProjectionFootprint::kVoxelBox, gaze::ProjectionFootprint::kCentre}) {
         gaze::VisibilityRequest projection = request;
         projection.method = gaze::VisibilityMethod::kProjection;
         projection.footprint = footprint;
         gaze::VisibilityResult projected;
         const double projection_ms = gaze::bench::median_ms(5, 1, [&] { projected = ours_rank(projection); });
         const Ranking p = rank(projected);
         const char *name = footprint == gaze::ProjectionFootprint::kVoxelBox ? "box" : "centre";
         std::printf("%s projection (%s footprint): best view %zu (u2 %.6f), reference best %zu; max |u2 difference| to "
                     "the reference %.4f; mean Jaccard of visible sets %.3f\n",
                     tag.c_str(), name, p.best, p.u2[p.best], b.best, max_absolute_difference(p, b), mean_jaccard(projected, naive));
         gaze::bench::print_bench(("visibility_rank34_u2_projection_" + std::string(name) + "_" + tag).c_str(), projection_ms,
                                  naive_ms);
      }
   }
   return status;
}
