#pragma once
/// @file hand_shape.h
/// @brief What the protocol needs to know of the hand: its counts and its joint limits.

#include "core/hand/hand_model.h"

#include <cstdint>
#include <string>

namespace gaze::external {

/// @brief The hand a request describes and a response is checked against.
struct HandShape {
   std::string name;
   uint32_t joint_count = 0;
   uint32_t link_count = 0;
   const HandModel *model = nullptr;  ///< for the joint limits; the same counts as above
};

} // namespace gaze::external
