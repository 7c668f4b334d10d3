#pragma once
/// @file visible_set.h
/// @brief The visible set Λ_visible(ξ) of a region for each view of a set (SPEC.md, "Visible set"; used
/// by Eqs. 13, 14 and 17), with per-view D and sums of a per-voxel quantity such as I(ξ, s).
///
/// The rule (reference, VisibilityMethod::kRayTraversal): along each ray of the view's ray image, every
/// free voxel up to and including the first non-free one is seen; unknown and occupied voxels occlude,
/// free voxels are transparent. A voxel counts once however many rays reach it. Occluders are all
/// non-free voxels of the dense grid, not only the region's (the default; OutsideOccluders relaxes it
/// outside the region); only region voxels are reported.
/// Classification: unknown = never observed (NaN in the grid), free = log-odds below the threshold,
/// occupied = at or above it (OctoMap's isNodeOccupied with threshold 0.5 → log-odds 0).
///
/// @note Outside the dense grid voxels are transparent: the grid is the workspace mirror and must
/// enclose the region and every occluder that matters; the camera usually sits outside it, in space
/// no sensor has observed, and treating that space as unknown would make every view blind.
/// @note Each ray runs from the optical centre to depth max_range; min_range is not applied: an
/// integration from this view carves free space from the sensor origin (OctoMap's insertPointCloud),
/// so near voxels are observed too. See docs/visibility.md.

#include "core/mapping/dense_grid.h"
#include "core/visibility/region.h"

#include <gaze/types.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace gaze {

/// @brief A voxel's state as the visibility rule sees it.
enum class VisibilityClass : uint8_t {
   kFree = 0,      ///< log-odds below the occupancy threshold: transparent
   kOccupied = 1,  ///< log-odds at or above the threshold: occludes
   kUnknown = 2    ///< never observed (no OctoMap node): occludes, log-odds = the prior
};

/// @brief How the visible set is found.
enum class VisibilityMethod : uint8_t {
   kRayTraversal = 0,  ///< the reference: exact 3D DDA per ray of the ray image
   kProjection = 1     ///< the paper's frustum-culling / z-buffer procedure (see ProjectionFootprint)
};

/// @brief What a region voxel covers in the projection variant's image.
enum class ProjectionFootprint : uint8_t {
   kVoxelBox = 0,  ///< every ray-pixel whose centre lies in the bounding rectangle of the voxel's 8
                   ///< projected corners (at least the pixel of its centre)
   kCentre = 1     ///< only the ray-pixel of its centre: the literal "projected onto image coordinates"
};

/// @brief Which voxels outside the region occlude (inside it, unknown and occupied always do).
enum class OutsideOccluders : uint8_t {
   kNonFree = 0,   ///< SPEC.md: every non-free voxel of the map, unknown included (default)
   kOccupied = 1,  ///< only occupied ones: unobserved space around the region is see-through
   kNone = 2       ///< none: only the region occludes, as in the paper's projection of Λ_object alone
};

/// @brief What to compute.
struct VisibilityRequest {
   uint32_t ray_width = 320;   ///< ray image columns W
   uint32_t ray_height = 240;  ///< ray image rows H
   VisibilityMethod method = VisibilityMethod::kRayTraversal;
   ProjectionFootprint footprint = ProjectionFootprint::kVoxelBox;  ///< kProjection only
   OutsideOccluders outside_occluders = OutsideOccluders::kNonFree;  ///< kRayTraversal only
   float occupancy_threshold_log_odds = 0.0f;  ///< occupied iff log-odds ≥ this (OctoMap: logodds(0.5) = 0)
   float unknown_log_odds = 0.0f;              ///< reported for unknown voxels: the prior p = 0.5
};

/// @brief One voxel of Λ_visible(ξ).
struct VisibleVoxel {
   uint64_t index;       ///< flat DenseGrid index
   float log_odds;       ///< the grid's value; unknown_log_odds for unknown voxels
   VisibilityClass voxel_class;
};

/// @brief Λ_visible of one view.
struct ViewVisibility {
   std::vector<VisibleVoxel> voxels;             ///< each visible region voxel once, ascending index
   std::array<uint64_t, 3> class_counts{};       ///< free, occupied, unknown (VisibilityClass order)
   uint64_t rays_cast = 0;                       ///< rays traversed (kRayTraversal; culled rays excluded)
   double sum = 0.0;                             ///< Σ of the per-voxel quantity (accumulate())
   /// @brief D = |Λ_visible(ξ)|.
   uint64_t count() const noexcept { return voxels.size(); }
   /// @brief sum / D, and 0 when D = 0 (Eq. 13: u₂ when the quantity is I).
   double mean() const noexcept { return voxels.empty() ? 0.0 : sum / static_cast<double>(voxels.size()); }
};

/// @brief Λ_visible for each view, in the order of the views given.
struct VisibilityResult {
   std::vector<ViewVisibility> views;
   VisibilityMethod method = VisibilityMethod::kRayTraversal;
   uint32_t ray_width = 0, ray_height = 0;
};

/// @brief The class of a grid value under a request's threshold.
inline VisibilityClass classify(float log_odds, float occupancy_threshold_log_odds) noexcept {
   if (std::isnan(log_odds)) return VisibilityClass::kUnknown;
   return log_odds < occupancy_threshold_log_odds ? VisibilityClass::kFree : VisibilityClass::kOccupied;
}

/// @brief Computes Λ_visible(ξ) of `region` for each pose in `views` (optical frame → world), parallel
/// over views and rays (oneTBB; the caller bounds the threads with a tbb::task_arena or
/// tbb::global_control). Leaves every `sum` at 0: see accumulate().
/// @note Throws gaze::Error (GAZE_ERROR_INVALID_ARGUMENT) for bad intrinsics, poses or ray image size.
/// The grid and region are read only; concurrent calls on the same grid are safe while nobody writes it.
VisibilityResult compute_visible_sets(const DenseGrid &grid, const Region &region, const gaze_intrinsics_t &intrinsics,
                                      const std::vector<gaze_pose_t> &views, const VisibilityRequest &request);

/// @brief Sets each view's `sum` to Σ over its visible voxels of per_voxel(log_odds, voxel_class)
/// (or per_voxel(log_odds) when that is how it is callable), summed in ascending voxel index.
/// @note per_voxel must be a pure function of its arguments returning double: it is called from
/// several threads at once, and once per distinct (log_odds, class) per view rather than once per
/// voxel (a map holds few distinct log-odds values, so a small cache spares most evaluations).
template <class PerVoxel>
void accumulate(VisibilityResult &result, const PerVoxel &per_voxel);

} // namespace gaze

#include "core/visibility/visible_set-inl.h"
