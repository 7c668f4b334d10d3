#include "core/visibility/region.h"

#include "core/common/error.h"

#include <algorithm>
#include <string>

namespace gaze {
namespace {

std::string key_text(long kx, long ky, long kz) {
   return "(" + std::to_string(kx) + ", " + std::to_string(ky) + ", " + std::to_string(kz) + ")";
}

void check_inside(const DenseGrid &grid, long kx, long ky, long kz, const char *what) {
   if (!grid.contains(kx, ky, kz)) {
      const auto &lo = grid.min_key();
      const auto &n = grid.size();
      fail(GAZE_ERROR_INVALID_ARGUMENT, std::string(what) + " key " + key_text(kx, ky, kz) +
                                            " lies outside the dense grid, keys " + key_text(lo[0], lo[1], lo[2]) + " to " +
                                            key_text(lo[0] + n[0] - 1, lo[1] + n[1] - 1, lo[2] + n[2] - 1) +
                                            ": the dense mirror must cover the region");
   }
}

} // namespace

Region Region::box(const DenseGrid &grid, const std::array<double, 3> &lo, const std::array<double, 3> &hi) {
   std::array<long, 3> key_lo{}, key_hi{};
   for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]) || lo[a] > hi[a])
         fail(GAZE_ERROR_INVALID_ARGUMENT, "region box: bounds on axis " + std::to_string(a) + " are [" +
                                               std::to_string(lo[a]) + ", " + std::to_string(hi[a]) +
                                               "], expected finite lo <= hi");
      key_lo[a] = octomap_key(lo[a], grid.resolution());
      key_hi[a] = octomap_key(hi[a], grid.resolution());
   }
   return key_box(grid, key_lo, key_hi);
}

Region Region::key_box(const DenseGrid &grid, const std::array<long, 3> &key_lo, const std::array<long, 3> &key_hi) {
   for (int a = 0; a < 3; ++a)
      if (key_lo[a] > key_hi[a])
         fail(GAZE_ERROR_INVALID_ARGUMENT, "region box: key bounds on axis " + std::to_string(a) + " are " +
                                               std::to_string(key_lo[a]) + " > " + std::to_string(key_hi[a]));
   check_inside(grid, key_lo[0], key_lo[1], key_lo[2], "region box corner");
   check_inside(grid, key_hi[0], key_hi[1], key_hi[2], "region box corner");
   Region region;
   for (int a = 0; a < 3; ++a) {
      region.key_lo_[a] = static_cast<int>(key_lo[a]);
      region.key_hi_[a] = static_cast<int>(key_hi[a]);
      region.box_size_[a] = static_cast<int>(key_hi[a] - key_lo[a] + 1);
   }
   const size_t count = static_cast<size_t>(region.box_size_[0]) * region.box_size_[1] * region.box_size_[2];
   if (count > static_cast<size_t>(INT32_MAX))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "region box: " + std::to_string(count) + " voxels, at most 2^31 - 1 allowed");
   region.member_flat_.reserve(count);
   region.member_key_.reserve(count);
   for (long kz = key_lo[2]; kz <= key_hi[2]; ++kz)
      for (long ky = key_lo[1]; ky <= key_hi[1]; ++ky)
         for (long kx = key_lo[0]; kx <= key_hi[0]; ++kx) {
            region.member_flat_.push_back(grid.index(kx, ky, kz));
            region.member_key_.push_back(
                VoxelKey{static_cast<uint16_t>(kx), static_cast<uint16_t>(ky), static_cast<uint16_t>(kz)});
         }
   return region;
}

Region Region::voxels(const DenseGrid &grid, const std::vector<VoxelKey> &keys) {
   Region region;
   if (keys.empty()) {
      region.box_size_ = {0, 0, 0};
      region.key_lo_ = {1, 1, 1};  // an empty box: member() rejects every key
      region.key_hi_ = {0, 0, 0};
      region.member_id_.assign(1, -1);  // marks the region as explicit
      return region;
   }
   std::vector<std::pair<uint64_t, VoxelKey>> sorted;
   sorted.reserve(keys.size());
   for (const VoxelKey &k : keys) {
      check_inside(grid, k[0], k[1], k[2], "region voxel");
      sorted.emplace_back(grid.index(k[0], k[1], k[2]), k);
   }
   std::sort(sorted.begin(), sorted.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
   sorted.erase(std::unique(sorted.begin(), sorted.end(), [](const auto &a, const auto &b) { return a.first == b.first; }),
                sorted.end());
   region.key_lo_ = {sorted[0].second[0], sorted[0].second[1], sorted[0].second[2]};
   region.key_hi_ = region.key_lo_;
   for (const auto &entry : sorted)
      for (int a = 0; a < 3; ++a) {
         region.key_lo_[a] = std::min<int>(region.key_lo_[a], entry.second[a]);
         region.key_hi_[a] = std::max<int>(region.key_hi_[a], entry.second[a]);
      }
   for (int a = 0; a < 3; ++a) region.box_size_[a] = region.key_hi_[a] - region.key_lo_[a] + 1;
   const size_t box_count = static_cast<size_t>(region.box_size_[0]) * region.box_size_[1] * region.box_size_[2];
   if (box_count > static_cast<size_t>(INT32_MAX))
      fail(GAZE_ERROR_INVALID_ARGUMENT,
           "region voxels: bounding box of " + std::to_string(box_count) + " voxels, at most 2^31 - 1 allowed");
   region.member_id_.assign(box_count, -1);
   region.member_flat_.reserve(sorted.size());
   region.member_key_.reserve(sorted.size());
   for (const auto &entry : sorted) {
      const VoxelKey &k = entry.second;
      const size_t local =
          (static_cast<size_t>(k[2] - region.key_lo_[2]) * region.box_size_[1] + (k[1] - region.key_lo_[1])) *
              region.box_size_[0] +
          (k[0] - region.key_lo_[0]);
      region.member_id_[local] = static_cast<int32_t>(region.member_flat_.size());
      region.member_flat_.push_back(entry.first);
      region.member_key_.push_back(k);
   }
   return region;
}

bool clip_box_to_grid(const DenseGrid &grid, std::array<double, 3> &lo, std::array<double, 3> &hi) noexcept {
   for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(lo[a], grid.centre_of(grid.min_key()[a]));
      hi[a] = std::min(hi[a], grid.centre_of(grid.min_key()[a] + grid.size()[a] - 1));
      if (!(lo[a] <= hi[a])) return false;
   }
   return true;
}

} // namespace gaze
