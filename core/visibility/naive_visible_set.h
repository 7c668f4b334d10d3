#pragma once
/// @file naive_visible_set.h
/// @brief The naive reference of the visible-set rule, straight on the OctoMap: per ray-pixel,
/// octomap::OcTree::computeRayKeys from the optical centre to the ray's end at depth max_range (plus
/// the end voxel), OcTree::search per key until the first non-free voxel, and a hash set of the keys
/// seen. Single-threaded; used by the tests and as the benchmark baseline.

#include "core/mapping/dense_grid.h"
#include "core/visibility/region.h"
#include "core/visibility/visible_set.h"

#include <gaze/types.h>

#include <octomap/OcTree.h>

#include <vector>

namespace gaze {

/// @brief Λ_visible of `region` for each view, by the rule of visible_set.h, reading voxels from
/// `tree` (a missing node is unknown, p = 0.5). `grid` gives only the box outside which voxels are
/// transparent (as in compute_visible_sets()) and the flat indices of the result; its values are not
/// read. Every ray of the W × H ray image is cast (no culling); `request.method` and `request.footprint`
/// are ignored, `request.outside_occluders` is honoured.
/// @note The tree's resolution must equal the grid's; throws gaze::Error (GAZE_ERROR_INVALID_ARGUMENT)
/// otherwise, and for the errors of compute_visible_sets().
VisibilityResult naive_visible_sets(const octomap::OcTree &tree, const DenseGrid &grid, const Region &region,
                                    const gaze_intrinsics_t &intrinsics, const std::vector<gaze_pose_t> &views,
                                    const VisibilityRequest &request);

} // namespace gaze
