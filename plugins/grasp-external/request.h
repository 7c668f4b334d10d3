#pragma once
/// @file request.h
/// @brief The request of protocol gaze.grasp-external/1 (docs/grasp-external.md): the query, the
/// cloud Γ and the hand, as one JSON document for the planner's stdin.

#include "plugins/grasp-external/hand_shape.h"

#include <gaze/sdk/cloud.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace gaze::external {

/// @brief The protocol's name, in every request and response.
inline constexpr const char *kProtocol = "gaze.grasp-external/1";

/// @brief What one request carries besides the cloud and the hand.
struct RequestHeader {
   uint64_t seed = 0;
   uint32_t max_grasps = 0;
   double time_limit = 0.0;  ///< seconds the planner has, from its start
};

/// @brief The request as JSON text. Cloud values are written as the shortest decimals that read
/// back to the same floats; `hand` is the hand file's JSON as it is.
std::string write_request(const RequestHeader &header, const sdk::CloudCopy &cloud, const nlohmann::json &hand,
                          const HandShape &shape);

} // namespace gaze::external
