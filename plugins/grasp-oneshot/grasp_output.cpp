#include "plugins/grasp-oneshot/grasp_output.h"

#include "core/grasp/grasp_quality.h"
#include "core/grasp/hand_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaze::oneshot {

namespace {

gaze_vec3_t vec(const Eigen::Vector3d &v) { return {v.x(), v.y(), v.z()}; }

} // namespace

OutputCloud make_output_cloud(const std::vector<FeaturePoint> &points) {
   OutputCloud out;
   out.points = &points;
   out.xyz = packed_positions(points);
   for (const FeaturePoint &p : points) {
      out.positions.push_back(p.position);
      out.centroid += p.position;
   }
   if (!points.empty()) out.centroid /= static_cast<double>(points.size());
   out.grid = PointGrid(out.positions, 0.01);
   double farthest = 0.0;
   for (const Eigen::Vector3d &p : out.positions) farthest = std::max(farthest, (p - out.centroid).norm());
   out.torque_scale = farthest > 1e-6 ? 1.0 / farthest : 1.0;
   return out;
}

gaze_grasp_t GraspRecord::view() const {
   gaze_grasp_t g{};
   g.grasp_type = grasp_type.c_str();
   g.trajectory.waypoints = waypoints.data();
   g.trajectory.waypoint_count = static_cast<uint32_t>(waypoints.size());
   g.trajectory.squeeze_joint_count = static_cast<uint32_t>(squeeze.size());
   g.trajectory.squeeze_joints = squeeze.empty() ? nullptr : squeeze.data();
   g.log_likelihood = log_likelihood;
   g.quality = quality;
   g.clearance = clearance;
   g.contacts = contacts.empty() ? nullptr : contacts.data();
   g.contact_count = static_cast<uint32_t>(contacts.size());
   g.link_normals = link_normals.empty() ? nullptr : link_normals.data();
   g.link_normal_count = static_cast<uint32_t>(link_normals.size());
   return g;
}

GraspRecord make_grasp_record(const GeneratedGrasp &grasp, const GraspObjective &objective, const LinkShapes &shapes,
                              const OutputCloud &cloud, const OutputOptions &options) {
   const HandModel &hand = objective.hand();
   GraspRecord r;
   r.grasp_type = objective.model().grasp_type;
   r.log_likelihood = grasp.terms.score;
   const ReachPath path = objective.reach_path(grasp.pose);
   r.joints = path.joints;
   for (size_t i = 0; i < path.wrists.size(); ++i) {
      gaze_waypoint_t w{};
      w.wrist = to_pose(path.wrists[i]);
      w.joints = r.joints[i].data();
      w.joint_count = static_cast<uint32_t>(r.joints[i].size());
      r.waypoints.push_back(w);
   }
   r.squeeze = objective.configuration().joints_at(grasp.pose.gamma + options.squeeze_gamma);
   // The model's squeeze: the demonstrated closure past touch, so the fingers press as in the demonstration.
   const std::vector<double> &press = objective.model().squeeze;
   for (size_t j = 0; j < press.size() && j < r.squeeze.size(); ++j)
      r.squeeze[j] = std::clamp(r.squeeze[j] + press[j], hand.lower(j), hand.upper(j));

   // Contacts: the nearest Γ points of each involved link, weight ∝ exp(−λ d²), normal from Γ
   // (oriented toward the sensor: out of the object, toward the finger).
   std::vector<Eigen::Isometry3d> poses(hand.link_count());
   hand.link_poses(path.wrists.back(), r.joints.back().data(), poses.data());
   const std::vector<FeaturePoint> &points = *cloud.points;
   double total = 0.0;
   std::vector<gaze_contact_t> link_contacts;  // one per involved link, for ε
   for (const ContactModel &model : objective.model().contacts) {
      const std::vector<PosedPrimitive> link = shapes.posed(model.link, poses[static_cast<size_t>(model.link)]);
      Eigen::Vector3d lo, hi;
      LinkShapes::bounds(link, options.contact_distance, lo, hi);
      std::vector<std::pair<double, uint32_t>> near;
      cloud.grid.for_each_in_box(lo, hi, [&](uint32_t i) {
         const double d = LinkShapes::distance(link, points[i].position);
         if (d <= options.contact_distance) near.emplace_back(d, i);
      });
      if (near.empty()) continue;
      std::sort(near.begin(), near.end(), [](const auto &a, const auto &b) {
         return std::fabs(a.first) != std::fabs(b.first) ? std::fabs(a.first) < std::fabs(b.first) : a.second < b.second;
      });
      if (near.size() > options.contacts_per_link) near.resize(options.contacts_per_link);
      Eigen::Vector3d centre = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
      double link_weight = 0.0;
      for (const auto &[d, i] : near) {
         gaze_contact_t c{};
         c.weight = std::exp(-options.contact_lambda * d * d);
         c.position = vec(points[i].position);
         c.normal = vec(points[i].normal);
         c.link = static_cast<uint32_t>(model.link);
         total += c.weight;
         link_weight += c.weight;
         centre += c.weight * points[i].position;
         normal += c.weight * points[i].normal;
         r.contacts.push_back(c);
      }
      // F_τ: from the link's core toward its contacts, i.e. against the contacts' outward normals.
      Eigen::Vector3d f = LinkShapes::toward(link, centre / link_weight);
      if (f.squaredNorm() < 0.5) {
         f = -Eigen::Vector3d(points[near.front().second].normal);
      }
      r.link_normals.push_back(vec(f.normalized()));
      if (normal.norm() > 1e-9) {
         gaze_contact_t lc{};
         lc.weight = link_weight;
         lc.position = vec(centre / link_weight);
         lc.normal = vec(normal.normalized());
         lc.link = static_cast<uint32_t>(model.link);
         link_contacts.push_back(lc);
      }
   }
   if (total > 0)
      for (gaze_contact_t &c : r.contacts) c.weight /= total;
   r.quality = std::numeric_limits<double>::quiet_NaN();
   // ε of one contact per involved link (weighted mean position and normal): the hull of every
   // contact's cone (~80 contacts × 8 edges in 6-D) costs Qhull about half a second a grasp.
   if (options.compute_quality && link_contacts.size() >= 2) {
      GraspQualityOptions q;
      q.friction = options.friction;
      q.torque_scale = cloud.torque_scale;
      r.quality = ferrari_canny_epsilon(link_contacts, cloud.centroid, q).epsilon;
   }
   const std::vector<gaze_primitive_t> primitives = hand.primitives(r.waypoints.back().wrist, r.joints.back());
   const HandClearance clearance = hand_clearance(primitives, cloud.xyz.data(), cloud.xyz.size() / 3);
   r.clearance = std::isfinite(clearance.clearance) ? clearance.clearance : std::numeric_limits<double>::quiet_NaN();
   return r;
}

} // namespace gaze::oneshot
