#pragma once
/// @file grasp_call.h
/// @brief Calls a grasp synthesizer with its query checked before and every pushed grasp checked as
/// it arrives.

#include "core/plugin/component_instance.h"
#include "core/plugin/owned_grasp.h"

#include <gaze/ext/grasp_synthesizer.h>

#include <vector>

namespace gaze {

/// @brief Plans grasps for `query` and returns them best first, deep-copied. The query is checked
/// first (a cloud with NULL positions and a count, non-finite points; GAZE_ERROR_INVALID_ARGUMENT).
/// Each push is checked (check_grasp, a grasp_type, contact weights summing to 1, a log-likelihood
/// that is not NaN and not higher than the grasp before it, no more than `max_grasps` when it is set);
/// a synthesizer that breaks these is GAZE_ERROR_PLUGIN_FAULT naming the component and the grasp.
std::vector<OwnedGrasp> plan_grasps(const ComponentInstance &synthesizer, const gaze_grasp_query_t &query);

} // namespace gaze
