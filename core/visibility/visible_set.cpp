#include "core/visibility/visible_set.h"

#include "core/common/error.h"
#include "core/visibility/key_ray_traversal.h"
#include "core/visibility/projection_visible_set.h"
#include "core/visibility/ray_camera.h"
#include "core/visibility/visibility_detail.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <string>

namespace gaze {
namespace detail {

std::vector<RayCamera> make_cameras(const gaze_intrinsics_t &intrinsics, const std::vector<gaze_pose_t> &views,
                                    const VisibilityRequest &request) {
   if (request.ray_width == 0 || request.ray_height == 0 || request.ray_width > 16384 || request.ray_height > 16384)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "visibility: ray image " + std::to_string(request.ray_width) + " x " +
                                            std::to_string(request.ray_height) + ", expected 1 to 16384 rays per side");
   if (std::isnan(request.occupancy_threshold_log_odds) || std::isnan(request.unknown_log_odds))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "visibility: occupancy threshold and unknown log-odds must not be NaN");
   std::vector<RayCamera> cameras;
   cameras.reserve(views.size());
   for (size_t v = 0; v < views.size(); ++v) {
      try {
         cameras.emplace_back(intrinsics, views[v], request.ray_width, request.ray_height);
      } catch (const Error &e) {
         fail(e.status(), "visibility: view " + std::to_string(v) + ": " + e.what());
      }
   }
   return cameras;
}

WorldBox key_box_world(const std::array<int, 3> &key_lo, const std::array<int, 3> &key_hi, double resolution) {
   WorldBox box;
   for (int a = 0; a < 3; ++a) {
      box.lo[a] = static_cast<double>(key_lo[a] - DenseGrid::kKeyOffset) * resolution;
      box.hi[a] = static_cast<double>(key_hi[a] + 1 - DenseGrid::kKeyOffset) * resolution;
   }
   return box;
}

bool clip_to_box(const std::array<double, 3> &o, const std::array<double, 3> &d, const WorldBox &box, double margin,
                 double &t0, double &t1) {
   t0 = -std::numeric_limits<double>::infinity();
   t1 = std::numeric_limits<double>::infinity();
   for (int a = 0; a < 3; ++a) {
      const double lo = box.lo[a] - margin, hi = box.hi[a] + margin;
      if (d[a] == 0.0) {
         if (o[a] < lo || o[a] > hi) return false;
         continue;
      }
      double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
   }
   return t0 <= t1;
}

PixelRect region_pixel_rect(const RayCamera &camera, const WorldBox &box) {
   PixelRect full{0, camera.width() - 1, 0, camera.height() - 1, true};
   double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
   for (int c = 0; c < 8; ++c) {
      const std::array<double, 3> corner{(c & 1) ? box.hi[0] : box.lo[0], (c & 2) ? box.hi[1] : box.lo[1],
                                         (c & 4) ? box.hi[2] : box.lo[2]};
      const std::array<double, 3> p = camera.to_camera(corner);
      if (!(p[2] > 1e-6)) return full;  // the box reaches behind the optical centre's plane: no culling
      const double u = camera.fx() * p[0] / p[2] + camera.cx(), v = camera.fy() * p[1] / p[2] + camera.cy();
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
   }
   // One pixel of margin: the projected hull of a convex box lies inside the corners' rectangle, and a
   // ray whose pixel centre is more than a pixel outside it cannot reach the box.
   const double w = camera.width(), h = camera.height();
   if (umax < -1.0 || vmax < -1.0 || umin > w || vmin > h) return PixelRect{0, 0, 0, 0, false};
   PixelRect rect;
   rect.col_lo = static_cast<uint32_t>(std::max(0.0, std::floor(umin) - 1.0));
   rect.col_hi = static_cast<uint32_t>(std::min(w - 1.0, std::ceil(umax) + 1.0));
   rect.row_lo = static_cast<uint32_t>(std::max(0.0, std::floor(vmin) - 1.0));
   rect.row_hi = static_cast<uint32_t>(std::min(h - 1.0, std::ceil(vmax) + 1.0));
   rect.any = rect.col_lo <= rect.col_hi && rect.row_lo <= rect.row_hi;
   return rect;
}

} // namespace detail

namespace {

using detail::WorldBox;

/// @brief One bit per region member per view, set by any thread.
class VisibleBits {
public:
   VisibleBits(size_t views, uint32_t members)
       : words_per_view_((static_cast<size_t>(members) + 63) / 64), bits_(new std::atomic<uint64_t>[views * words_per_view_]) {
      for (size_t i = 0; i < views * words_per_view_; ++i) bits_[i].store(0, std::memory_order_relaxed);
   }
   void set(size_t view, uint32_t id) noexcept {
      std::atomic<uint64_t> &word = bits_[view * words_per_view_ + (id >> 6)];
      const uint64_t bit = uint64_t{1} << (id & 63);
      if (!(word.load(std::memory_order_relaxed) & bit)) word.fetch_or(bit, std::memory_order_relaxed);
   }
   uint64_t word(size_t view, size_t w) const noexcept {
      return bits_[view * words_per_view_ + w].load(std::memory_order_relaxed);
   }
   size_t words_per_view() const noexcept { return words_per_view_; }

private:
   size_t words_per_view_;
   std::unique_ptr<std::atomic<uint64_t>[]> bits_;
};

/// @brief Whether a voxel lets rays through, one bit per voxel in 4 × 4 × 4 bricks (one 64-bit word
/// each, so a ray's next voxels are mostly in the word it just read), over the grid padded by one
/// brick of transparent voxels on every side. Built once per call: a few hundred kilobytes where the
/// grid's floats are megabytes, so the walk runs from L2 cache.
class TransparencyBricks {
public:
   static constexpr int kPad = 4;

   TransparencyBricks(const DenseGrid &grid, const Region &region, const VisibilityRequest &request) {
      for (int a = 0; a < 3; ++a) {
         origin_[a] = grid.min_key()[a] - kPad;
         extent_[a] = static_cast<unsigned>(grid.size()[a] + 2 * kPad);
         bricks_[a] = static_cast<int>((extent_[a] + 3) / 4);
      }
      words_.assign(static_cast<size_t>(bricks_[0]) * bricks_[1] * bricks_[2], ~uint64_t{0});
      const float threshold = request.occupancy_threshold_log_odds;
      const OutsideOccluders outside = request.outside_occluders;
      const float *values = grid.data();
      const auto &n = grid.size();
      const auto &key_lo = grid.min_key();
      // One task per layer of bricks: no two tasks write the same word. Grid voxel z sits at padded z + kPad.
      tbb::parallel_for(tbb::blocked_range<int>(0, bricks_[2]), [&](const tbb::blocked_range<int> &range) {
         for (int bz = range.begin(); bz != range.end(); ++bz)
            for (int lz = 4 * bz; lz < 4 * bz + 4; ++lz) {
               const int z = lz - kPad;
               if (z < 0 || z >= n[2]) continue;
               for (int y = 0; y < n[1]; ++y) {
                  const int ly = y + kPad;
                  const float *row = values + (static_cast<size_t>(z) * n[1] + y) * n[0];
                  uint64_t *line = words_.data() + (static_cast<size_t>(bz) * bricks_[1] + (ly >> 2)) * bricks_[0];
                  const int bit_yz = ((lz & 3) << 4) | ((ly & 3) << 2);
                  for (int x = 0; x < n[0]; ++x) {
                     const float v = row[x];
                     if (v < threshold) continue;  // free: the bit stays set
                     if (outside != OutsideOccluders::kNonFree &&
                         region.member(key_lo[0] + x, key_lo[1] + y, key_lo[2] + z) < 0 &&
                         (outside == OutsideOccluders::kNone || std::isnan(v)))
                        continue;  // an occluder the option lets through
                     const int lx = x + kPad;
                     line[lx >> 2] &= ~(uint64_t{1} << (bit_yz | (lx & 3)));
                  }
               }
            }
      });
   }

   /// @brief Whether key (kx, ky, kz) is see-through; keys beyond the padded grid are.
   bool clear(int kx, int ky, int kz) const noexcept {
      const unsigned lx = static_cast<unsigned>(kx - origin_[0]), ly = static_cast<unsigned>(ky - origin_[1]),
                     lz = static_cast<unsigned>(kz - origin_[2]);
      if (lx >= extent_[0] || ly >= extent_[1] || lz >= extent_[2]) return true;
      const uint64_t word = words_[(static_cast<size_t>(lz >> 2) * bricks_[1] + (ly >> 2)) * bricks_[0] + (lx >> 2)];
      return (word >> (((lz & 3) << 4) | ((ly & 3) << 2) | (lx & 3))) & 1;
   }

private:
   std::array<int, 3> origin_{};
   std::array<unsigned, 3> extent_{};
   std::array<int, 3> bricks_{};
   std::vector<uint64_t> words_;
};

/// @brief Everything one ray needs, shared by all rays of a call.
struct TraceContext {
   const Region &region;
   const TransparencyBricks &bricks;
   WorldBox grid_box, region_box;
   std::array<int, 3> region_lo, region_hi;  // inclusive keys
   double resolution;
};

/// @brief Traces one ray; returns whether it was traversed (false: culled, it cannot reach the region).
template <class Mark>
bool trace(const TraceContext &c, const RaySegment &segment, Mark &mark) {
   KeyRayTraversal walk(segment, c.resolution);
   if (!walk.valid()) return false;
   // The rule at one voxel: report it if it is in the region; go on only if it is see-through.
   auto see = [&](int kx, int ky, int kz) {
      const int64_t id = c.region.member(kx, ky, kz);
      if (id >= 0) mark(static_cast<uint32_t>(id));
      return c.bricks.clear(kx, ky, kz);
   };
   if (walk.single()) {
      see(walk.key_end()[0], walk.key_end()[1], walk.key_end()[2]);
      return true;
   }
   const double length = walk.length();
   double r0, r1;
   const double margin = 1e-3 * c.resolution;
   if (!detail::clip_to_box(walk.origin(), walk.direction(), c.region_box, margin, r0, r1) || r1 < 0.0 || r0 > length)
      return false;

   if (r1 + 4.0 * c.resolution >= length) {
      // The segment ends in or near the region: walk it exactly as computeRayKeys does, end checks included.
      for_each_ray_key(segment, c.resolution, [&](const std::array<int, 3> &k) { return see(k[0], k[1], k[2]); });
      return true;
   }

   // The end lies well beyond the region: the walk cannot reach the end voxel, nor exit past the
   // segment's length, before it leaves the region's box, so the end checks are dropped and the walk
   // stops when it is past the region on the axis it just crossed (keys are monotone along a ray).
   // Skip to where the ray comes within one voxel of the grid on the axis that gets there last: before
   // that point that axis is more than a voxel outside, so every skipped voxel is outside the grid
   // (transparent), and from there on the walk stays within the padded bricks until it is past the region.
   double t_skip = 0.0;
   const auto &o = walk.origin();
   const auto &d = walk.direction();
   for (int a = 0; a < 3; ++a) {
      const double lo = c.grid_box.lo[a] - c.resolution, hi = c.grid_box.hi[a] + c.resolution;
      if (o[a] < lo && d[a] > 0.0) t_skip = std::max(t_skip, (lo - o[a]) / d[a]);
      else if (o[a] > hi && d[a] < 0.0) t_skip = std::max(t_skip, (hi - o[a]) / d[a]);
   }
   if (t_skip > 0.0) walk.skip_to(t_skip);

   // The walk of KeyRayTraversal::advance(), in registers.
   int kx = walk.key()[0], ky = walk.key()[1], kz = walk.key()[2];
   const int sx = walk.step()[0], sy = walk.step()[1], sz = walk.step()[2];
   double tx = walk.t_max()[0], ty = walk.t_max()[1], tz = walk.t_max()[2];
   const double dx = walk.t_delta()[0], dy = walk.t_delta()[1], dz = walk.t_delta()[2];
   const int ex = sx > 0 ? c.region_hi[0] + 1 : c.region_lo[0] - 1;  // first key past the region
   const int ey = sy > 0 ? c.region_hi[1] + 1 : c.region_lo[1] - 1;
   const int ez = sz > 0 ? c.region_hi[2] + 1 : c.region_lo[2] - 1;
   // Already past the region (an origin within the clip margin beyond a face): nothing ahead. Otherwise
   // the keys move one at a time toward the past-the-region key, so equality tests suffice below.
   if ((sx != 0 && (kx - ex) * sx >= 0) || (sy != 0 && (ky - ey) * sy >= 0) || (sz != 0 && (kz - ez) * sz >= 0)) return true;
   for (;;) {
      if (!see(kx, ky, kz)) return true;
      if (tx < ty) {
         if (tx < tz) {
            kx += sx;
            if (kx == ex) return true;
            tx += dx;
         } else {
            kz += sz;
            if (kz == ez) return true;
            tz += dz;
         }
      } else if (ty < tz) {
         ky += sy;
         if (ky == ey) return true;
         ty += dy;
      } else {
         kz += sz;
         if (kz == ez) return true;
         tz += dz;
      }
   }
}

VisibilityResult trace_visible_sets(const DenseGrid &grid, const Region &region, const std::vector<RayCamera> &cameras,
                                    const VisibilityRequest &request) {
   const size_t n_views = cameras.size();
   VisibilityResult result;
   result.method = VisibilityMethod::kRayTraversal;
   result.ray_width = request.ray_width;
   result.ray_height = request.ray_height;
   result.views.resize(n_views);
   if (n_views == 0) return result;

   const TransparencyBricks bricks(grid, region, request);
   TraceContext c{region, bricks, {}, {}, region.key_lo(), region.key_hi(), grid.resolution()};
   std::array<int, 3> grid_hi;
   for (int a = 0; a < 3; ++a) grid_hi[a] = grid.min_key()[a] + grid.size()[a] - 1;
   c.grid_box = detail::key_box_world(grid.min_key(), grid_hi, grid.resolution());
   c.region_box = detail::key_box_world(c.region_lo, c.region_hi, grid.resolution());

   std::vector<detail::PixelRect> rects(n_views);
   for (size_t v = 0; v < n_views; ++v) rects[v] = detail::region_pixel_rect(cameras[v], c.region_box);

   VisibleBits bits(n_views, region.size());
   std::unique_ptr<std::atomic<uint64_t>[]> rays(new std::atomic<uint64_t>[n_views]);
   for (size_t v = 0; v < n_views; ++v) rays[v].store(0, std::memory_order_relaxed);

   if (region.size() > 0) {
      const size_t rows = request.ray_height;
      tbb::parallel_for(tbb::blocked_range<size_t>(0, n_views * rows), [&](const tbb::blocked_range<size_t> &range) {
         for (size_t item = range.begin(); item != range.end(); ++item) {
            const size_t v = item / rows;
            const uint32_t row = static_cast<uint32_t>(item % rows);
            const detail::PixelRect &rect = rects[v];
            if (!rect.any || row < rect.row_lo || row > rect.row_hi) continue;
            auto mark = [&](uint32_t id) { bits.set(v, id); };
            uint64_t traced = 0;
            for (uint32_t col = rect.col_lo; col <= rect.col_hi; ++col)
               traced += trace(c, cameras[v].ray(col, row), mark) ? 1 : 0;
            rays[v].fetch_add(traced, std::memory_order_relaxed);
         }
      });
   }

   tbb::parallel_for(tbb::blocked_range<size_t>(0, n_views), [&](const tbb::blocked_range<size_t> &range) {
      for (size_t v = range.begin(); v != range.end(); ++v) {
         ViewVisibility &out = result.views[v];
         out.rays_cast = rays[v].load(std::memory_order_relaxed);
         size_t total = 0;
         for (size_t w = 0; w < bits.words_per_view(); ++w) total += static_cast<size_t>(__builtin_popcountll(bits.word(v, w)));
         out.voxels.reserve(total);
         for (size_t w = 0; w < bits.words_per_view(); ++w) {
            uint64_t word = bits.word(v, w);
            while (word) {
               const uint32_t id = static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(word)));
               word &= word - 1;
               out.voxels.push_back(detail::make_visible_voxel(grid, region.flat_index(id), request));
               ++out.class_counts[static_cast<size_t>(out.voxels.back().voxel_class)];
            }
         }
      }
   });
   return result;
}

} // namespace

VisibilityResult compute_visible_sets(const DenseGrid &grid, const Region &region, const gaze_intrinsics_t &intrinsics,
                                      const std::vector<gaze_pose_t> &views, const VisibilityRequest &request) {
   const std::vector<RayCamera> cameras = detail::make_cameras(intrinsics, views, request);
   switch (request.method) {
   case VisibilityMethod::kRayTraversal: return trace_visible_sets(grid, region, cameras, request);
   case VisibilityMethod::kProjection: return project_visible_sets(grid, region, cameras, request);
   }
   fail(GAZE_ERROR_INVALID_ARGUMENT, "visibility: unknown method " + std::to_string(static_cast<int>(request.method)));
}

} // namespace gaze
