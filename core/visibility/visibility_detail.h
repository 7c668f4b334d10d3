#pragma once
/// @file visibility_detail.h
/// @brief Helpers shared by the visibility methods (not part of the module's interface).

#include "core/mapping/dense_grid.h"
#include "core/visibility/ray_camera.h"
#include "core/visibility/visible_set.h"

#include <array>
#include <vector>

namespace gaze::detail {

/// @brief An axis-aligned box in world metres.
struct WorldBox {
   std::array<double, 3> lo{}, hi{};
};

/// @brief The ray-pixels (inclusive) whose rays can reach a box; `any` is false when none can.
struct PixelRect {
   uint32_t col_lo = 0, col_hi = 0, row_lo = 0, row_hi = 0;
   bool any = false;
};

/// @brief One RayCamera per view; validates the request. Errors name the view.
std::vector<RayCamera> make_cameras(const gaze_intrinsics_t &intrinsics, const std::vector<gaze_pose_t> &views,
                                    const VisibilityRequest &request);

/// @brief The world box covered by the voxels key_lo … key_hi (inclusive).
WorldBox key_box_world(const std::array<int, 3> &key_lo, const std::array<int, 3> &key_hi, double resolution);

/// @brief Slab test of the line o + t·d against `box` grown by `margin`: the parameter interval inside.
bool clip_to_box(const std::array<double, 3> &o, const std::array<double, 3> &d, const WorldBox &box, double margin,
                 double &t0, double &t1);

/// @brief The ray-pixels whose rays can reach `box` (conservative: one pixel of margin; the full image
/// when the box reaches behind the camera).
PixelRect region_pixel_rect(const RayCamera &camera, const WorldBox &box);

/// @brief The reported form of grid voxel `flat`.
inline VisibleVoxel make_visible_voxel(const DenseGrid &grid, uint64_t flat, const VisibilityRequest &request) noexcept {
   const float value = grid.at(flat);
   const VisibilityClass cls = classify(value, request.occupancy_threshold_log_odds);
   return VisibleVoxel{flat, cls == VisibilityClass::kUnknown ? request.unknown_log_odds : value, cls};
}

} // namespace gaze::detail
