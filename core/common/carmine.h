#pragma once
/// @file carmine.h
/// @brief The default camera: PrimeSense Carmine 1.09 (SIMULATION.md).

#include <gaze/types.h>

namespace gaze {

/// @brief 640 × 480, fx 583, fy 579, centre (319.5, 239.5), range 0.35–1.4 m.
inline gaze_intrinsics_t carmine_intrinsics() noexcept {
   return gaze_intrinsics_t{640, 480, 583.0, 579.0, 319.5, 239.5, 0.35, 1.4};
}

} // namespace gaze
