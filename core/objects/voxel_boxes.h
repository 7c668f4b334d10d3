#pragma once
/// @file voxel_boxes.h
/// @brief Solid voxels of a regular grid merged into as few box pieces as a greedy merge finds: the
/// physics approximation of a shape MuJoCo cannot take as one convex hull (a mesh that is not
/// convex, object_from_mesh.h; a cloud's occupied cells, object_from_points.h).

#include "core/objects/object_model.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace gaze {

/// @brief A regular grid of voxels, each solid or not.
struct VoxelGrid {
   Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< the corner of voxel (0, 0, 0)
   Eigen::Vector3d cell = Eigen::Vector3d::Zero();    ///< a voxel's edge lengths
   std::array<int, 3> counts{};                       ///< voxels along x, y, z
   std::vector<char> solid;                           ///< x fastest, then y, then z; non-zero = solid

   /// @brief The index of voxel (i, j, k) in `solid`.
   size_t index(int i, int j, int k) const noexcept {
      return static_cast<size_t>(i) + static_cast<size_t>(counts[0]) * (static_cast<size_t>(j) + static_cast<size_t>(counts[1]) * static_cast<size_t>(k));
   }
};

/// @brief Box pieces covering exactly the solid voxels: runs of solid voxels grow into boxes (along
/// one axis, then the second, then the third), the fewest boxes of the six axis orders. Pieces are
/// named "voxel_00", "voxel_01", … and placed in the grid's frame. Empty when no voxel is solid.
std::vector<ConvexPiece> voxel_box_pieces(const VoxelGrid &grid);

} // namespace gaze
