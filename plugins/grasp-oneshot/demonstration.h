#pragma once
/// @file demonstration.h
/// @brief A scripted demonstration file ("gaze.grasp-demo/1", docs/grasping.md): a convex training
/// shape (cylinder or box) standing on the table at the origin, the sensor origins it is seen from,
/// and the demonstrated approach (pre-grasp → grasp). The training cloud is made the way Γ is at
/// query time: points sampled on the shape's surface that face each sensor origin, integrated view
/// by view into a World (core/world), whose perception estimates the normals and curvatures.

#include "plugins/grasp-oneshot/feature_cloud.h"
#include "plugins/grasp-oneshot/learn.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace gaze::oneshot {

/// @brief The parsed demonstration file.
struct DemonstrationFile {
   Demonstration demonstration;
   std::string shape;                    ///< "cylinder" or "box"
   double radius = 0.0, height = 0.0;    ///< cylinder
   Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box edge lengths (its base on z = 0)
   std::vector<Eigen::Vector3d> views;   ///< sensor origins
   double spacing = 0.002;               ///< surface sample spacing, metres
   LearningParameters parameters;
};

/// @brief Parses a demonstration. @throws Error GAZE_ERROR_CONFIG naming `source` and the key.
DemonstrationFile demonstration_from_json(const nlohmann::json &json, const std::string &source);
/// @brief Reads a demonstration file (GAZE_ERROR_NOT_FOUND / GAZE_ERROR_IO / GAZE_ERROR_CONFIG naming the path).
DemonstrationFile load_demonstration(const std::string &path);

/// @brief The training cloud of the demonstration (features estimated by a World's perception).
std::vector<FeaturePoint> training_cloud(const DemonstrationFile &demo);

} // namespace gaze::oneshot
