#include "core/mapping/dense_integrator.h"

#include "core/common/error.h"
#include "core/mapping/near_field.h"
#include "core/mapping/octree_writer.h"
#include "core/mapping/scan_volume.h"
#include "core/mapping/voxel_traversal.h"

#include <sys/mman.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <new>
#include <type_traits>
#include <sstream>


namespace gaze {

using namespace mapping;

namespace {

// What to do with a scan point.
constexpr uint8_t kRayIgnored = 0, kRayHit = 1, kRayFreeOnly = 2;

octomap::OcTreeKey unpack(uint64_t packed) {
   return octomap::OcTreeKey(static_cast<octomap::key_type>(packed & 0xffff),
                             static_cast<octomap::key_type>((packed >> 16) & 0xffff),
                             static_cast<octomap::key_type>((packed >> 32) & 0xffff));
}

/// A zero-filled byte buffer that keeps its memory across scans, in 2 MB pages where the kernel allows:
/// the rays step through it with large strides (one z step is a whole slice), and small pages made both
/// the first touch and the TLB misses costly.
class MarkBuffer {
public:
   MarkBuffer() = default;
   MarkBuffer(const MarkBuffer &) = delete;
   MarkBuffer &operator=(const MarkBuffer &) = delete;
   ~MarkBuffer() { std::free(data_); }

   /// Gives the memory back; the next zeroed() call allocates afresh.
   void reset() {
      std::free(data_);
      data_ = nullptr;
      capacity_ = 0;
   }

   /// At least `size` zero bytes (the caller re-zeroes what it dirtied before the next call).
   uint8_t *zeroed(size_t size) {
      if (size > capacity_) {
         reset();
         constexpr size_t kPage = size_t{2} << 20;
         const size_t bytes = (size + size / 4 + kPage - 1) / kPage * kPage;  // room to grow
         void *p = std::aligned_alloc(kPage, bytes);
         if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
         madvise(p, bytes, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
         std::memset(p, 0, bytes);
         data_ = static_cast<uint8_t *>(p);
         capacity_ = bytes;
      }
      return data_;
   }

private:
   uint8_t *data_ = nullptr;
   size_t capacity_ = 0;
};

/// Keys outside the mark volume, per thread, packed.
using OutsideKeys = tbb::enumerable_thread_specific<std::vector<uint64_t>>;

/// Appends a key; sorts and deduplicates the list whenever it has doubled since, so that it holds a
/// small multiple of its distinct keys however many rays cross them.
void append_key(std::vector<uint64_t> &keys, uint64_t key) {
   keys.push_back(key);
   if (keys.size() >= (size_t{1} << 20) && keys.size() == keys.capacity()) {
      std::sort(keys.begin(), keys.end());
      keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
      if (keys.capacity() < 2 * keys.size()) keys.reserve(2 * keys.size());
   }
}

/// The sorted, unique keys of all threads' lists.
std::vector<uint64_t> merged(OutsideKeys &lists) {
   std::vector<uint64_t> keys;
   for (auto &list : lists) keys.insert(keys.end(), list.begin(), list.end());
   std::sort(keys.begin(), keys.end());
   keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
   return keys;
}

} // namespace

struct DenseIntegrator::Scratch {
   std::vector<std::array<float, 3>> ends;      ///< ray ends after max-range truncation
   std::vector<uint8_t> ray_kind;               ///< kRayIgnored, kRayHit, kRayFreeOnly
   MarkBuffer marks;                            ///< per-scan voxel states over the mark volume
   bool marks_dirty = false;                    ///< an integrate call failed before clearing them
   std::vector<std::vector<uint8_t>> pyramid;   ///< summaries of aligned cubes of 2, 4, … 32 voxels
   NearFieldBuffers near_field;                 ///< per-pixel data of the near field
};

DenseIntegrator::~DenseIntegrator() = default;

DenseIntegrator::DenseIntegrator(DenseGrid &grid, octomap::OcTree &tree, const MappingSensorModel &model,
                                 const DenseIntegratorOptions &options)
    : grid_(grid), tree_(tree), model_(model), options_(options), scratch_(std::make_unique<Scratch>()) {
   check_sensor_model(model, "sensor model");
   if (tree.getTreeDepth() != 16)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "tree: depth " + std::to_string(tree.getTreeDepth()) + ", expected 16");
   if (tree.getResolution() != grid.resolution()) {
      std::ostringstream os;
      os << "grid: resolution " << grid.resolution() << " differs from the tree's " << tree.getResolution();
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   for (int a = 0; a < 3; ++a)
      if (grid.min_key()[a] < 0 || grid.min_key()[a] + grid.size()[a] > kKeyCount)
         fail(GAZE_ERROR_INVALID_ARGUMENT, "grid: the dense box lies outside the tree's key range");
   tree.setProbHit(model.prob_hit);
   tree.setProbMiss(model.prob_miss);
   tree.setClampingThresMin(model.clamp_min);
   tree.setClampingThresMax(model.clamp_max);
   tree.setOccupancyThres(model.occupancy_threshold);
   // The tree's own floats, so that the slow path (updateNode) and ours add and clamp the same values.
   hit_ = tree.getProbHitLog();
   miss_ = tree.getProbMissLog();
   clamp_min_ = tree.getClampingThresMinLog();
   clamp_max_ = tree.getClampingThresMaxLog();
}

IntegrationStats DenseIntegrator::integrate(const Scan &scan) {
   const std::array<float, 3> &o = scan.origin;
   if (!(std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2])))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "scan.origin is not finite");
   const double resolution = tree_.getResolution();
   const double inverse_resolution = 1.0 / resolution;  // OctoMap's resolution_factor
   Key origin_key;
   if (!checked_key(inverse_resolution, o, origin_key)) {
      std::ostringstream os;
      os << "scan.origin (" << o[0] << ", " << o[1] << ", " << o[2] << ") lies outside the map's key range";
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }

   IntegrationStats stats;
   stats.dropped = scan.dropped;
   const size_t n = scan.points.size();
   Scratch &scratch = *scratch_;
   std::vector<std::array<float, 3>> &ends = scratch.ends;
   std::vector<uint8_t> &kinds = scratch.ray_kind;
   ends.resize(n);
   kinds.resize(n);
   NearField near;
   if (options_.near_field && scan.camera) near = plan_near_field(*scan.camera, resolution);
   const bool use_near_field = near.extent > 0;

   // 1. Ray ends (max-range truncation in OctoMap's float arithmetic), kinds, the key box of the rays,
   //    and the smallest depth of a ray end along the camera axis (for the near field).
   struct Prep {
      Key lo{kKeyCount, kKeyCount, kKeyCount}, hi{-1, -1, -1};
      uint64_t rays = 0, truncated = 0, dropped = 0;
      double min_depth = std::numeric_limits<double>::infinity();
   };
   const double max_range = model_.max_range;
   Prep prep = tbb::parallel_reduce(
       tbb::blocked_range<size_t>(0, n, 4096), Prep{},
       [&](const tbb::blocked_range<size_t> &range, Prep acc) {
          for (size_t i = range.begin(); i != range.end(); ++i) {
             const std::array<float, 3> &p = scan.points[i];
             kinds[i] = kRayIgnored;
             if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) {
                ++acc.dropped;
                continue;
             }
             std::array<float, 3> end = p;
             uint8_t kind = kRayHit;
             if (max_range >= 0) {
                // As insertPointCloud: |p − o| from float differences; the new end o + (d / |d|) · range.
                const float d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
                const float length_sq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                const double length = std::sqrt(static_cast<double>(length_sq));
                if (length > max_range) {
                   const float norm = static_cast<float>(length), range_f = static_cast<float>(max_range);
                   for (int a = 0; a < 3; ++a) end[a] = o[a] + (d[a] / norm) * range_f;
                   kind = kRayFreeOnly;
                }
             }
             Key k;
             if (!checked_key(inverse_resolution, end, k)) {
                ++acc.dropped;  // insertPointCloud ignores such a ray too
                continue;
             }
             ends[i] = end;
             kinds[i] = kind;
             ++acc.rays;
             if (kind == kRayFreeOnly) ++acc.truncated;
             for (int a = 0; a < 3; ++a) {
                acc.lo[a] = std::min(acc.lo[a], k[a]);
                acc.hi[a] = std::max(acc.hi[a], k[a]);
             }
             if (use_near_field) {
                const double offset[3] = {static_cast<double>(end[0]) - o[0], static_cast<double>(end[1]) - o[1],
                                          static_cast<double>(end[2]) - o[2]};
                acc.min_depth = std::min(acc.min_depth, near.depth(offset));
             }
          }
          return acc;
       },
       [](Prep a, const Prep &b) {
          for (int i = 0; i < 3; ++i) {
             a.lo[i] = std::min(a.lo[i], b.lo[i]);
             a.hi[i] = std::max(a.hi[i], b.hi[i]);
          }
          a.rays += b.rays;
          a.truncated += b.truncated;
          a.dropped += b.dropped;
          a.min_depth = std::min(a.min_depth, b.min_depth);
          return a;
       });
   stats.rays = prep.rays;
   stats.truncated_rays = prep.truncated;
   stats.dropped += prep.dropped;
   if (prep.rays == 0) return stats;
   for (int a = 0; a < 3; ++a) {
      prep.lo[a] = std::min(prep.lo[a], origin_key[a]);
      prep.hi[a] = std::max(prep.hi[a], origin_key[a]);
   }
   if (use_near_field) near.set_far(prep.min_depth, resolution);
   stats.near_field = near.active;

   // 2. The mark volume: every voxel the rays can reach, or, when that is too large, the dense box.
   const KeyBox reach = aligned_box(prep.lo, prep.hi);
   KeyBox box = reach;
   bool clipped = false;
   if (reach.count() > options_.max_scan_volume_voxels) {
      // The dense box and the origin when that fits (rays then leave the volume only past the box),
      // else the dense box alone.
      const Key &glo = grid_.min_key();
      const Key ghi{glo[0] + grid_.size()[0] - 1, glo[1] + grid_.size()[1] - 1, glo[2] + grid_.size()[2] - 1};
      Key lo = glo, hi = ghi;
      for (int a = 0; a < 3; ++a) {
         lo[a] = std::min(lo[a], origin_key[a]);
         hi[a] = std::max(hi[a], origin_key[a]);
      }
      box = intersect(aligned_box(lo, hi), reach);
      if (box.count() > options_.max_scan_volume_voxels) box = intersect(aligned_box(glo, ghi), reach);
      clipped = true;
   }
   if (box.empty()) box = KeyBox{{0, 0, 0}, {0, 0, 0}};
   stats.scan_volume_voxels = box.count();
   if (scratch.marks_dirty) scratch.marks.reset();  // a previous call threw half-way: start afresh
   MarkVolume volume;
   volume.box = box;
   volume.marks = scratch.marks.zeroed(box.count());
   volume.pyramid = &scratch.pyramid;
   scratch.marks_dirty = true;
   uint8_t *const marks = volume.marks;
   const long stride[3] = {1, box.n[0], static_cast<long>(box.n[0]) * box.n[1]};
   OutsideKeys outside_free, outside_occupied;

   // 3. Hits first: a voxel holding any end point is occupied whatever other rays pass through it.
   tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const tbb::blocked_range<size_t> &range) {
      std::vector<uint64_t> *far = nullptr;
      for (size_t i = range.begin(); i != range.end(); ++i) {
         if (kinds[i] != kRayHit) continue;
         Key k{};
         checked_key(inverse_resolution, ends[i], k);
         if (box.contains(k)) store_mark(marks + volume.index(k), kOccupied);
         else {
            if (!far) far = &outside_occupied.local();
            append_key(*far, pack(k));
         }
      }
   });

   // 4. The near field, by projection (no ray ends there, so nothing in it is occupied).
   const double origin[3] = {o[0], o[1], o[2]};
   if (near.active) {
      const NearFieldScan input{&*scan.camera, origin, ends.data(), kinds.data(), n, resolution};
      carve_near_field(near, input, reach, volume, clipped ? &outside_free : nullptr, scratch.near_field);
   }

   // 5. Free space along the rays (outside the near field), each voxel marked once however many rays
   //    cross it.
   tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1024), [&](const tbb::blocked_range<size_t> &range) {
      std::vector<uint64_t> *far = nullptr;
      const long no_stride[3] = {0, 0, 0};
      auto mark_indexed = [marks](const Key &, long index) { mark_free(marks + index); };
      auto mark_keyed = [&](const Key &k, long) {
         if (box.contains(k)) mark_free(marks + volume.index(k));
         else {
            if (!far) far = &outside_free.local();
            append_key(*far, pack(k));
         }
      };
      // One traversal from `start`, limited to t ≤ t_stop when kLimited.
      auto trace = [&](const Ray &ray, const Key &start, const Key &end, auto limited, double t_stop) {
         constexpr bool kLimited = decltype(limited)::value;
         if (!clipped)
            traverse<false, kLimited>(ray, start, end, resolution, t_stop, stride,
                                      static_cast<long>(volume.index(start)), mark_indexed);
         else traverse<true, kLimited>(ray, start, end, resolution, t_stop, no_stride, 0, mark_keyed);
      };
      for (size_t i = range.begin(); i != range.end(); ++i) {
         if (kinds[i] == kRayIgnored) continue;
         Key end{};
         checked_key(inverse_resolution, ends[i], end);
         const Ray ray{{origin[0], origin[1], origin[2]},
                       {ends[i][0] - origin[0], ends[i][1] - origin[1], ends[i][2] - origin[2]}};
         if (!near.active) {
            trace(ray, origin_key, end, std::false_type{}, 0.0);
            continue;
         }
         // Around the origin, then from just before the near field's far side to the end.
         trace(ray, origin_key, end, std::true_type{}, near.t_origin_part(ray));
         const double t = near.t_end_part(ray);
         Key start{};
         for (int a = 0; a < 3; ++a) {
            int key = 0;
            checked_key(inverse_resolution, ray.origin[a] + t * ray.direction[a], key);
            // On the ray, so in the key box of its two ends; clamp against rounding.
            start[a] = std::clamp(key, std::min(origin_key[a], end[a]), std::max(origin_key[a], end[a]));
         }
         trace(ray, start, end, std::false_type{}, 0.0);
      }
   });

   // 6. The pyramid over the marks, and the counts.
   build_pyramid(volume, scratch.pyramid, stats.free_voxels, stats.occupied_voxels);

   // 7. Keys outside the volume (only when clipped): sorted, unique, hits win.
   std::vector<uint64_t> far_free, far_occupied;
   if (clipped) {
      far_occupied = merged(outside_occupied);
      const std::vector<uint64_t> passed = merged(outside_free);
      std::set_difference(passed.begin(), passed.end(), far_occupied.begin(), far_occupied.end(),
                          std::back_inserter(far_free));
      stats.free_voxels += far_free.size();
      stats.occupied_voxels += far_occupied.size();
      stats.voxels_outside_volume = far_free.size() + far_occupied.size();
   }

   // 8. Apply: the tree from one thread (its only writer), the dense grid in parallel with it.
   const KeyBox shared = intersect(KeyBox{grid_.min_key(), grid_.size()}, box);
   tbb::parallel_invoke(
       [&] {
          for (uint64_t key : far_free) tree_.updateNode(unpack(key), miss_, false);
          for (uint64_t key : far_occupied) tree_.updateNode(unpack(key), hit_, false);
          write_marks(tree_, volume, hit_, miss_, clamp_min_, clamp_max_);
       },
       [&] {
          if (shared.empty()) return;
          // Over the volume's aligned cubes that meet the grid, skipping untouched ones.
          Key first, count;
          for (int a = 0; a < 3; ++a) {
             first[a] = (shared.lo[a] - box.lo[a]) >> kTopLevel;
             count[a] = ((shared.lo[a] + shared.n[a] - 1 - box.lo[a]) >> kTopLevel) - first[a] + 1;
          }
          tbb::parallel_for(tbb::blocked_range<int>(0, count[0] * count[1] * count[2], 4), [&](const tbb::blocked_range<int> &range) {
             for (int c = range.begin(); c != range.end(); ++c) {
                const Key cube{box.lo[0] + ((first[0] + c % count[0]) << kTopLevel),
                               box.lo[1] + ((first[1] + (c / count[0]) % count[1]) << kTopLevel),
                               box.lo[2] + ((first[2] + c / (count[0] * count[1])) << kTopLevel)};
                if (volume.cell(kTopLevel, cube) == kUntouched) continue;
                const KeyBox part = intersect(KeyBox{cube, {kAlign, kAlign, kAlign}}, shared);
                for (int z = part.lo[2]; z < part.lo[2] + part.n[2]; ++z)
                   for (int y = part.lo[1]; y < part.lo[1] + part.n[1]; ++y) {
                      const uint8_t *m = marks + volume.index({part.lo[0], y, z});
                      float *g = &grid_.at(grid_.index(part.lo[0], y, z));
                      for (int x = 0; x < part.n[0]; ++x) {
                         if (m[x] == kUntouched) continue;
                         const float current = DenseGrid::known(g[x]) ? g[x] : 0.0f;  // a new node's value
                         g[x] = updated_log_odds(current, m[x] == kOccupied ? hit_ : miss_, clamp_min_, clamp_max_);
                      }
                   }
             }
          });
       });

   // 9. Leave the mark buffer zeroed for the next scan: clear the aligned cubes this scan touched.
   const std::vector<uint8_t> &cubes = scratch.pyramid[kTopLevel - 1];
   const int cubes_x = box.n[0] >> kTopLevel, cubes_y = box.n[1] >> kTopLevel;
   tbb::parallel_for(tbb::blocked_range<size_t>(0, cubes.size(), 16), [&](const tbb::blocked_range<size_t> &range) {
      for (size_t c = range.begin(); c != range.end(); ++c) {
         if (cubes[c] == kUntouched) continue;
         const Key corner{box.lo[0] + static_cast<int>(c % cubes_x) * kAlign,
                          box.lo[1] + static_cast<int>((c / cubes_x) % cubes_y) * kAlign,
                          box.lo[2] + static_cast<int>(c / (static_cast<size_t>(cubes_x) * cubes_y)) * kAlign};
         for (int z = 0; z < kAlign; ++z)
            for (int y = 0; y < kAlign; ++y)
               std::memset(marks + volume.index({corner[0], corner[1] + y, corner[2] + z}), 0, kAlign);
      }
   });
   scratch.marks_dirty = false;
   return stats;
}

} // namespace gaze
