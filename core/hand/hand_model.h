#pragma once
/// @file hand_model.h
/// @brief The hand description: a tree of links joined by revolute or fixed joints (with 1:1-style
/// couplings), collision primitives in link frames, forward kinematics and the joint vector.
///
/// One JSON file (format "gaze.hand/1", docs/hand-and-swept-volume.md) feeds the kinematics here, the
/// swept volume Λ_c (SPEC.md Alg. 4), the grasp synthesizer and the MuJoCo model of the simulator, so
/// they all agree. Conventions:
/// - Link i is the i-th entry of "links"; contacts (gaze_contact_t::link) and primitives
///   (gaze_primitive_t::link) use these indices.
/// - The root link's frame is the wrist frame: gaze_waypoint_t::wrist is the root link's pose in the
///   world.
/// - A link's pose is parent · origin · rotation(axis, q): the joint rotates the child about `axis`
///   (unit, child-frame coordinates) through the child frame's origin, as a MuJoCo body whose joint
///   sits at the body origin. `rpy` is URDF's: R = Rz(yaw) · Ry(pitch) · Rx(roll) (MuJoCo
///   eulerseq="XYZ").
/// - The joint vector holds the actuated joints: the revolute joints without a coupling, in link
///   order. A coupled joint takes q = ratio · q_master + offset.

#include <gaze/types.h>

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace gaze {

/// @brief Joint values a limits check lets through beyond a limit (radians): planners clamp in float.
inline constexpr double kJointLimitTolerance = 1e-6;

/// @brief The format string a description file must carry.
inline constexpr const char *kHandFormat = "gaze.hand/1";

/// @brief How a link moves relative to its parent.
enum class JointType {
   fixed,    ///< rigidly attached at `origin`
   revolute  ///< rotates about `axis` through the link frame's origin
};

/// @brief The joint that attaches a link to its parent.
struct JointDescription {
   std::string name;                                  ///< unique among joints
   JointType type = JointType::fixed;
   Eigen::Vector3d xyz = Eigen::Vector3d::Zero();     ///< origin translation in the parent frame, metres
   Eigen::Vector3d rpy = Eigen::Vector3d::Zero();     ///< origin rotation, URDF roll pitch yaw, radians
   Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< the link frame in the parent frame at q = 0
   Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit rotation axis in the link frame (revolute)
   double lower = 0.0, upper = 0.0;                   ///< limits, radians (revolute)
   int coupled_to = -1;      ///< link index of the master joint's link, or −1 (not coupled)
   double ratio = 1.0;       ///< q = ratio · q_master + offset when coupled
   double offset = 0.0;
   int actuated_index = -1;  ///< position in the joint vector, or −1 (fixed or coupled)
};

/// @brief One collision primitive rigidly attached to a link, in the link frame.
struct LinkPrimitive {
   std::string name;                      ///< optional (empty)
   gaze_primitive_shape_t shape = GAZE_PRIMITIVE_SPHERE;
   double size[3] = {0.0, 0.0, 0.0};      ///< as gaze_primitive_t::size
   Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
   Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
   Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< primitive frame in the link frame
};

/// @brief Mass properties of a link, for the simulator (MuJoCo's <inertial>); optional in the file.
struct LinkInertial {
   bool present = false;
   double mass = 0.0;                                       ///< kg, > 0
   Eigen::Vector3d xyz = Eigen::Vector3d::Zero();           ///< centre of mass in the link frame
   Eigen::Vector3d rpy = Eigen::Vector3d::Zero();           ///< principal axes in the link frame
   Eigen::Vector3d diagonal_inertia = Eigen::Vector3d::Zero();  ///< kg·m² about the principal axes
};

/// @brief One link: its parent, the joint that attaches it, its collision primitives.
struct LinkDescription {
   std::string name;   ///< unique
   int parent = -1;    ///< link index, −1 for the root (the wrist / palm)
   JointDescription joint;
   std::vector<LinkPrimitive> collision;
   LinkInertial inertial;
};

/// @brief A validated hand description with forward kinematics. Immutable after loading, so all
/// const members are [thread-safe].
class HandModel {
public:
   /// @brief Parses and validates a description. `source` names it in error messages (a path).
   /// @throws Error GAZE_ERROR_CONFIG naming the key path (e.g. "links[3].joint.limits.lower") for
   /// an unknown key, a wrong type, a non-finite number, a missing required key, limits with
   /// lower > upper, a coupling to an unknown, fixed or itself coupled joint, a duplicate name, a
   /// parent that is no link, more than one root, or a link cycle.
   static HandModel from_json(const nlohmann::json &description, const std::string &source = "hand description");
   /// @brief Reads a description file. @throws Error GAZE_ERROR_NOT_FOUND when it does not exist, GAZE_ERROR_IO when it cannot be read,
   /// GAZE_ERROR_CONFIG when it is not JSON or fails from_json's checks.
   static HandModel load(const std::string &path);

   /// @brief The "name" of the description.
   const std::string &name() const noexcept { return name_; }

   /// @brief Links in file order; index i is link i everywhere.
   const std::vector<LinkDescription> &links() const noexcept { return links_; }
   size_t link_count() const noexcept { return links_.size(); }
   /// @brief The index of the link called `name`, or −1.
   int link_index(const std::string &name) const noexcept;
   /// @brief Index of the root link (the wrist frame).
   int root() const noexcept { return order_.front(); }

   /// @brief Length of a joint vector: the actuated joints (15 for the DLR-HIT II-like hand).
   size_t joint_count() const noexcept { return actuated_.size(); }
   /// @brief Joint-vector position → link index whose joint it drives.
   const std::vector<int> &actuated_links() const noexcept { return actuated_; }
   /// @brief The name of joint-vector entry `i`.
   const std::string &joint_name(size_t i) const { return links_[actuated_[i]].joint.name; }
   /// @brief Lower limit of joint-vector entry `i`, radians.
   double lower(size_t i) const { return links_[actuated_[i]].joint.lower; }
   /// @brief Upper limit of joint-vector entry `i`, radians.
   double upper(size_t i) const { return links_[actuated_[i]].joint.upper; }

   /// @brief Total number of collision primitives over all links.
   size_t primitive_count() const noexcept { return primitive_count_; }

   /// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what` and the joint unless `count` equals
   /// joint_count() and every value is finite and within its limits (± `tolerance`).
   void check_joints(const double *joints, size_t count, const std::string &what,
                     double tolerance = kJointLimitTolerance) const;

   /// @brief The angle of every link's joint (0 for the root and fixed joints), couplings applied.
   /// Unchecked: `joints` holds joint_count() values.
   void joint_angles(const double *joints, double *angles) const noexcept;

   /// @brief World poses of all links (index = link index) for the root at `wrist`. Unchecked:
   /// `joints` holds joint_count() values and `poses` link_count() entries.
   void link_poses(const Eigen::Isometry3d &wrist, const double *joints, Eigen::Isometry3d *poses) const noexcept;

   /// @brief Forward kinematics, checked: check_pose(wrist) and check_joints().
   std::vector<Eigen::Isometry3d> forward_kinematics(const gaze_pose_t &wrist, const std::vector<double> &joints) const;

   /// @brief The collision primitives posed in the world (ABI form; link order, then file order
   /// within a link), checked as forward_kinematics().
   std::vector<gaze_primitive_t> primitives(const gaze_pose_t &wrist, const std::vector<double> &joints) const;

   /// @brief A bound on the path length of any point of any collision primitive when the wrist moves
   /// from `wrist_a` to `wrist_b` (position linearly, orientation by slerp on the shorter arc) while
   /// the joints move linearly from `joints_a` to `joints_b`. Unchecked.
   /// @note Velocity of a point x of a primitive: |v| ≤ |ṫ| + |ω| |x − o_wrist| + Σ_j |q̇_j| |x − o_j|
   /// over the joints j above it, with the distances bounded for every configuration by the sums of
   /// the origin offsets down the chain plus the primitive's extent (triangle inequality). All rates
   /// are constant along the interpolation, so the bound is the path length.
   double travel_bound(const Eigen::Isometry3d &wrist_a, const double *joints_a, const Eigen::Isometry3d &wrist_b,
                       const double *joints_b) const noexcept;

   /// @brief A primitive's frame in the world, given its link's world pose.
   static Eigen::Isometry3d primitive_pose(const Eigen::Isometry3d &link_pose, const LinkPrimitive &primitive) noexcept {
      return link_pose * primitive.origin;
   }

private:
   /// @brief Per primitive: reach from the wrist origin and from each revolute joint above it.
   struct Reach {
      double from_wrist = 0.0;
      std::vector<std::pair<int, double>> from_joints;  ///< (link index of the joint, distance bound)
   };

   std::string name_;
   std::vector<LinkDescription> links_;
   std::vector<int> order_;     ///< link indices, parents before children
   std::vector<int> actuated_;  ///< joint vector → link index
   std::vector<Reach> reach_;   ///< one per primitive, in primitive order
   size_t primitive_count_ = 0;
};

/// @brief URDF's roll-pitch-yaw rotation: Rz(yaw) · Ry(pitch) · Rx(roll).
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d &rpy) noexcept;

/// @brief The ABI pose of an isometry (quaternion with the canonical sign, w ≥ 0).
gaze_pose_t to_pose(const Eigen::Isometry3d &transform);

/// @brief The isometry of an ABI pose (quaternion normalised). @throws Error as rotation_matrix().
Eigen::Isometry3d to_isometry(const gaze_pose_t &pose);

} // namespace gaze
