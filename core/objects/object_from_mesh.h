#pragma once
/// @file object_from_mesh.h
/// @brief An ObjectModel from any triangle mesh (a file from mesh_file.h): the resting pose, the
/// mass properties and a physics approximation, either one convex-hull piece (a convex mesh) or
/// boxes from a voxelisation of the interior.
///
/// Rules (docs/objects.md, "Meshes from files"):
/// - **Resting pose.** The mesh keeps its orientation (its z axis must point up, as it should rest);
///   it is translated so its lowest point is on z = 0 and its footprint is centred (object_model.h).
/// - **Convex mesh** (closed, connected, convex at every edge within 1e-6 × its size): one "hull"
///   piece with all its vertices.
/// - **Otherwise, voxel boxes.** The bounding box is cut into voxels, the finest grid first (32
///   along the longest side, then about 15 % coarser each time). A voxel is solid when the surface
///   passes through its interior (separating-axis test) or its centre lies inside the mesh (winding
///   number along a vertical line), so the boxes cover the whole mesh, thin walls included, and
///   over-estimate it by less than one voxel. Runs of solid voxels merge into boxes (greedy, the
///   best of the six axis orders); the finest grid giving at most `max_boxes` boxes wins. Boxes are
///   named "voxel_00", "voxel_01", ….
/// - **Mass properties.** From the closed mesh at the density that gives `mass`; from the boxes
///   when the mesh is not closed.

#include "core/objects/object_model.h"
#include "core/objects/triangle_mesh.h"

#include <cstddef>
#include <string>

namespace gaze {

/// @brief The default bound on the number of voxel boxes.
inline constexpr size_t kMaxVoxelBoxes = 64;

/// @brief Builds an object from `mesh` (metres) of total `mass` (kg). Degenerate triangles are
/// dropped; a closed mesh wound inward (negative volume) is turned outward.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT for an empty id, a mass that is not finite and > 0, a
/// mesh that fails check_mesh(), has no non-degenerate triangle, or encloses no volume.
ObjectModel object_from_mesh(TriangleMesh mesh, std::string id, double mass, size_t max_boxes = kMaxVoxelBoxes);

} // namespace gaze
