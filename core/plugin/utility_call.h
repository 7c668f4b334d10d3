#pragma once
/// @file utility_call.h
/// @brief Calls a utility component with its arguments checked before and its scores checked after.

#include "core/plugin/component_instance.h"

#include <gaze/ext/utility.h>

namespace gaze {

/// @brief Checks `query` (throws GAZE_ERROR_INVALID_ARGUMENT naming the field), calls the utility and
/// checks its answer: a plugin error is rethrown with the component id; a wrong count or a missing,
/// NaN or infinite score is GAZE_ERROR_PLUGIN_FAULT naming the component id, the view and the value.
/// `scores` holds `capacity` ≥ query.view_count entries.
void evaluate_utility(const ComponentInstance &utility, const gaze_utility_query_t &query, double *scores,
                      uint32_t capacity);

/// @brief The argument checks of evaluate_utility alone, for callers that build queries.
void check_utility_query(const gaze_utility_query_t &query);

} // namespace gaze
