#pragma once
/// @file learn.h
/// @brief Learning a grasp type from one demonstration (Kopicki et al. 2016 §4.2–4.3): the hand's
/// approach path, pre-grasp → grasp, on a training cloud. For each link with collision primitives,
/// the training points within contact_distance of its surface each give a kernel: the link pose in
/// the point's surface frame, the point's curvatures, weight exp(−λ d²). Links with fewer than
/// min_points points are excluded. The configuration model is the approach path itself, kept
/// relative to the grasp's wrist frame.

#include "plugins/grasp-oneshot/feature_cloud.h"
#include "plugins/grasp-oneshot/grasp_model.h"

#include <string>
#include <vector>

namespace gaze::oneshot {

/// @brief A demonstrated grasp in the training cloud's frame: waypoints pre-grasp first, grasp last.
struct Demonstration {
   std::string grasp_type;
   std::vector<Eigen::Isometry3d> wrists;
   std::vector<std::vector<double>> joints;
};

/// @brief Learns the model. @throws Error GAZE_ERROR_INVALID_ARGUMENT for fewer than 2 waypoints,
/// joint vectors the hand refuses (HandModel::check_joints), an empty grasp type, or no link with
/// enough points (naming the nearest link's count).
GraspModel learn_grasp_model(const HandModel &hand, const std::vector<FeaturePoint> &cloud, const Demonstration &demo,
                             const LearningParameters &parameters = {});

} // namespace gaze::oneshot
