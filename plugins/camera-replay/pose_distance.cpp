#include "plugins/camera-replay/pose_distance.h"

#include <algorithm>
#include <cmath>

namespace gaze::camera_replay {

gaze_pose_t normalised(const gaze_pose_t &pose) noexcept {
   const gaze_quat_t &q = pose.orientation;
   const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   return {pose.position, {q.x / n, q.y / n, q.z / n, q.w / n}};
}

PoseDistance pose_distance(const gaze_pose_t &a, const gaze_pose_t &b) noexcept {
   const gaze_pose_t na = normalised(a), nb = normalised(b);
   const gaze_quat_t &p = na.orientation, &q = nb.orientation;
   // r = conj(p) · q; the angle from its vector part and scalar part (atan2 keeps small angles exact,
   // where acos(w) loses half the digits).
   const double w = p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
   const double x = p.w * q.x - p.x * q.w - p.y * q.z + p.z * q.y;
   const double y = p.w * q.y + p.x * q.z - p.y * q.w - p.z * q.x;
   const double z = p.w * q.z - p.x * q.y + p.y * q.x - p.z * q.w;
   PoseDistance d;
   d.position = std::hypot(a.position.x - b.position.x, a.position.y - b.position.y, a.position.z - b.position.z);
   d.angle = 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), std::fabs(w));
   return d;
}

PoseMatch nearest_pose(const std::vector<gaze_pose_t> &recorded, const gaze_pose_t &requested,
                       const PoseTolerance &tolerance) noexcept {
   const double position_scale = std::max(tolerance.position, 1e-12), angle_scale = std::max(tolerance.angle, 1e-12);
   PoseMatch best;
   double best_score = INFINITY;
   for (std::size_t i = 0; i < recorded.size(); ++i) {
      const PoseDistance d = pose_distance(recorded[i], requested);
      const double score = std::max(d.position / position_scale, d.angle / angle_scale);
      if (score < best_score) {
         best_score = score;
         best.index = i;
         best.distance = d;
      }
   }
   best.within = best.distance.position <= tolerance.position && best.distance.angle <= tolerance.angle;
   return best;
}

} // namespace gaze::camera_replay
