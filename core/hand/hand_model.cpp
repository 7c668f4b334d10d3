#include "core/hand/hand_model.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"
#include "core/views/camera_frame.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>

namespace gaze {

namespace {

using nlohmann::json;

// ---- JSON reading: every failure is GAZE_ERROR_CONFIG naming the key path ----------------------

class Reader {
public:
   explicit Reader(std::string source) : source_(std::move(source)) {}

   [[noreturn]] void error(const std::string &path, const std::string &why) const {
      fail(GAZE_ERROR_CONFIG, source_ + ": " + path + ": " + why);
   }

   static std::string key(const std::string &path, const char *name) { return path.empty() ? name : path + "." + name; }
   static std::string index(const std::string &path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

   void object(const json &value, const std::string &path, std::initializer_list<const char *> known) const {
      if (!value.is_object()) error(path.empty() ? "(top level)" : path, std::string("expected an object, got ") + value.type_name());
      for (auto it = value.begin(); it != value.end(); ++it) {
         bool found = it.key() == "comment";  // documentation, allowed everywhere
         for (const char *k : known) found = found || it.key() == k;
         if (!found) {
            std::string list;
            for (const char *k : known) list += (list.empty() ? "" : ", ") + std::string(k);
            error(key(path, it.key().c_str()), "unknown key (known keys: " + list + ", comment)");
         }
      }
      if (value.contains("comment") && !value["comment"].is_string())
         error(key(path, "comment"), std::string("expected a string, got ") + value["comment"].type_name());
   }

   const json &required(const json &object, const std::string &path, const char *name) const {
      if (!object.contains(name)) error(key(path, name), "missing required key");
      return object[name];
   }

   std::string string(const json &value, const std::string &path) const {
      if (!value.is_string()) error(path, std::string("expected a string, got ") + value.type_name());
      return value.get<std::string>();
   }

   double number(const json &value, const std::string &path) const {
      if (!value.is_number()) error(path, std::string("expected a number, got ") + value.type_name());
      const double v = value.get<double>();
      if (!std::isfinite(v)) error(path, "is not finite");
      return v;
   }

   double positive(const json &value, const std::string &path) const {
      const double v = number(value, path);
      if (!(v > 0.0)) error(path, "must be > 0, got " + text(v));
      return v;
   }

   Eigen::Vector3d vector3(const json &value, const std::string &path) const {
      if (!value.is_array() || value.size() != 3)
         error(path, std::string("expected an array of 3 numbers, got ") +
                         (value.is_array() ? "an array of " + std::to_string(value.size()) : value.type_name()));
      return {number(value[0], index(path, 0)), number(value[1], index(path, 1)), number(value[2], index(path, 2))};
   }

   /// {"xyz": [3], "rpy": [3]}, both optional.
   void origin(const json &value, const std::string &path, Eigen::Vector3d &xyz, Eigen::Vector3d &rpy,
               Eigen::Isometry3d &transform) const {
      object(value, path, {"xyz", "rpy"});
      xyz = value.contains("xyz") ? vector3(value["xyz"], key(path, "xyz")) : Eigen::Vector3d::Zero();
      rpy = value.contains("rpy") ? vector3(value["rpy"], key(path, "rpy")) : Eigen::Vector3d::Zero();
      transform = Eigen::Isometry3d::Identity();
      transform.linear() = rotation_from_rpy(rpy);
      transform.translation() = xyz;
   }

   static std::string text(double v) {
      std::ostringstream os;
      os.precision(17);
      os << v;
      return os.str();
   }

private:
   std::string source_;
};

LinkPrimitive read_primitive(const Reader &r, const json &value, const std::string &path) {
   LinkPrimitive p;
   r.object(value, path, {"name", "shape", "radius", "half_length", "half_extents", "origin"});
   if (value.contains("name")) p.name = r.string(value["name"], Reader::key(path, "name"));
   const std::string shape = r.string(r.required(value, path, "shape"), Reader::key(path, "shape"));
   auto refuse = [&](const char *name) {
      if (value.contains(name)) r.error(Reader::key(path, name), "not a parameter of a " + shape);
   };
   if (shape == "sphere") {
      p.shape = GAZE_PRIMITIVE_SPHERE;
      p.size[0] = r.positive(r.required(value, path, "radius"), Reader::key(path, "radius"));
      refuse("half_length");
      refuse("half_extents");
   } else if (shape == "capsule") {
      p.shape = GAZE_PRIMITIVE_CAPSULE;
      p.size[0] = r.positive(r.required(value, path, "radius"), Reader::key(path, "radius"));
      p.size[1] = r.positive(r.required(value, path, "half_length"), Reader::key(path, "half_length"));
      refuse("half_extents");
   } else if (shape == "box") {
      p.shape = GAZE_PRIMITIVE_BOX;
      const std::string at = Reader::key(path, "half_extents");
      const Eigen::Vector3d e = r.vector3(r.required(value, path, "half_extents"), at);
      for (int i = 0; i < 3; ++i) {
         if (!(e[i] > 0.0)) r.error(Reader::index(at, i), "must be > 0, got " + Reader::text(e[i]));
         p.size[i] = e[i];
      }
      refuse("radius");
      refuse("half_length");
   } else {
      r.error(Reader::key(path, "shape"), "unknown shape \"" + shape + "\" (known: sphere, capsule, box)");
   }
   if (value.contains("origin")) r.origin(value["origin"], Reader::key(path, "origin"), p.xyz, p.rpy, p.origin);
   return p;
}

LinkInertial read_inertial(const Reader &r, const json &value, const std::string &path) {
   LinkInertial in;
   r.object(value, path, {"mass", "origin", "diagonal_inertia"});
   in.present = true;
   in.mass = r.positive(r.required(value, path, "mass"), Reader::key(path, "mass"));
   const std::string at = Reader::key(path, "diagonal_inertia");
   in.diagonal_inertia = r.vector3(r.required(value, path, "diagonal_inertia"), at);
   for (int i = 0; i < 3; ++i)
      if (!(in.diagonal_inertia[i] > 0.0)) r.error(Reader::index(at, i), "must be > 0, got " + Reader::text(in.diagonal_inertia[i]));
   if (value.contains("origin")) {
      Eigen::Isometry3d unused;
      r.origin(value["origin"], Reader::key(path, "origin"), in.xyz, in.rpy, unused);
   }
   return in;
}

/// Reads a joint; its coupling is resolved later (by name), so it returns the master's name.
JointDescription read_joint(const Reader &r, const json &value, const std::string &path, std::string &coupling_joint,
                            std::string &coupling_path) {
   JointDescription j;
   r.object(value, path, {"name", "type", "origin", "axis", "limits", "coupling"});
   j.name = r.string(r.required(value, path, "name"), Reader::key(path, "name"));
   if (j.name.empty()) r.error(Reader::key(path, "name"), "must not be empty");
   const std::string type = r.string(r.required(value, path, "type"), Reader::key(path, "type"));
   if (type == "fixed") j.type = JointType::fixed;
   else if (type == "revolute") j.type = JointType::revolute;
   else r.error(Reader::key(path, "type"), "unknown joint type \"" + type + "\" (known: revolute, fixed)");
   if (value.contains("origin")) r.origin(value["origin"], Reader::key(path, "origin"), j.xyz, j.rpy, j.origin);
   if (j.type == JointType::fixed) {
      for (const char *name : {"axis", "limits", "coupling"})
         if (value.contains(name)) r.error(Reader::key(path, name), "not a parameter of a fixed joint");
      return j;
   }
   const std::string axis_path = Reader::key(path, "axis");
   const Eigen::Vector3d axis = r.vector3(r.required(value, path, "axis"), axis_path);
   if (!(axis.norm() > 1e-9)) r.error(axis_path, "must not be zero");
   j.axis = axis.normalized();
   const std::string limits_path = Reader::key(path, "limits");
   const json &limits = r.required(value, path, "limits");
   r.object(limits, limits_path, {"lower", "upper"});
   j.lower = r.number(r.required(limits, limits_path, "lower"), Reader::key(limits_path, "lower"));
   j.upper = r.number(r.required(limits, limits_path, "upper"), Reader::key(limits_path, "upper"));
   if (j.lower > j.upper)
      r.error(limits_path, "lower " + Reader::text(j.lower) + " > upper " + Reader::text(j.upper));
   if (value.contains("coupling")) {
      coupling_path = Reader::key(path, "coupling");
      const json &c = value["coupling"];
      r.object(c, coupling_path, {"joint", "ratio", "offset"});
      coupling_joint = r.string(r.required(c, coupling_path, "joint"), Reader::key(coupling_path, "joint"));
      if (c.contains("ratio")) j.ratio = r.number(c["ratio"], Reader::key(coupling_path, "ratio"));
      if (c.contains("offset")) j.offset = r.number(c["offset"], Reader::key(coupling_path, "offset"));
   }
   return j;
}

/// The largest distance of a primitive's points from its centre.
double extent(const LinkPrimitive &p) {
   switch (p.shape) {
   case GAZE_PRIMITIVE_SPHERE: return p.size[0];
   case GAZE_PRIMITIVE_CAPSULE: return p.size[0] + p.size[1];
   default: return std::sqrt(p.size[0] * p.size[0] + p.size[1] * p.size[1] + p.size[2] * p.size[2]);
   }
}

} // namespace

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d &rpy) noexcept {
   return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
       .toRotationMatrix();
}

gaze_pose_t to_pose(const Eigen::Isometry3d &transform) {
   gaze_pose_t pose;
   pose.position = to_vec3(transform.translation());
   pose.orientation = quaternion_from_rotation(transform.linear());
   return pose;
}

Eigen::Isometry3d to_isometry(const gaze_pose_t &pose) {
   Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
   t.linear() = rotation_matrix(pose.orientation);
   t.translation() = to_eigen(pose.position);
   return t;
}

HandModel HandModel::from_json(const nlohmann::json &d, const std::string &source) {
   const Reader r(source);
   r.object(d, "", {"format", "name", "description", "links"});
   const std::string format = r.string(r.required(d, "", "format"), "format");
   if (format != kHandFormat) r.error("format", "unknown format \"" + format + "\" (expected \"" + kHandFormat + "\")");
   HandModel hand;
   hand.name_ = r.string(r.required(d, "", "name"), "name");
   if (d.contains("description")) r.string(d["description"], "description");
   const json &links = r.required(d, "", "links");
   if (!links.is_array()) r.error("links", std::string("expected an array, got ") + links.type_name());
   if (links.empty()) r.error("links", "must hold at least the root link");

   std::map<std::string, int> link_by_name, joint_by_name;
   std::vector<std::string> parent_names(links.size()), coupling_joints(links.size()), coupling_paths(links.size());
   std::vector<bool> has_parent(links.size(), false);
   for (size_t i = 0; i < links.size(); ++i) {
      const std::string path = Reader::index("links", i);
      const json &l = links[i];
      r.object(l, path, {"name", "parent", "joint", "collision", "inertial"});
      LinkDescription link;
      link.name = r.string(r.required(l, path, "name"), Reader::key(path, "name"));
      if (link.name.empty()) r.error(Reader::key(path, "name"), "must not be empty");
      if (!link_by_name.emplace(link.name, static_cast<int>(i)).second)
         r.error(Reader::key(path, "name"), "duplicate link name \"" + link.name + "\"");
      if (l.contains("parent") && !l["parent"].is_null()) {
         has_parent[i] = true;
         parent_names[i] = r.string(l["parent"], Reader::key(path, "parent"));
         link.joint = read_joint(r, r.required(l, path, "joint"), Reader::key(path, "joint"), coupling_joints[i],
                                 coupling_paths[i]);
         if (!joint_by_name.emplace(link.joint.name, static_cast<int>(i)).second)
            r.error(Reader::key(Reader::key(path, "joint"), "name"), "duplicate joint name \"" + link.joint.name + "\"");
      } else if (l.contains("joint")) {
         r.error(Reader::key(path, "joint"), "the root link (no parent) has no joint");
      }
      if (l.contains("collision")) {
         const std::string at = Reader::key(path, "collision");
         const json &c = l["collision"];
         if (!c.is_array()) r.error(at, std::string("expected an array, got ") + c.type_name());
         for (size_t k = 0; k < c.size(); ++k) link.collision.push_back(read_primitive(r, c[k], Reader::index(at, k)));
      }
      if (l.contains("inertial")) link.inertial = read_inertial(r, l["inertial"], Reader::key(path, "inertial"));
      hand.links_.push_back(std::move(link));
   }

   // Parents, one root, no cycles.
   int root = -1;
   for (size_t i = 0; i < links.size(); ++i) {
      const std::string path = Reader::index("links", i);
      if (!has_parent[i]) {
         if (root >= 0)
            r.error(Reader::key(path, "parent"), "missing: only one root link is allowed (\"" + hand.links_[root].name +
                                                     "\" is the root)");
         root = static_cast<int>(i);
         continue;
      }
      const auto it = link_by_name.find(parent_names[i]);
      if (it == link_by_name.end()) r.error(Reader::key(path, "parent"), "no link is called \"" + parent_names[i] + "\"");
      hand.links_[i].parent = it->second;
   }
   for (size_t i = 0; i < links.size(); ++i) {
      std::vector<int> chain{static_cast<int>(i)};
      for (int at = hand.links_[i].parent; at >= 0; at = hand.links_[at].parent) {
         if (std::find(chain.begin(), chain.end(), at) != chain.end()) {
            std::string cycle;
            const auto start = std::find(chain.begin(), chain.end(), at);
            for (auto c = start; c != chain.end(); ++c) cycle += hand.links_[*c].name + " → ";
            r.error(Reader::key(Reader::index("links", i), "parent"), "link cycle: " + cycle + hand.links_[at].name);
         }
         chain.push_back(at);
      }
   }
   if (root < 0) r.error("links", "no root link (every link has a parent)");  // unreachable: a cycle is found first

   // Topological order (parents first): depth-first from the root, children in file order.
   std::vector<std::vector<int>> children(links.size());
   for (size_t i = 0; i < links.size(); ++i)
      if (hand.links_[i].parent >= 0) children[hand.links_[i].parent].push_back(static_cast<int>(i));
   std::vector<int> stack{root};
   while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      hand.order_.push_back(at);
      for (auto c = children[at].rbegin(); c != children[at].rend(); ++c) stack.push_back(*c);
   }

   // Couplings: the master is a revolute joint that is not itself coupled; the coupled range fits.
   for (size_t i = 0; i < links.size(); ++i) {
      if (coupling_joints[i].empty()) continue;
      const std::string at = Reader::key(coupling_paths[i], "joint");
      const auto it = joint_by_name.find(coupling_joints[i]);
      if (it == joint_by_name.end()) r.error(at, "no joint is called \"" + coupling_joints[i] + "\"");
      const JointDescription &master = hand.links_[it->second].joint;
      if (it->second == static_cast<int>(i)) r.error(at, "a joint cannot be coupled to itself");
      if (master.type != JointType::revolute) r.error(at, "joint \"" + master.name + "\" is fixed: couple to a revolute joint");
      if (!coupling_joints[it->second].empty())
         r.error(at, "joint \"" + master.name + "\" is itself coupled: couple to its master \"" + coupling_joints[it->second] + "\"");
      JointDescription &j = hand.links_[i].joint;
      j.coupled_to = it->second;
      const double a = j.ratio * master.lower + j.offset, b = j.ratio * master.upper + j.offset;
      const double lo = std::min(a, b), hi = std::max(a, b);
      if (lo < j.lower - 1e-9 || hi > j.upper + 1e-9)
         r.error(Reader::key(Reader::key(Reader::index("links", i), "joint"), "limits"),
                 "[" + Reader::text(j.lower) + ", " + Reader::text(j.upper) + "] does not contain the coupled range [" +
                     Reader::text(lo) + ", " + Reader::text(hi) + "] of \"" + master.name + "\"");
   }
   for (size_t i = 0; i < links.size(); ++i) {
      JointDescription &j = hand.links_[i].joint;
      if (hand.links_[i].parent >= 0 && j.type == JointType::revolute && j.coupled_to < 0) {
         j.actuated_index = static_cast<int>(hand.actuated_.size());
         hand.actuated_.push_back(static_cast<int>(i));
      }
   }

   // Reach bounds for travel_bound(): distances along the chain, for every configuration.
   for (size_t i = 0; i < links.size(); ++i) {
      for (const LinkPrimitive &p : hand.links_[i].collision) {
         Reach reach;
         double below = p.xyz.norm() + extent(p);  // from link i's origin
         for (int at = static_cast<int>(i); at >= 0; at = hand.links_[at].parent) {
            const JointDescription &j = hand.links_[at].joint;
            if (hand.links_[at].parent >= 0 && j.type == JointType::revolute) reach.from_joints.emplace_back(at, below);
            if (hand.links_[at].parent >= 0) below += j.xyz.norm();
         }
         reach.from_wrist = below;
         hand.reach_.push_back(std::move(reach));
         ++hand.primitive_count_;
      }
   }
   return hand;
}

HandModel HandModel::load(const std::string &path) {
   std::ifstream in(path, std::ios::binary);
   if (!in) {
      std::error_code ignored;
      if (!std::filesystem::exists(path, ignored))
         fail(GAZE_ERROR_NOT_FOUND, "hand description " + path + " does not exist");
      fail(GAZE_ERROR_IO, "hand description " + path + " cannot be opened for reading");
   }
   std::ostringstream text;
   text << in.rdbuf();
   if (in.bad()) fail(GAZE_ERROR_IO, "hand description " + path + " cannot be read");
   json d;
   try {
      d = json::parse(text.str());
   } catch (const json::parse_error &e) {
      fail(GAZE_ERROR_CONFIG, path + ": not valid JSON (byte " + std::to_string(e.byte) + "): " + e.what());
   }
   return from_json(d, path);
}

int HandModel::link_index(const std::string &name) const noexcept {
   for (size_t i = 0; i < links_.size(); ++i)
      if (links_[i].name == name) return static_cast<int>(i);
   return -1;
}

void HandModel::check_joints(const double *joints, size_t count, const std::string &what, double tolerance) const {
   if (count != actuated_.size())
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": " + std::to_string(count) + " joint values, the hand \"" + name_ +
                                            "\" has " + std::to_string(actuated_.size()));
   if (count > 0 && !joints) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": joints is NULL with a count");
   for (size_t i = 0; i < count; ++i) {
      const JointDescription &j = links_[actuated_[i]].joint;
      if (!std::isfinite(joints[i]))
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": joint " + std::to_string(i) + " \"" + j.name + "\" is not finite");
      if (joints[i] < j.lower - tolerance || joints[i] > j.upper + tolerance)
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": joint " + std::to_string(i) + " \"" + j.name + "\" = " +
                                               Reader::text(joints[i]) + " is outside its limits [" + Reader::text(j.lower) +
                                               ", " + Reader::text(j.upper) + "]");
   }
}

void HandModel::joint_angles(const double *joints, double *angles) const noexcept {
   for (size_t i = 0; i < links_.size(); ++i) {
      const JointDescription &j = links_[i].joint;
      if (j.actuated_index >= 0) angles[i] = joints[j.actuated_index];
      else if (j.coupled_to >= 0) angles[i] = j.ratio * joints[links_[j.coupled_to].joint.actuated_index] + j.offset;
      else angles[i] = 0.0;
   }
}

void HandModel::link_poses(const Eigen::Isometry3d &wrist, const double *joints, Eigen::Isometry3d *poses) const noexcept {
   for (const int i : order_) {
      const LinkDescription &link = links_[i];
      if (link.parent < 0) {
         poses[i] = wrist;
         continue;
      }
      const JointDescription &j = link.joint;
      poses[i] = poses[link.parent] * j.origin;
      if (j.type == JointType::revolute) {
         double q;
         if (j.actuated_index >= 0) q = joints[j.actuated_index];
         else q = j.ratio * joints[links_[j.coupled_to].joint.actuated_index] + j.offset;
         poses[i].linear() = poses[i].linear() * Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
      }
   }
}

std::vector<Eigen::Isometry3d> HandModel::forward_kinematics(const gaze_pose_t &wrist, const std::vector<double> &joints) const {
   check_pose(wrist, "wrist");
   check_joints(joints.data(), joints.size(), "joints");
   std::vector<Eigen::Isometry3d> poses(links_.size());
   link_poses(to_isometry(wrist), joints.data(), poses.data());
   return poses;
}

std::vector<gaze_primitive_t> HandModel::primitives(const gaze_pose_t &wrist, const std::vector<double> &joints) const {
   const std::vector<Eigen::Isometry3d> poses = forward_kinematics(wrist, joints);
   std::vector<gaze_primitive_t> out;
   out.reserve(primitive_count_);
   for (size_t i = 0; i < links_.size(); ++i)
      for (const LinkPrimitive &p : links_[i].collision) {
         gaze_primitive_t g{};
         g.shape = p.shape;
         g.link = static_cast<uint32_t>(i);
         g.pose = to_pose(primitive_pose(poses[i], p));
         for (int k = 0; k < 3; ++k) g.size[k] = p.size[k];
         out.push_back(g);
      }
   return out;
}

double HandModel::travel_bound(const Eigen::Isometry3d &wrist_a, const double *joints_a, const Eigen::Isometry3d &wrist_b,
                               const double *joints_b) const noexcept {
   const double translation = (wrist_b.translation() - wrist_a.translation()).norm();
   const Eigen::Quaterniond d = Eigen::Quaterniond(wrist_a.linear()).conjugate() * Eigen::Quaterniond(wrist_b.linear());
   const double angle = 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));  // slerp's shorter arc
   double worst = 0.0;
   for (const Reach &reach : reach_) {
      double length = translation + angle * reach.from_wrist;
      for (const auto &[link, distance] : reach.from_joints) {
         const JointDescription &j = links_[link].joint;
         const int a = j.actuated_index >= 0 ? j.actuated_index : links_[j.coupled_to].joint.actuated_index;
         const double ratio = j.actuated_index >= 0 ? 1.0 : std::fabs(j.ratio);
         length += ratio * std::fabs(joints_b[a] - joints_a[a]) * distance;
      }
      worst = std::max(worst, length);
   }
   return worst;
}

} // namespace gaze
