#pragma once
/// @file validation_world.h
/// @brief The world model the utility checks hand to utilities: a can on a table seen from two
/// sides, so that utilities which query the host's world (visible sets, occupancy, Γ) are scored on
/// a real map instead of being skipped.

#include "core/world/world.h"

namespace gaze::validator {

/// @brief Built once per process (1 cm voxels over a 0.5 m box around the object centre; a can of
/// radius 4 cm and height 12 cm at the origin; two analytic views from 0.5 m). [thread-safe]
const World &validation_world();

} // namespace gaze::validator
