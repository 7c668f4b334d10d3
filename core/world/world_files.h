#pragma once
/// @file world_files.h
/// @brief Saving the world model: Λ as .ot (checkpoint) or .bt (viewing), Γ as PCD or PLY.

#include "core/world/world.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace gaze {

/// @brief Writes by the file's extension: `.ot` the OctoMap checkpoint, `.bt` its max-likelihood view
/// (writeBinaryConst semantics; the map is not changed), `.pcd` (binary, VIEWPOINT = the first view's
/// sensor origin) or `.ply` (binary little-endian) Γ with normals. Atomic: a reader never sees a half
/// file. Throws GAZE_ERROR_INVALID_ARGUMENT for another extension and GAZE_ERROR_IO naming the file.
void save_world_file(const World &world, const std::string &path);

/// @brief What loading a file changed.
struct WorldLoadReport {
   std::string path;
   std::string kind;              ///< "map" (.ot / .bt) or "object_cloud" (.pcd / .ply)
   uint64_t nodes = 0;            ///< map: nodes in the file
   uint64_t mirrored_voxels = 0;  ///< map: voxels of the workspace mirror the file set
   uint64_t file_points = 0;      ///< object cloud: points in the file (non-finite ones included)
   SegmentationReport object;     ///< object cloud: the merge into the new Γ
};

/// @brief The report as JSON, for logs and records.
nlohmann::json world_load_report_to_json(const WorldLoadReport &report);

/// @brief Loads by the file's extension, each only after our own bounded validation (core/io):
/// `.ot` / `.bt` replace Λ (resolution must match the world's; the mirror is rebuilt from the tree;
/// `.bt` voxels carry the clamping bounds); `.pcd` / `.ply` replace Γ by the file's points as one
/// view from its viewpoint (normals and curvatures re-estimated). A failure changes nothing.
/// @throws Error GAZE_ERROR_NOT_FOUND / GAZE_ERROR_IO naming the file and the byte or line,
/// GAZE_ERROR_INVALID_ARGUMENT for another extension or a resolution mismatch.
WorldLoadReport load_world_file(World &world, const std::string &path);

} // namespace gaze
