#pragma once
/// @file octree_writer.h
/// @brief Internal to DenseIntegrator: writes one scan's marks into the OcTree of record.

#include "core/mapping/scan_volume.h"

#include <octomap/OcTree.h>

namespace gaze::mapping {

/// @brief Applies the marks of `volume` to `tree`: a hit (`hit` log-odds) to every voxel marked
/// occupied, a miss (`miss`) to every voxel marked free, with updated_log_odds and the clamps.
///
/// Leaf values are exactly those updateNode(key, occupied) gives. It descends once per touched node
/// rather than once per voxel, and a cube whose voxels all get the same update over an unknown or
/// pruned node becomes (or stays) one childless node, which is how OctoMap stores a pruned cube. Inner
/// nodes get the maximum of their children (updateOccupancyChildren) and are pruned when their eight
/// children are equal leaves, as after insertPointCloud with lazy_eval = false.
/// @note [single-writer] The caller is the tree's only writer meanwhile.
void write_marks(octomap::OcTree &tree, const MarkVolume &volume, float hit, float miss, float clamp_min,
                 float clamp_max);

} // namespace gaze::mapping
