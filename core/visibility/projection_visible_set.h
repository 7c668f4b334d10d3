#pragma once
/// @file projection_visible_set.h
/// @brief The paper's visibility procedure (Sec. "Information Gain View Selection"): project the
/// region's voxels into the image; free voxels may share image coordinates, unknown and occupied ones
/// may not lie on top of one another (a z-buffer of non-free voxels).
///
/// Definition, per view, for a W × H ray image (RayCamera):
/// 1. A region voxel is in the frustum when its centre has depth 0 < z ≤ max_range and its centre
///    projects into the image; its pixel is the one nearest to that projection.
/// 2. Its footprint is, for ProjectionFootprint::kVoxelBox, the ray-pixels whose centres lie in the
///    bounding rectangle of its 8 projected corners (at least its own pixel; just its own pixel when a
///    corner lies behind the camera), and for kCentre only its own pixel.
/// 3. The z-buffer keeps per pixel the least centre depth of the non-free region voxels in the frustum
///    whose footprint covers the pixel.
/// 4. A voxel in the frustum is visible when its centre depth is ≤ the z-buffer at some pixel of its
///    footprint: free voxels in front of the first non-free surface, and each non-free voxel that is
///    the nearest at one of its pixels.
/// @note Only region voxels occlude, as in the paper's procedure, which projects Λ_object alone:
/// unlike the reference rule (ray traversal), occluders outside the region are ignored.

#include "core/mapping/dense_grid.h"
#include "core/visibility/ray_camera.h"
#include "core/visibility/region.h"
#include "core/visibility/visible_set.h"

#include <vector>

namespace gaze {

/// @brief Λ_visible by projection for each camera, parallel over views (oneTBB). Called by
/// compute_visible_sets() for VisibilityMethod::kProjection; `rays_cast` is 0.
VisibilityResult project_visible_sets(const DenseGrid &grid, const Region &region, const std::vector<RayCamera> &cameras,
                                      const VisibilityRequest &request);

} // namespace gaze
