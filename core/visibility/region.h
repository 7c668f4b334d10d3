#pragma once
/// @file region.h
/// @brief The voxels whose visibility a utility asks about: the padded bounding box of Γ (Λ_object,
/// Eq. 14) or an explicit voxel set such as the swept volume Λ_c (Eq. 17).

#include "core/mapping/dense_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace gaze {

/// @brief The OctoMap key of a world coordinate along one axis, computed exactly as
/// octomap::OcTreeBaseImpl::coordToKey does (floor(coordinate · (1 / resolution)) + 32768).
/// @note DenseGrid::key_of divides by the resolution instead; the two can differ by one for a
/// coordinate within rounding of a voxel face. Visibility uses this one everywhere, so its keys are
/// OctoMap's.
/// Coordinates beyond ±2³⁰ voxels give a key clamped there (far outside any grid).
inline long octomap_key(double coordinate, double resolution) noexcept {
   const double factor = 1.0 / resolution;
   const double scaled = std::clamp(std::floor(factor * coordinate), -1073741824.0, 1073741824.0);
   return static_cast<long>(static_cast<int>(scaled)) + DenseGrid::kKeyOffset;
}

/// @brief Cuts the world box [lo, hi] to the centres of the grid's outermost voxels, in place;
/// false when nothing of it is left (then lo and hi are meaningless).
bool clip_box_to_grid(const DenseGrid &grid, std::array<double, 3> &lo, std::array<double, 3> &hi) noexcept;

/// @brief A set of voxels of a DenseGrid, each with a member id in [0, size()) that increases with
/// the voxel's flat grid index. Every member lies inside the grid.
class Region {
public:
   /// @brief Every voxel that intersects the world box [lo, hi] (metres): keys octomap_key(lo) …
   /// octomap_key(hi) per axis, inclusive.
   /// @note Throws gaze::Error (GAZE_ERROR_INVALID_ARGUMENT) when lo > hi on an axis, a bound is not
   /// finite, or the box reaches outside the grid: the dense mirror must cover the region.
   static Region box(const DenseGrid &grid, const std::array<double, 3> &lo, const std::array<double, 3> &hi);

   /// @brief The voxels with keys key_lo … key_hi per axis, inclusive. Same errors as box().
   static Region key_box(const DenseGrid &grid, const std::array<long, 3> &key_lo, const std::array<long, 3> &key_hi);

   /// @brief An explicit voxel set (e.g. Λ_c); duplicates are merged.
   /// @note Throws gaze::Error (GAZE_ERROR_INVALID_ARGUMENT) when a key lies outside the grid.
   static Region voxels(const DenseGrid &grid, const std::vector<VoxelKey> &keys);

   /// @brief Number of member voxels.
   uint32_t size() const noexcept { return static_cast<uint32_t>(member_flat_.size()); }
   /// @brief Whether the region is a full key box (no per-voxel membership table).
   bool is_box() const noexcept { return member_id_.empty(); }
   /// @brief Inclusive key bounds of the region's bounding box.
   const std::array<int, 3> &key_lo() const noexcept { return key_lo_; }
   const std::array<int, 3> &key_hi() const noexcept { return key_hi_; }

   /// @brief The member id of key (kx, ky, kz), or −1 when it is not a member.
   int64_t member(long kx, long ky, long kz) const noexcept {
      if (kx < key_lo_[0] || ky < key_lo_[1] || kz < key_lo_[2] || kx > key_hi_[0] || ky > key_hi_[1] || kz > key_hi_[2])
         return -1;
      const int64_t local = (static_cast<int64_t>(kz - key_lo_[2]) * box_size_[1] + (ky - key_lo_[1])) * box_size_[0] +
                            (kx - key_lo_[0]);
      return is_box() ? local : member_id_[static_cast<size_t>(local)];
   }
   /// @brief The flat grid index of member `id`.
   uint64_t flat_index(uint32_t id) const noexcept { return member_flat_[id]; }
   /// @brief The key of member `id`.
   VoxelKey key(uint32_t id) const noexcept { return member_key_[id]; }

   /// @brief For explicit sets, member id per voxel of the bounding box (−1: not a member); empty for boxes.
   const std::vector<int32_t> &member_table() const noexcept { return member_id_; }
   /// @brief Size of the bounding box in voxels per axis.
   const std::array<int, 3> &box_size() const noexcept { return box_size_; }

private:
   Region() = default;
   std::array<int, 3> key_lo_{};
   std::array<int, 3> key_hi_{};
   std::array<int, 3> box_size_{};
   std::vector<int32_t> member_id_;
   std::vector<uint64_t> member_flat_;
   std::vector<VoxelKey> member_key_;
};

} // namespace gaze
