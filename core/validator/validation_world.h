#pragma once
/// @file validation_world.h
/// @brief The world model the utility checks hand to utilities: a can on a table seen from two
/// sides, so that utilities which query the host's world (visible sets, occupancy, Γ) are scored on
/// a real map instead of being skipped.

#include "core/world/world.h"

#include <string>

namespace gaze::validator {

/// @brief The hand file the world is built with and the grasping checks use: set by `--hand` before
/// the first validation_world() call; "" means default_validation_hand().
void set_validation_hand(const std::string &path);
/// @brief The hand chosen: the `--hand` file, else default_validation_hand(), "" when there is none.
const std::string &validation_hand();
/// @brief The shipped DLR-HIT II-like hand: GAZE_DATA_PATH's hands/, the install's share/gaze/hands
/// beside this executable's bin/, or the source tree it was built from; "" when none exists.
std::string default_validation_hand();

/// @brief Built once per process (1 cm voxels over a 0.5 m box around the object centre; a can of
/// radius 4 cm and height 12 cm at the origin; two analytic views from 0.5 m; the hand of validation_hand() when there is one). [thread-safe]
const World &validation_world();

} // namespace gaze::validator
