#pragma once
/// @file dense_grid.h
/// @brief A dense mirror of the occupancy map over the workspace box: one float log-odds per voxel,
/// addressed by OctoMap keys, so that integration, visibility and swept volumes run on flat memory.
///
/// @note The grid and OctoMap agree on voxel boundaries bit for bit: a voxel's key along an axis is
/// floor(coordinate · (1 / resolution)) + 32768, computed in double as OcTreeBaseImpl::coordToKey does
/// (octomap::OcTreeKey with tree depth 16), and its centre is (key − 32768 + 0.5) · resolution. The
/// workspace box is rounded outward to whole voxels.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace gaze {

/// @brief An OctoMap-compatible voxel key.
using VoxelKey = std::array<uint16_t, 3>;

/// @brief Log-odds of a voxel nobody observed; distinct from every value OctoMap stores.
inline constexpr float kUnknownLogOdds = std::numeric_limits<float>::quiet_NaN();

/// @brief Dense voxel storage over [min_key, min_key + size) per axis.
class DenseGrid {
public:
   static constexpr int kKeyOffset = 32768;  ///< octomap's tree_max_val for depth 16

   DenseGrid() = default;

   /// @brief A grid of `resolution` over the box [lo, hi] (world metres), rounded outward to voxels.
   /// All voxels start unknown. The caller has checked the box lies within the key range.
   DenseGrid(double resolution, const std::array<double, 3> &lo, const std::array<double, 3> &hi)
       : resolution_(resolution), inverse_resolution_(1.0 / resolution) {
      for (int a = 0; a < 3; ++a) {
         const long first = key_of(lo[a]);
         const long last = key_of(hi[a]);
         min_key_[a] = static_cast<int>(first);
         size_[a] = static_cast<int>(last - first + 1);
      }
      values_.assign(static_cast<size_t>(size_[0]) * size_[1] * size_[2], kUnknownLogOdds);
   }

   double resolution() const noexcept { return resolution_; }
   const std::array<int, 3> &size() const noexcept { return size_; }
   const std::array<int, 3> &min_key() const noexcept { return min_key_; }
   size_t voxel_count() const noexcept { return values_.size(); }

   /// @brief The OctoMap key of a coordinate along one axis (may be outside the grid).
   long key_of(double coordinate) const noexcept {
      return static_cast<long>(std::floor(inverse_resolution_ * coordinate)) + kKeyOffset;
   }
   /// @brief The centre of the voxel with key `key` along one axis.
   double centre_of(long key) const noexcept { return (static_cast<double>(key - kKeyOffset) + 0.5) * resolution_; }

   /// @brief Whether the key lies inside the grid.
   bool contains(long kx, long ky, long kz) const noexcept {
      return kx >= min_key_[0] && ky >= min_key_[1] && kz >= min_key_[2] && kx < min_key_[0] + size_[0] &&
             ky < min_key_[1] + size_[1] && kz < min_key_[2] + size_[2];
   }

   /// @brief Flat index of an in-grid key (x fastest).
   size_t index(long kx, long ky, long kz) const noexcept {
      return (static_cast<size_t>(kz - min_key_[2]) * size_[1] + static_cast<size_t>(ky - min_key_[1])) * size_[0] +
             static_cast<size_t>(kx - min_key_[0]);
   }

   float &at(size_t flat) noexcept { return values_[flat]; }
   float at(size_t flat) const noexcept { return values_[flat]; }
   /// @brief Whether a voxel was ever observed.
   static bool known(float log_odds) noexcept { return !std::isnan(log_odds); }

   float *data() noexcept { return values_.data(); }
   const float *data() const noexcept { return values_.data(); }

private:
   double resolution_ = 0.0;
   double inverse_resolution_ = 0.0;  ///< multiplied, not divided by, as OctoMap's resolution_factor
   std::array<int, 3> min_key_{};
   std::array<int, 3> size_{};
   std::vector<float> values_;
};

} // namespace gaze
