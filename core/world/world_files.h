#pragma once
/// @file world_files.h
/// @brief Saving the world model: Λ as .ot (checkpoint) or .bt (viewing), Γ as PCD or PLY.

#include "core/world/world.h"

#include <string>

namespace gaze {

/// @brief Writes by the file's extension: `.ot` the OctoMap checkpoint, `.bt` its max-likelihood view
/// (writeBinaryConst semantics; the map is not changed), `.pcd` (binary, VIEWPOINT = the first view's
/// sensor origin) or `.ply` (binary little-endian) Γ with normals. Atomic: a reader never sees a half
/// file. Throws GAZE_ERROR_INVALID_ARGUMENT for another extension and GAZE_ERROR_IO naming the file.
void save_world_file(const World &world, const std::string &path);

} // namespace gaze
