#pragma once
/// @file object_from_points.h
/// @brief A physics stand-in for an object known only as a cloud (a planner's Γ): the cells of a
/// regular grid that hold cloud points become solid voxels, merged into boxes (voxel_boxes.h), with
/// the mass spread evenly over them. A shell as thick as a cell, about half a cell proud of the
/// surface on average, and open where the cloud has holes (the unseen underside on a table). The
/// shell's boxes touch the hand only (ConvexPiece::touches_table false); a box "foot" as wide as the
/// cloud's footprint, from the support plane to half a cell above the lowest point, carries it on
/// the table.
///
/// The model follows the resting-pose convention of object_model.h: its frame sits at the centre
/// of the foot's underside, on the support (the lift test reads the rise and the turn there), and
/// `origin` says where that is among the points.

#include "core/objects/object_model.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace gaze {

/// @brief A cloud's stand-in and where it stands.
struct CloudObject {
   ObjectModel object;                               ///< object frame at the foot's underside, centred
   Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< that frame's origin in the points' frame (axes the same)
};

/// @brief The object of the cells of `cell` m (grid lines at multiples of `cell`, so the result
/// does not depend on the points' order) that hold at least `min_points` of `points`, and the foot
/// standing on the plane z = `support` (the table; 0 in the ABI's world frame); the mass
/// properties are those of the shell's boxes at one density (the foot adds none).
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT for an empty id, no points, a point or the support that
/// is not finite, a mass or a cell that is not finite and > 0, min_points 0, a grid of more than 2²⁶ cells, or no
/// cell holding min_points points.
CloudObject object_from_points(const std::vector<Eigen::Vector3d> &points, double support, std::string id, double mass,
                               double cell, size_t min_points = 1);

} // namespace gaze
