#pragma once
/// @file scene_json.h
/// @brief The checks every key of a scene goes through: each refusal is a gaze::Error
/// (GAZE_ERROR_CONFIG) whose message starts with the key path ("scene.object.pose.position[1]: ...").

#include <gaze/types.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace gaze::scene_json {

/// @brief Throws GAZE_ERROR_CONFIG "<path>: <what>".
[[noreturn]] void refuse(const std::string &path, const std::string &what);

/// @brief Refuses a value that is not a JSON object.
void require_object(const nlohmann::json &value, const std::string &path);

/// @brief Refuses every key of `object` not in the NULL-terminated `known`, listing them.
void refuse_unknown_keys(const nlohmann::json &object, const char *const *known, const std::string &path);

/// @brief "a, b, c" of a NULL-terminated list.
std::string list_text(const char *const *names);

/// @brief Whether `key` is in the NULL-terminated `names`.
bool listed(const char *const *names, const std::string &key);

double finite_number(const nlohmann::json &value, const std::string &path);
double positive_number(const nlohmann::json &value, const std::string &path);
/// @brief A finite number in [lo, hi].
double number_in(const nlohmann::json &value, double lo, double hi, const std::string &path);
bool boolean(const nlohmann::json &value, const std::string &path);
uint64_t unsigned_integer(const nlohmann::json &value, const std::string &path);
/// @brief A non-empty string.
std::string text(const nlohmann::json &value, const std::string &what, const std::string &path);

/// @brief A JSON array of exactly `n` finite numbers.
std::vector<double> number_array(const nlohmann::json &value, size_t n, const std::string &path);

/// @brief {"position": [x, y, z], "orientation": [x, y, z, w]} (each optional: origin, identity);
/// refuses non-finite numbers and |q| further than 1e-3 from 1, then normalises q.
gaze_pose_t parse_pose(const nlohmann::json &pose, const std::string &path);

} // namespace gaze::scene_json
