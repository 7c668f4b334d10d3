#pragma once
/// @file can_cloud.h
/// @brief What a camera sees of a can standing on the table at the origin: its side and its lid,
/// sampled every `spacing` metres (never the underside). A Γ for the lift check's tests and bench
/// (the same can side_grasp.h grasps) and the fingertip planner's tests.

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace gaze::sim {

/// @brief The points and, beside them, their normals out of the can (radial on the side, up on the lid).
inline void can_cloud(double radius, double height, double spacing, std::vector<Eigen::Vector3d> &points,
                      std::vector<Eigen::Vector3d> &normals) {
   const int around = static_cast<int>(std::ceil(2 * M_PI * radius / spacing));
   const int up = static_cast<int>(std::ceil(height / spacing));
   for (int k = 0; k <= up; ++k)
      for (int a = 0; a < around; ++a) {
         const double t = 2 * M_PI * a / around;
         points.emplace_back(radius * std::cos(t), radius * std::sin(t), height * k / up);
         normals.emplace_back(std::cos(t), std::sin(t), 0.0);
      }
   for (double x = -radius; x <= radius; x += spacing)
      for (double y = -radius; y <= radius; y += spacing)
         if (x * x + y * y < radius * radius) {
            points.emplace_back(x, y, height);
            normals.emplace_back(0.0, 0.0, 1.0);
         }
}

inline std::vector<Eigen::Vector3d> can_cloud(double radius, double height, double spacing) {
   std::vector<Eigen::Vector3d> points, normals;
   can_cloud(radius, height, spacing, points, normals);
   return points;
}

} // namespace gaze::sim
