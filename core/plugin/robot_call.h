#pragma once
/// @file robot_call.h
/// @brief Calls a robot component with its arguments checked before and its answer checked after.

#include "core/plugin/component_instance.h"

#include <gaze/ext/robot.h>

#include <cstdint>

namespace gaze {

/// @brief Whether the robot can put the camera's optical frame at `camera_pose`. The pose is checked
/// first (GAZE_ERROR_INVALID_ARGUMENT naming it); an answer other than 0 or 1 is GAZE_ERROR_PLUGIN_FAULT
/// naming the component.
bool robot_is_reachable(const ComponentInstance &robot, const gaze_pose_t &camera_pose);

/// @brief Executes `grasp` (checked first with check_grasp) and returns the outcome, checked: a known
/// result, `clean` 0 or 1, finite measurements (NaN allowed: not measured), a NUL-terminated reason.
/// A plugin error is rethrown with the component id; a malformed outcome is GAZE_ERROR_PLUGIN_FAULT.
gaze_grasp_outcome_t robot_execute_grasp(const ComponentInstance &robot, const gaze_grasp_t &grasp, uint64_t seed);

/// @brief "lifted", "dropped", "slipped", "unreachable", "error", or "result-N".
const char *grasp_result_name(gaze_grasp_result_t result) noexcept;

} // namespace gaze
