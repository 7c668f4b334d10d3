#pragma once
/// @file naive_swept_volume.h
/// @brief The naive reference of Λ_c and κ, straight on the OctoMap: for every sample and every
/// primitive, the keys of its bounding box by OcTree::coordToKeyChecked, contains() on each voxel
/// centre (OcTree::keyToCoord), an octomap::KeySet (hash set) of the touched keys, then the contact
/// test and one OcTree::search per key. Single-threaded; used by the tests and as the benchmark
/// baseline.

#include "core/hand/swept_volume.h"

#include <octomap/OcTree.h>

namespace gaze {

/// @brief Λ_c and its collision estimate by the rules of swept_volume.h, reading voxels from `tree`
/// (a missing node is unknown). `grid` gives only the box outside which voxels count as unknown
/// (as swept_volume() does); its values are not read. The voxels come in hash-set order.
/// @note The tree's resolution must equal the grid's; throws gaze::Error (GAZE_ERROR_INVALID_ARGUMENT)
/// otherwise, and for the errors of swept_volume().
SweptVolume naive_swept_volume(const HandModel &hand, const octomap::OcTree &tree, const DenseGrid &grid,
                               const gaze_trajectory_t &trajectory, const SweptVolumeRequest &request);

} // namespace gaze
