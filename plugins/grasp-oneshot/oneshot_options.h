#pragma once
/// @file oneshot_options.h
/// @brief The component's config (docs/grasping.md): the profile (`fast`, `paper`) sets the counts,
/// each count and every weight or bandwidth can be given on its own.

#include "plugins/grasp-oneshot/planner.h"

#include <gaze/component.h>

#include <nlohmann/json_fwd.hpp>

#include <cstddef>

namespace gaze::oneshot {

/// @brief The counts of a profile: "fast" (tests, the quick experiment) or "paper" (Kopicki's scale).
/// @throws Error GAZE_ERROR_CONFIG for another name.
PlannerOptions profile_options(const std::string &profile);

/// @brief The params of gaze.grasp.oneshot (every key the config may carry).
const gaze_param_descriptor_t *oneshot_params(size_t *count) noexcept;

/// @brief The options of a config as the host hands it over (every param present, defaults filled).
/// A count of 0 keeps the profile's. @throws Error GAZE_ERROR_CONFIG naming the key.
PlannerOptions planner_options(const nlohmann::json &config);

} // namespace gaze::oneshot
