#pragma once
/// @file visible_set-inl.h
/// @brief Template bodies of visible_set.h.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstring>

namespace gaze {
namespace detail {

template <class PerVoxel>
double evaluate_per_voxel(const PerVoxel &per_voxel, float log_odds, VisibilityClass voxel_class) {
   if constexpr (std::is_invocable_v<const PerVoxel &, float, VisibilityClass>)
      return static_cast<double>(per_voxel(log_odds, voxel_class));
   else {
      static_assert(std::is_invocable_v<const PerVoxel &, float>,
                    "per_voxel must be callable as double(float log_odds, VisibilityClass) or double(float log_odds)");
      return static_cast<double>(per_voxel(log_odds));
   }
}

/// @brief A direct-mapped cache of per-voxel values keyed by (log-odds bits, class).
class PerVoxelCache {
public:
   static constexpr uint32_t kSlots = 512;

   template <class PerVoxel>
   double get(const PerVoxel &per_voxel, float log_odds, VisibilityClass voxel_class) {
      uint32_t bits;
      std::memcpy(&bits, &log_odds, sizeof bits);
      const uint32_t tag = bits ^ (static_cast<uint32_t>(voxel_class) << 30) ^ 0x9e3779b9u;
      const uint32_t slot = (tag * 0x85ebca6bu) >> 23;  // 9 bits
      Entry &e = entries_[slot];
      if (!e.filled || e.bits != bits || e.voxel_class != voxel_class) {
         e.value = evaluate_per_voxel(per_voxel, log_odds, voxel_class);
         e.bits = bits;
         e.voxel_class = voxel_class;
         e.filled = true;
      }
      return e.value;
   }

private:
   struct Entry {
      double value = 0.0;
      uint32_t bits = 0;
      VisibilityClass voxel_class = VisibilityClass::kFree;
      bool filled = false;
   };
   Entry entries_[kSlots];
};

} // namespace detail

template <class PerVoxel>
void accumulate(VisibilityResult &result, const PerVoxel &per_voxel) {
   tbb::parallel_for(tbb::blocked_range<size_t>(0, result.views.size()), [&](const tbb::blocked_range<size_t> &range) {
      detail::PerVoxelCache cache;
      for (size_t v = range.begin(); v != range.end(); ++v) {
         ViewVisibility &view = result.views[v];
         double sum = 0.0;
         for (const VisibleVoxel &voxel : view.voxels) sum += cache.get(per_voxel, voxel.log_odds, voxel.voxel_class);
         view.sum = sum;
      }
   });
}

} // namespace gaze
