#pragma once
/// @file feature_cloud.h
/// @brief Cloud points with the features the method uses: position, unit normal, principal
/// curvatures k1 ≥ k2 and the surface frame (surface_frame.h). Built the same way from a training
/// cloud and from the query's Γ, both estimated by the world model (core/perception).

#include "plugins/grasp-oneshot/surface_frame.h"

#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace gaze::oneshot {

/// @brief One point and its features.
struct FeaturePoint {
   Eigen::Vector3d position = Eigen::Vector3d::Zero();
   Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, out of the object (toward the sensor)
   double k1 = 0.0, k2 = 0.0;                          ///< 1/m; 0 when the source had none
   Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  ///< surface frame at the point
   bool from_curvature = false;                        ///< frame x from the k1 direction (else fallback)
};

/// @brief Features of `count` points: positions (3 floats), normals (3 floats, required),
/// curvatures (5 floats k1 k2 dx dy dz, or NULL), each array advancing by its own stride in floats.
/// Points with a non-finite position or a non-finite or zero normal are dropped; non-finite
/// curvatures read as 0 with the fallback frame.
std::vector<FeaturePoint> feature_cloud(const float *positions, size_t position_stride, const float *normals,
                                        size_t normal_stride, const float *curvatures, size_t curvature_stride,
                                        size_t count);

/// @brief The positions as packed x y z floats (for FCL obstacles and clearance).
std::vector<float> packed_positions(const std::vector<FeaturePoint> &cloud);

} // namespace gaze::oneshot
