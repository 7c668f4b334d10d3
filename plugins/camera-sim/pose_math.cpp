#include "plugins/camera-sim/pose_math.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gaze::camera_sim {

Rotation rotation_of(const gaze_quat_t &q) noexcept {
   const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   const double x = q.x / n, y = q.y / n, z = q.z / n, w = q.w / n;
   return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
           2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
           2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

std::string pose_problem(const gaze_pose_t &pose, const std::string &what) {
   const double p[3] = {pose.position.x, pose.position.y, pose.position.z};
   const double q[4] = {pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w};
   static const char *const kAxes[4] = {"x", "y", "z", "w"};
   for (int i = 0; i < 3; ++i)
      if (!std::isfinite(p[i])) {
         std::ostringstream os;
         os << what << ".position." << kAxes[i] << ": " << p[i] << " is not finite";
         return os.str();
      }
   for (int i = 0; i < 4; ++i)
      if (!std::isfinite(q[i])) {
         std::ostringstream os;
         os << what << ".orientation." << kAxes[i] << ": " << q[i] << " is not finite";
         return os.str();
      }
   const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
   if (!(std::fabs(norm - 1.0) <= kUnitQuaternionTolerance)) {
      std::ostringstream os;
      os << what << ".orientation: |q| = " << norm << " is not a unit quaternion (x y z w, |q| within "
         << kUnitQuaternionTolerance << " of 1)";
      return os.str();
   }
   return {};
}

void check_pose(const gaze_pose_t &pose, const std::string &what) {
   const std::string problem = pose_problem(pose, what);
   if (!problem.empty()) throw std::invalid_argument(problem);
}

void check_intrinsics(const gaze_intrinsics_t &k) {
   auto refuse = [](const std::string &why) { throw std::invalid_argument("intrinsics: " + why); };
   if (k.width == 0 || k.height == 0 || k.width > 16384 || k.height > 16384)
      refuse("width and height must be within 1..16384, got " + std::to_string(k.width) + " x " + std::to_string(k.height));
   if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0 && k.fy > 0)) refuse("fx and fy must be finite and positive");
   if (!(std::isfinite(k.cx) && std::isfinite(k.cy))) refuse("cx and cy must be finite");
   if (!(std::isfinite(k.min_range) && std::isfinite(k.max_range) && k.min_range >= 0 && k.min_range < k.max_range))
      refuse("the range must satisfy 0 <= min_range < max_range, both finite");
}

} // namespace gaze::camera_sim
