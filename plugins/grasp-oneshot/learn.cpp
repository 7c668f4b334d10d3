#include "plugins/grasp-oneshot/learn.h"

#include "core/common/error.h"
#include "core/grasp/link_shapes.h"

#include <algorithm>
#include <cmath>

namespace gaze::oneshot {

namespace {

/// A link this near the training cloud (signed, metres) touches it.
constexpr double kTouchDistance = 0.001;
/// Closure steps from the pre-grasp's joints to the grasp's.
constexpr int kTouchSteps = 200;

/// The demonstration's grasp closed until touch, the hand at the grasp's wrist: the joints move
/// from the pre-grasp's values toward the grasp's together, and each stops (with the joints above
/// it in its finger) at the step where a link it moves comes within kTouchDistance of the training
/// cloud. The demonstrated closure usually sinks the fingers into the training shape (the
/// simulator's servos need that to squeeze); the link poses at touch are the ones a contact model
/// should describe.
std::vector<double> closed_until_touch(const HandModel &hand, const LinkShapes &shapes,
                                       const std::vector<FeaturePoint> &cloud, const Demonstration &demo) {
   const std::vector<double> &open = demo.joints[demo.joints.size() - 2];
   const std::vector<double> &closed = demo.joints.back();
   const Eigen::Isometry3d wrist = demo.wrists.back();
   std::vector<int> joint_of_link(hand.link_count(), -1);
   for (size_t j = 0; j < hand.joint_count(); ++j) joint_of_link[static_cast<size_t>(hand.actuated_links()[j])] = static_cast<int>(j);
   std::vector<double> q = open;
   std::vector<bool> stopped(q.size(), false);
   std::vector<Eigen::Isometry3d> poses(hand.link_count());
   for (int step = 1; step <= kTouchSteps; ++step) {
      const double gamma = static_cast<double>(step) / kTouchSteps;
      std::vector<double> next = q;
      for (size_t j = 0; j < q.size(); ++j)
         if (!stopped[j]) next[j] = open[j] + gamma * (closed[j] - open[j]);
      hand.link_poses(wrist, next.data(), poses.data());
      for (size_t l = 0; l < hand.link_count(); ++l) {
         const int link = static_cast<int>(l);
         if (!shapes.has_primitives(link)) continue;
         const std::vector<PosedPrimitive> posed = shapes.posed(link, poses[l]);
         bool touches = false;
         for (const FeaturePoint &p : cloud)
            if (LinkShapes::distance(posed, p.position) <= kTouchDistance) {
               touches = true;
               break;
            }
         if (!touches) continue;
         for (int up = link; up >= 0; up = hand.links()[static_cast<size_t>(up)].parent) {
            const int j = joint_of_link[static_cast<size_t>(up)];
            if (j >= 0 && !stopped[static_cast<size_t>(j)] && next[static_cast<size_t>(j)] != q[static_cast<size_t>(j)]) {
               stopped[static_cast<size_t>(j)] = true;
            }
         }
      }
      // A joint that made a link touch keeps its previous value; the others take this step.
      for (size_t j = 0; j < q.size(); ++j)
         if (!stopped[j]) q[j] = next[j];
   }
   return q;
}

} // namespace

GraspModel learn_grasp_model(const HandModel &hand, const std::vector<FeaturePoint> &cloud, const Demonstration &demo,
                             const LearningParameters &parameters) {
   if (demo.grasp_type.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, "demonstration: grasp_type is empty");
   if (demo.wrists.size() < 2 || demo.wrists.size() != demo.joints.size())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "demonstration: needs ≥ 2 waypoints, each a wrist and a joint vector");
   for (size_t i = 0; i < demo.joints.size(); ++i)
      hand.check_joints(demo.joints[i].data(), demo.joints[i].size(), "demonstration waypoint " + std::to_string(i));
   if (!(parameters.contact_distance > 0) || !(parameters.lambda >= 0) || parameters.max_kernels == 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "learning parameters: contact_distance must be > 0, lambda ≥ 0, max_kernels > 0");

   GraspModel model;
   model.grasp_type = demo.grasp_type;
   model.hand = hand.name();
   model.joint_count = static_cast<uint32_t>(hand.joint_count());
   model.parameters = parameters;
   model.gravity_signed_frames = true;  // the training cloud's frames are surface_frame()'s

   const Eigen::Isometry3d grasp_wrist = demo.wrists.back();
   const LinkShapes shapes(hand);
   // The model's grasp is the demonstrated one closed only until touch; the rest of the demonstrated
   // closure is kept as the squeeze.
   const std::vector<double> grasp_joints = closed_until_touch(hand, shapes, cloud, demo);
   std::vector<Eigen::Isometry3d> poses(hand.link_count());
   hand.link_poses(grasp_wrist, grasp_joints.data(), poses.data());
   size_t most_points = 0;
   std::string most_link;
   for (size_t l = 0; l < hand.link_count(); ++l) {
      const int link = static_cast<int>(l);
      if (!shapes.has_primitives(link)) continue;
      const std::vector<PosedPrimitive> posed = shapes.posed(link, poses[l]);
      std::vector<std::pair<double, size_t>> near;  // (distance, point)
      for (size_t i = 0; i < cloud.size(); ++i) {
         const double d = LinkShapes::distance(posed, cloud[i].position);
         if (d <= parameters.contact_distance) near.emplace_back(d, i);
      }
      if (near.size() > most_points) {
         most_points = near.size();
         most_link = hand.links()[l].name;
      }
      if (near.size() < parameters.min_points) {
         model.excluded_links.push_back(hand.links()[l].name);
         continue;
      }
      // The nearest points are the most informative; ties keep cloud order (deterministic).
      std::stable_sort(near.begin(), near.end(), [](const auto &a, const auto &b) { return std::fabs(a.first) < std::fabs(b.first); });
      if (near.size() > parameters.max_kernels) near.resize(parameters.max_kernels);
      ContactModel contact;
      contact.link = link;
      contact.link_name = hand.links()[l].name;
      double total = 0.0;
      for (const auto &[d, i] : near) {
         const FeaturePoint &p = cloud[i];
         const Eigen::Isometry3d relative = p.frame.inverse() * poses[l];
         ContactKernel k;
         k.position = relative.translation();
         k.orientation = Eigen::Quaterniond(relative.linear()).normalized();
         k.k1 = p.k1;
         k.k2 = p.k2;
         k.weight = std::exp(-parameters.lambda * d * d);
         total += k.weight;
         contact.kernels.push_back(k);
      }
      for (ContactKernel &k : contact.kernels) k.weight /= total;
      model.contacts.push_back(std::move(contact));
   }
   if (model.contacts.empty())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "demonstration: no link has " + std::to_string(parameters.min_points) +
                                            " training points within " + std::to_string(parameters.contact_distance) +
                                            " m (the most: " + std::to_string(most_points) + " at " +
                                            (most_link.empty() ? "no link" : most_link) + ")");
   const Eigen::Isometry3d to_grasp = grasp_wrist.inverse();
   for (size_t i = 0; i < demo.wrists.size(); ++i) {
      ApproachWaypoint w;
      w.wrist = to_grasp * demo.wrists[i];
      w.joints = demo.joints[i];
      if (i + 1 == demo.wrists.size()) w.joints = grasp_joints;
      model.approach.push_back(std::move(w));
   }
   model.approach.back().wrist = Eigen::Isometry3d::Identity();
   model.squeeze.resize(grasp_joints.size());
   for (size_t j = 0; j < grasp_joints.size(); ++j) model.squeeze[j] = demo.joints.back()[j] - grasp_joints[j];
   return model;
}

} // namespace gaze::oneshot
