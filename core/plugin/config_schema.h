#pragma once
/// @file config_schema.h
/// @brief Checks a component's JSON config against the params its descriptor declares.

#include <gaze/component.h>

#include <nlohmann/json.hpp>

#include <string>

namespace gaze {

/// @brief Parses `config_json` (NULL or "" mean "{}"), refuses unknown keys, wrong types and values
/// out of range with GAZE_ERROR_CONFIG naming the component and the key, and returns the config with
/// every absent key set to its declared default.
nlohmann::json effective_config(const gaze_component_descriptor_t &descriptor, const char *config_json);

/// @brief The descriptor's params as a JSON array of {name, type, default, min, max, choices, description}.
nlohmann::json params_as_json(const gaze_component_descriptor_t &descriptor);

/// @brief Throws GAZE_ERROR_PLUGIN_FAULT when a param descriptor is malformed (no name, duplicate,
/// unparsable or out-of-range default, empty range).
void check_param_descriptors(const gaze_component_descriptor_t &descriptor);

/// @brief "number", "integer", "boolean", "string", "json".
const char *param_type_name(gaze_param_type_t type) noexcept;

} // namespace gaze
