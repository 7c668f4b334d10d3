#pragma once
/// @file paper_objects.h
/// @brief The paper's 14 test objects, built procedurally (docs/SIMULATION.md, "Objects"): a closed
/// mesh, a compound of convex pieces (hollow objects as rings of thin boxes) and mass properties.
///
/// Seed 0 is the fixed "paper14" parameter set used for reporting; any other seed varies every
/// parameter within its documented spread (±10–15 %) with a splitmix64 stream seeded by the seed and
/// the id, so the same (id, seed) gives a bit-identical model on every run. Parameters, sizes,
/// densities and the reasons for them: docs/objects.md.

#include "core/objects/object_model.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gaze {

/// @brief Masses of the paper objects lie in [kPaperObjectMinMass, kPaperObjectMaxMass] kg: a
/// variation that would leave the range has its density scaled to the nearest bound.
inline constexpr double kPaperObjectMinMass = 0.05;
inline constexpr double kPaperObjectMaxMass = 0.5;

/// @brief The 14 ids in alphabetical order: bowl_small, bucket, chopsticks, coke, cup1, dustpan,
/// glass2, guttering, jug, mrmuscle, mug1, rennie, stand2, toothpaste.
std::vector<std::string> paper_object_ids();

/// @brief Builds object `id` for `seed` (0 = the paper14 set) in its resting pose (object_model.h).
/// [thread-safe] @throws Error GAZE_ERROR_NOT_FOUND naming `id` and listing the known ids.
ObjectModel make_paper_object(const std::string &id, uint64_t seed = 0);

} // namespace gaze
