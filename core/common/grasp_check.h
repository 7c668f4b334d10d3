#pragma once
/// @file grasp_check.h
/// @brief Argument checks for grasps, trajectories and contacts.

#include <gaze/types.h>

#include <string>

namespace gaze {

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what` and the element: NULL with a count, an empty
/// trajectory, a non-finite waypoint or joint, a negative or non-finite contact weight, a contact or
/// link normal that is not a finite unit vector.
void check_grasp(const gaze_grasp_t &grasp, const std::string &what);

} // namespace gaze
