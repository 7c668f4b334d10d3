#pragma once
/// @file ray_camera.h
/// @brief The ray image of a view: the camera's frustum sampled at W × H rays, one through each
/// ray-pixel centre, each ending at depth max_range.

#include <gaze/types.h>

#include <array>
#include <cstdint>

namespace gaze {

/// @brief A ray segment as OctoMap takes it (octomap::point3d is float): both the fast traversal and
/// the naive reference trace exactly these float end points, so they walk the same voxels.
struct RaySegment {
   std::array<float, 3> origin;
   std::array<float, 3> end;
};

/// @brief A camera resampled to a W × H ray image.
///
/// The ray image covers the same frustum as the camera: fx' = fx · W / width, fy' = fy · H / height,
/// and the principal point maps with pixel centres at integer coordinates:
/// cx' = (cx + 0.5) · W / width − 0.5 (likewise cy'). Ray (col, row) leaves the optical centre along
/// ((col − cx') / fx', (row − cy') / fy', 1) in the optical frame (z forward, x right, y down) and ends
/// where its depth along the optical axis is max_range.
class RayCamera {
public:
   /// @brief Throws gaze::Error (GAZE_ERROR_INVALID_ARGUMENT) for a zero ray image, non-positive or
   /// non-finite focal lengths or range, or a quaternion whose norm is further than 1e-3 from 1.
   RayCamera(const gaze_intrinsics_t &intrinsics, const gaze_pose_t &pose, uint32_t width, uint32_t height);

   uint32_t width() const noexcept { return width_; }
   uint32_t height() const noexcept { return height_; }
   double fx() const noexcept { return fx_; }
   double fy() const noexcept { return fy_; }
   double cx() const noexcept { return cx_; }
   double cy() const noexcept { return cy_; }
   double max_range() const noexcept { return max_range_; }
   /// @brief Optical centre, world frame.
   const std::array<double, 3> &position() const noexcept { return position_; }
   /// @brief Rotation optical frame → world, row-major.
   const std::array<double, 9> &rotation() const noexcept { return rotation_; }

   /// @brief The ray through the centre of ray-pixel (col, row).
   RaySegment ray(uint32_t col, uint32_t row) const noexcept {
      const double dx = (static_cast<double>(col) - cx_) / fx_;
      const double dy = (static_cast<double>(row) - cy_) / fy_;
      RaySegment s;
      for (int a = 0; a < 3; ++a) {
         const double d = rotation_[3 * a] * dx + rotation_[3 * a + 1] * dy + rotation_[3 * a + 2];
         s.origin[a] = static_cast<float>(position_[a]);
         s.end[a] = static_cast<float>(position_[a] + d * max_range_);
      }
      return s;
   }

   /// @brief A world point in the optical frame.
   std::array<double, 3> to_camera(const std::array<double, 3> &world) const noexcept {
      const double px = world[0] - position_[0], py = world[1] - position_[1], pz = world[2] - position_[2];
      return {rotation_[0] * px + rotation_[3] * py + rotation_[6] * pz, rotation_[1] * px + rotation_[4] * py + rotation_[7] * pz,
              rotation_[2] * px + rotation_[5] * py + rotation_[8] * pz};
   }

private:
   uint32_t width_, height_;
   double fx_, fy_, cx_, cy_, max_range_;
   std::array<double, 3> position_;
   std::array<double, 9> rotation_;
};

} // namespace gaze
