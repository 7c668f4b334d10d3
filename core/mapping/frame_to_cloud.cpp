#include "core/mapping/frame_to_cloud.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

namespace gaze {

Scan scan_from_depth_frame(const gaze_depth_frame_t &frame) {
   const gaze_intrinsics_t &k = frame.intrinsics;
   check_intrinsics(k, "frame.intrinsics");
   check_pose(frame.camera_pose, "frame.camera_pose");
   if (frame.depth == nullptr) fail(GAZE_ERROR_INVALID_ARGUMENT, "frame.depth is NULL");
   if (frame.row_stride < static_cast<uint64_t>(k.width) * sizeof(float) || frame.row_stride % sizeof(float) != 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "frame.row_stride " + std::to_string(frame.row_stride) +
                                           " must be a multiple of 4 and at least width * 4 = " +
                                           std::to_string(static_cast<uint64_t>(k.width) * sizeof(float)));

   if (static_cast<uint64_t>(k.width) * k.height > static_cast<uint64_t>(INT32_MAX))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "frame.intrinsics: image of " + std::to_string(k.width) + "x" +
                                           std::to_string(k.height) + " pixels is too large");
   const gaze_quat_t &q = frame.camera_pose.orientation;
   const Eigen::Matrix3d rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
   const Eigen::Vector3d position(frame.camera_pose.position.x, frame.camera_pose.position.y,
                                  frame.camera_pose.position.z);

   Scan scan;
   scan.origin = {static_cast<float>(position.x()), static_cast<float>(position.y()), static_cast<float>(position.z())};
   scan.points.reserve(static_cast<size_t>(k.width) * k.height);
   ScanCamera camera;
   camera.intrinsics = k;
   for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) camera.rotation[3 * r + c] = rotation(r, c);
   camera.point_of_pixel.assign(static_cast<size_t>(k.width) * k.height, -1);
   const size_t row_floats = frame.row_stride / sizeof(float);
   const double inv_fx = 1.0 / k.fx, inv_fy = 1.0 / k.fy;
   // Compared as floats, the depth's type: a pixel at the limit reads e.g. 0.35f, just below 0.35.
   const float min_range = static_cast<float>(k.min_range), max_range = static_cast<float>(k.max_range);
   // Emitted in tiles of kTile × kTile pixels: neighbouring rays cross the same voxels, so tracing them
   // one after the other keeps those voxels in cache (it cut the integrator's ray pass by a third).
   constexpr uint32_t kTile = 8;
   for (uint32_t tile_row = 0; tile_row < k.height; tile_row += kTile)
      for (uint32_t tile_col = 0; tile_col < k.width; tile_col += kTile)
         for (uint32_t row = tile_row; row < std::min(k.height, tile_row + kTile); ++row) {
            const float *depth_row = frame.depth + row * row_floats;
            const double ray_y = (row - k.cy) * inv_fy;
            for (uint32_t col = tile_col; col < std::min(k.width, tile_col + kTile); ++col) {
               const float z = depth_row[col];
               // NaN fails both comparisons; 0 is invalid by the frame's contract even when min_range is 0.
               if (!(z >= min_range && z <= max_range) || z == 0.0f) {
                  ++scan.dropped;
                  continue;
               }
               const Eigen::Vector3d world =
                   rotation * Eigen::Vector3d((col - k.cx) * inv_fx * z, ray_y * z, static_cast<double>(z)) + position;
               camera.point_of_pixel[static_cast<size_t>(row) * k.width + col] = static_cast<int32_t>(scan.points.size());
               scan.points.push_back(
                   {static_cast<float>(world.x()), static_cast<float>(world.y()), static_cast<float>(world.z())});
            }
         }
   scan.camera = std::move(camera);
   return scan;
}

Scan scan_from_cloud(const gaze_cloud_t &cloud) {
   const gaze_vec3_t &o = cloud.sensor_origin;
   if (!(std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.z)))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud.sensor_origin is not finite");
   if (cloud.count > 0 && cloud.positions == nullptr)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud.positions is NULL with count " + std::to_string(cloud.count));
   if (cloud.count > 0 && cloud.stride < 3 * sizeof(float))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud.stride " + std::to_string(cloud.stride) + " is below 3 floats (12 bytes)");

   Scan scan;
   scan.origin = {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z)};
   scan.points.reserve(cloud.count);
   const char *base = reinterpret_cast<const char *>(cloud.positions);
   for (uint64_t i = 0; i < cloud.count; ++i) {
      std::array<float, 3> p;
      std::memcpy(p.data(), base + i * cloud.stride, sizeof(p));  // the stride need not keep floats aligned
      if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) scan.points.push_back(p);
      else ++scan.dropped;
   }
   return scan;
}

} // namespace gaze
