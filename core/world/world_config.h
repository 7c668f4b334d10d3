#pragma once
/// @file world_config.h
/// @brief The world model's parameters, from JSON with every key checked.

#include "core/perception/perception_config.h"
#include "core/world/occupancy_math.h"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <string>

namespace gaze {

/// @brief Everything a World is built from. The defaults are SPEC.md's (2.5 mm voxels, OctoMap's
/// sensor model) and a tabletop workspace around the origin.
struct WorldConfig {
   double resolution = 0.0025;                         ///< voxel edge, metres (Λ: 0.0025 m)
   std::array<double, 3> workspace_min{-0.25, -0.25, -0.02};  ///< the dense mirror's box, metres
   std::array<double, 3> workspace_max{0.25, 0.25, 0.38};
   SensorModel sensor;                                 ///< OctoMap's inverse sensor model
   double max_range = -1.0;                            ///< metres; rays beyond mark free space only; < 0: none
   CollisionParameters collision;                      ///< SPEC.md gap 8
   double contact_radius = kDefaultContactRadius;      ///< metres: Λ_c leaves out voxels this near a final contact
   std::string hand;                                   ///< gaze.hand/1 file for swept volumes; empty: no hand
   PerceptionConfig perception;                        ///< table, cluster, merge, normals
};

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming the field: resolution ≤ 0 or NaN, a workspace
/// box that is empty, not finite or outside OctoMap's key range at this resolution, a bad sensor model,
/// a negative or non-finite contact radius. (The hand file is read, and checked, by World.)
void check_world_config(const WorldConfig &config);

/// @brief Reads a config; absent keys keep their defaults. Unknown keys, wrong types and values out of
/// range are GAZE_ERROR_CONFIG naming the key path ("world.sensor.prob_hit").
WorldConfig world_config_from_json(const nlohmann::json &json);

/// @brief Every setting, as world_config_from_json reads it back.
nlohmann::json world_config_to_json(const WorldConfig &config);

} // namespace gaze
