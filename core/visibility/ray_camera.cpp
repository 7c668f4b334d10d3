#include "core/visibility/ray_camera.h"

#include "core/common/error.h"

#include <cmath>
#include <string>

namespace gaze {

RayCamera::RayCamera(const gaze_intrinsics_t &in, const gaze_pose_t &pose, uint32_t width, uint32_t height)
    : width_(width), height_(height) {
   if (width == 0 || height == 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "ray image of " + std::to_string(width) + " x " + std::to_string(height) +
                                            " rays: both sides must be at least 1");
   if (in.width == 0 || in.height == 0 || !(in.fx > 0) || !(in.fy > 0) || !std::isfinite(in.fx) || !std::isfinite(in.fy) ||
       !std::isfinite(in.cx) || !std::isfinite(in.cy))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "camera intrinsics: need width, height >= 1 and finite fx, fy > 0, cx, cy");
   if (!(in.max_range > 0) || !std::isfinite(in.max_range))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "camera intrinsics: max_range " + std::to_string(in.max_range) +
                                            " must be finite and > 0");
   const double sx = static_cast<double>(width) / in.width, sy = static_cast<double>(height) / in.height;
   fx_ = in.fx * sx;
   fy_ = in.fy * sy;
   cx_ = (in.cx + 0.5) * sx - 0.5;
   cy_ = (in.cy + 0.5) * sy - 0.5;
   max_range_ = in.max_range;

   const gaze_vec3_t &p = pose.position;
   if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "camera pose: position is not finite");
   position_ = {p.x, p.y, p.z};
   const gaze_quat_t &q = pose.orientation;
   const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   if (!(std::fabs(norm - 1.0) <= 1e-3))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "camera pose: quaternion norm " + std::to_string(norm) + " is not within 1e-3 of 1");
   const double x = q.x / norm, y = q.y / norm, z = q.z / norm, w = q.w / norm;
   rotation_ = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
                2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

} // namespace gaze
