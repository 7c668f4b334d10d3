#pragma once
/// @file grasp_model.h
/// @brief A learned grasp type (Kopicki et al. 2016 §4): one contact model per involved hand link
/// (kernels over the link's pose in the surface frame of nearby training points, with the points'
/// curvature features) and the hand-configuration model (the demonstrated approach path). Saved as
/// JSON with the format tag "gaze.grasp-model/1" (docs/grasping.md).

#include "core/hand/hand_model.h"

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace gaze::oneshot {

/// @brief The format string a model file must carry.
inline constexpr const char *kGraspModelFormat = "gaze.grasp-model/1";

/// @brief One kernel of a contact model: a link pose in a training point's surface frame, the point's
/// principal curvatures, and its weight exp(−λ d²) (normalised over the link's kernels).
struct ContactKernel {
   Eigen::Vector3d position = Eigen::Vector3d::Zero();                 ///< link origin in the surface frame, metres
   Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();    ///< link rotation in the surface frame
   double k1 = 0.0, k2 = 0.0;                                          ///< 1/m, k1 ≥ k2
   double weight = 0.0;                                                ///< > 0; a link's weights sum to 1
};

/// @brief The contact model of one link.
struct ContactModel {
   int link = -1;           ///< index in the hand description
   std::string link_name;   ///< checked against the hand on load
   std::vector<ContactKernel> kernels;
};

/// @brief One waypoint of the demonstrated approach: the wrist relative to the grasp's wrist frame
/// and the joint vector. The last waypoint is the grasp (identity wrist).
struct ApproachWaypoint {
   Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
   std::vector<double> joints;
};

/// @brief The learning settings a model was made with (kept in the file for the record).
struct LearningParameters {
   double contact_distance = 0.010;  ///< training points this near a link's surface make its kernels, metres
   double lambda = 20000.0;          ///< kernel weight exp(−λ d²), 1/m²
   uint32_t min_points = 8;          ///< links with fewer points are excluded
   uint32_t max_kernels = 120;       ///< a link keeps at most this many kernels (the nearest points)
};

/// @brief A grasp type learned from one demonstration.
struct GraspModel {
   std::string grasp_type;                  ///< "power", "pinch", …
   std::string hand;                        ///< the hand description's name
   uint32_t joint_count = 0;
   LearningParameters parameters;
   std::vector<ContactModel> contacts;      ///< one per involved link, ascending link index
   std::vector<std::string> excluded_links; ///< links with primitives but too few points
   std::vector<ApproachWaypoint> approach;  ///< pre-grasp → grasp, ≥ 2 waypoints
   /// The demonstrated closure past the grasp's (learned) one: added to the grasp's joints for the
   /// squeeze target, so the fingers press as hard as in the demonstration. Empty: none.
   std::vector<double> squeeze;
   /// The kernels are relative to gravity-signed surface frames (surface_frame.h), so the query takes
   /// them unturned where gravity signs the frame. File key "frames": "gravity-signed"; a file
   /// without the key ("unsigned", learned before session 7) keeps the 0-or-π turn everywhere.
   bool gravity_signed_frames = false;
};

/// @brief The model as "gaze.grasp-model/1" JSON.
nlohmann::json grasp_model_to_json(const GraspModel &model);

/// @brief Parses and validates a model. @throws Error GAZE_ERROR_CONFIG naming `source` and the key
/// path ("contacts[2].kernels[5]") for a wrong format tag, a missing or mistyped key, a non-finite
/// number, a non-positive weight, k1 < k2, an empty model, joint vectors of the wrong length.
GraspModel grasp_model_from_json(const nlohmann::json &json, const std::string &source);

/// @brief Writes the model file. @throws Error GAZE_ERROR_IO naming the path.
void save_grasp_model(const GraspModel &model, const std::string &path);

/// @brief Reads a model file. @throws Error GAZE_ERROR_NOT_FOUND / GAZE_ERROR_IO naming the path,
/// GAZE_ERROR_CONFIG as grasp_model_from_json (or for text that is not JSON, with its position).
GraspModel load_grasp_model(const std::string &path);

/// @brief Throws GAZE_ERROR_CONFIG naming `source` unless the model was learned for `hand`: the
/// same joint count and, for every contact model, a link of that index and name.
void check_model_for_hand(const GraspModel &model, const HandModel &hand, const std::string &source);

} // namespace gaze::oneshot
