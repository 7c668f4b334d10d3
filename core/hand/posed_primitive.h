#pragma once
/// @file posed_primitive.h
/// @brief A collision primitive posed in the world, in the form the voxel loops use: centre, rotation
/// and squared sizes taken once, the membership test of a point, and its bounding box.
///
/// The membership rule of the swept volume Λ_c (docs/hand-and-swept-volume.md): a voxel is touched
/// by a primitive when its centre lies inside the primitive (boundary included, no inflation). Every
/// implementation (the fast one and the naive reference) decides membership with contains() on the
/// same PosedPrimitive, so their sets agree bit for bit.

#include <gaze/types.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gaze {

/// @brief A sphere, capsule or box in the world frame.
struct PosedPrimitive {
   gaze_primitive_shape_t shape = GAZE_PRIMITIVE_SPHERE;
   uint32_t link = 0;
   double centre[3] = {0, 0, 0};
   double rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< row-major; column i is local axis i in the world
   double size[3] = {0, 0, 0};                         ///< as gaze_primitive_t::size
   double radius_squared = 0.0;                        ///< sphere, capsule

   /// @brief From a primitive frame → world and the ABI sizes.
   static PosedPrimitive make(gaze_primitive_shape_t shape, uint32_t link, const Eigen::Isometry3d &pose,
                              const double *sizes) noexcept {
      PosedPrimitive p;
      p.shape = shape;
      p.link = link;
      for (int i = 0; i < 3; ++i) {
         p.centre[i] = pose.translation()[i];
         p.size[i] = sizes[i];
         for (int j = 0; j < 3; ++j) p.rotation[3 * i + j] = pose.linear()(i, j);
      }
      p.radius_squared = sizes[0] * sizes[0];
      return p;
   }

   /// @brief Local axis `i` (a column of the rotation), component `c`.
   double axis(int i, int c) const noexcept { return rotation[3 * c + i]; }

   /// @brief Sphere: squared distance of (x, y, z) from the centre; capsule: from the axis segment.
   double core_distance_squared(double x, double y, double z) const noexcept {
      const double dx = x - centre[0], dy = y - centre[1], dz = z - centre[2];
      if (shape == GAZE_PRIMITIVE_SPHERE) return dx * dx + dy * dy + dz * dz;
      const double ax = rotation[2], ay = rotation[5], az = rotation[8];  // local z
      const double t = std::clamp(dx * ax + dy * ay + dz * az, -size[1], size[1]);
      const double ex = dx - t * ax, ey = dy - t * ay, ez = dz - t * az;
      return ex * ex + ey * ey + ez * ez;
   }

   /// @brief Box: the point's coordinate along local axis `i`.
   double box_coordinate(int i, double x, double y, double z) const noexcept {
      return (x - centre[0]) * rotation[i] + (y - centre[1]) * rotation[3 + i] + (z - centre[2]) * rotation[6 + i];
   }

   /// @brief Whether the point (x, y, z) lies inside (boundary included): the membership rule.
   bool contains(double x, double y, double z) const noexcept {
      if (shape != GAZE_PRIMITIVE_BOX) return core_distance_squared(x, y, z) <= radius_squared;
      for (int i = 0; i < 3; ++i)
         if (std::fabs(box_coordinate(i, x, y, z)) > size[i]) return false;
      return true;
   }

   /// @brief Half-width of the axis-aligned bounding box along world axis `c` (not inflated).
   double half_width(int c) const noexcept {
      switch (shape) {
      case GAZE_PRIMITIVE_SPHERE: return size[0];
      case GAZE_PRIMITIVE_CAPSULE: return size[1] * std::fabs(rotation[3 * c + 2]) + size[0];
      default:
         return size[0] * std::fabs(rotation[3 * c]) + size[1] * std::fabs(rotation[3 * c + 1]) +
                size[2] * std::fabs(rotation[3 * c + 2]);
      }
   }

   /// @brief The largest distance of a point of the primitive from its centre.
   double extent() const noexcept {
      switch (shape) {
      case GAZE_PRIMITIVE_SPHERE: return size[0];
      case GAZE_PRIMITIVE_CAPSULE: return size[0] + size[1];
      default: return std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]);
      }
   }
};

} // namespace gaze
