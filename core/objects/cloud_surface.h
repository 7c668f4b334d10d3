#pragma once
/// @file cloud_surface.h
/// @brief A noisy cloud's points settled onto the surface they sample, for building a stand-in of
/// the object from them (object_from_points.h): a depth camera's points scatter a few millimetres
/// about the surface (the simulated Carmine's ±4 mm on a box's top at 0.6 m), and a grid of cells
/// would take the outermost as the surface, a cell or more proud of it.

#include <Eigen/Core>

#include <vector>

namespace gaze {

/// @brief Each of `points` moved along its normal onto the plane through the mean of its neighbours
/// (within `radius` m across its normal and along it) whose normals agree with its own (angle under
/// 45°, so the two sides of a thin wall and the faces at an edge stay apart), then `inset` m against its normal (into the object:
/// the normals point out of it). `normals` need not be unit; a point whose normal is zero stays
/// where it is. radius 0 only insets.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT when the counts differ, a point or a normal is not
/// finite, or radius or inset is not finite or is negative.
std::vector<Eigen::Vector3d> settle_on_surface(const std::vector<Eigen::Vector3d> &points,
                                               const std::vector<Eigen::Vector3d> &normals, double radius,
                                               double inset);

} // namespace gaze
