#pragma once
/// @file camera_sim_test_support.h
/// @brief Scenes and camera poses with known answers for the simulated camera's tests.

#include "core/common/carmine.h"
#include "plugins/camera-sim/scene.h"
#include "plugins/camera-sim/shapes.h"

#include <gaze/types.h>

#include <array>
#include <cmath>

namespace gaze::camera_sim::test {

/// The camera at the world origin with the optical frame equal to the world frame (looking along +z).
inline gaze_pose_t origin_pose() { return {{0, 0, 0}, {0, 0, 0, 1}}; }

/// A square plane z = `z` spanning x, y ∈ [−half, half] (two triangles, normal −z).
inline TriangleMesh wall_mesh(double z, double half = 5.0) {
   TriangleMesh m;
   const float h = static_cast<float>(half), zf = static_cast<float>(z);
   m.vertices = {-h, -h, zf, h, -h, zf, h, h, zf, -h, h, zf};
   m.triangles = {0, 2, 1, 0, 3, 2};
   return m;
}

inline SceneMesh scene_mesh(TriangleMesh mesh, bool transparent = false, gaze_pose_t pose = origin_pose()) {
   SceneMesh m;
   m.mesh = std::move(mesh);
   m.pose = pose;
   m.transparent = transparent;
   return m;
}

/// A scene without the table.
inline SceneDescription bare_scene() {
   SceneDescription s;
   s.table.enabled = false;
   return s;
}

/// The unit quaternion (x y z w) of the rotation with columns x, y, z.
inline gaze_quat_t quaternion_of_columns(const std::array<double, 3> &x, const std::array<double, 3> &y,
                                         const std::array<double, 3> &z) {
   const double m00 = x[0], m11 = y[1], m22 = z[2];
   const double trace = m00 + m11 + m22;
   gaze_quat_t q;
   if (trace > 0) {
      const double s = 2 * std::sqrt(1 + trace);
      q = {(y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s, 0.25 * s};
   } else if (m00 > m11 && m00 > m22) {
      const double s = 2 * std::sqrt(1 + m00 - m11 - m22);
      q = {0.25 * s, (y[0] + x[1]) / s, (z[0] + x[2]) / s, (y[2] - z[1]) / s};
   } else if (m11 > m22) {
      const double s = 2 * std::sqrt(1 + m11 - m00 - m22);
      q = {(y[0] + x[1]) / s, 0.25 * s, (z[1] + y[2]) / s, (z[0] - x[2]) / s};
   } else {
      const double s = 2 * std::sqrt(1 + m22 - m00 - m11);
      q = {(z[0] + x[2]) / s, (z[1] + y[2]) / s, 0.25 * s, (x[1] - y[0]) / s};
   }
   const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
   return {q.x / n, q.y / n, q.z / n, q.w / n};
}

/// The optical frame at `eye` looking at `target`, image x to the right of world up (+z), y down.
inline gaze_pose_t look_at(const std::array<double, 3> &eye, const std::array<double, 3> &target) {
   auto normalised = [](std::array<double, 3> v) {
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      return std::array<double, 3>{v[0] / n, v[1] / n, v[2] / n};
   };
   auto cross = [](const std::array<double, 3> &a, const std::array<double, 3> &b) {
      return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
   };
   const auto z = normalised({target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]});
   const auto x = normalised(cross(z, {0, 0, 1}));
   const auto y = cross(z, x);
   return {{eye[0], eye[1], eye[2]}, quaternion_of_columns(x, y, z)};
}

/// The pose rotating by `angle` about the axis (ax, ay, az) (unit), at the origin.
inline gaze_pose_t rotation_pose(double ax, double ay, double az, double angle, gaze_vec3_t position = {0, 0, 0}) {
   const double s = std::sin(angle / 2);
   return {position, {ax * s, ay * s, az * s, std::cos(angle / 2)}};
}

/// x/z and y/z of the ray through pixel (col, row) of `k`.
inline std::array<double, 2> ray_slope(const gaze_intrinsics_t &k, double col, double row) {
   return {(col - k.cx) / k.fx, (row - k.cy) / k.fy};
}

} // namespace gaze::camera_sim::test
