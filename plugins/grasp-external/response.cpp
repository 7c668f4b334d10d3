#include "plugins/grasp-external/response.h"

#include "plugins/grasp-external/request.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace gaze::external {

namespace {

using nlohmann::json;

/// The tolerance of the host on unit quaternions and normals (types.h, core/common/pose_check.h):
/// within it a value is normalised, beyond it refused.
constexpr double kUnitTolerance = 1e-3;
/// Joint values may leave their limits by rounding, as the hand model allows (HandModel::check_joints).
constexpr double kJointTolerance = 1e-9;

[[noreturn]] void fail(const std::string &path, const std::string &why) { throw ProtocolError(path + ": " + why); }

/// The value as a message shows it: its JSON text, shortened.
std::string shown(const json &value) {
   std::string text = value.dump();
   if (text.size() > 60) text = text.substr(0, 57) + "...";
   return text;
}

std::string index_path(const std::string &path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

const json &object(const json &value, const std::string &path, std::initializer_list<const char *> keys) {
   if (!value.is_object()) fail(path, "expected an object, got " + shown(value));
   for (const auto &item : value.items()) {
      bool known = false;
      for (const char *k : keys) known = known || item.key() == k;
      if (!known) {
         std::string list;
         for (const char *k : keys) list += std::string(list.empty() ? "" : ", ") + k;
         fail(path, "unknown key \"" + item.key() + "\" (known keys: " + list + ")");
      }
   }
   return value;
}

const json &required(const json &object, const char *key, const std::string &path) {
   const auto it = object.find(key);
   if (it == object.end()) fail(path, std::string("missing key \"") + key + "\"");
   return *it;
}

/// The member `key`, or nullptr when it is absent or null.
const json *optional(const json &object, const char *key) {
   const auto it = object.find(key);
   return it == object.end() || it->is_null() ? nullptr : &*it;
}

double number(const json &value, const std::string &path) {
   if (!value.is_number()) fail(path, "expected a number, got " + shown(value));
   const double d = value.get<double>();
   if (!std::isfinite(d)) fail(path, "expected a finite number, got " + shown(value));
   return d;
}

const json &array(const json &value, const std::string &path) {
   if (!value.is_array()) fail(path, "expected an array, got " + shown(value));
   return value;
}

std::vector<double> numbers(const json &value, const std::string &path, size_t count, const char *what) {
   array(value, path);
   if (value.size() != count)
      fail(path, "expected " + std::to_string(count) + " " + what + ", got " + std::to_string(value.size()));
   std::vector<double> out(count);
   for (size_t i = 0; i < count; ++i) out[i] = number(value[i], index_path(path, i));
   return out;
}

gaze_vec3_t vec3(const json &value, const std::string &path) {
   const std::vector<double> v = numbers(value, path, 3, "numbers [x, y, z]");
   return {v[0], v[1], v[2]};
}

gaze_vec3_t unit_vec3(const json &value, const std::string &path) {
   const gaze_vec3_t v = vec3(value, path);
   const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
   if (std::fabs(n - 1.0) > kUnitTolerance) fail(path, "has length " + std::to_string(n) + ", expected a unit vector (±1e-3)");
   return {v.x / n, v.y / n, v.z / n};
}

gaze_pose_t pose(const json &value, const std::string &path) {
   object(value, path, {"position", "orientation"});
   gaze_pose_t p{};
   p.position = vec3(required(value, "position", path), path + ".position");
   const std::string at = path + ".orientation";
   const std::vector<double> q = numbers(required(value, "orientation", path), at, 4, "numbers [x, y, z, w]");
   const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
   if (std::fabs(n - 1.0) > kUnitTolerance) fail(at, "has norm " + std::to_string(n) + ", expected a unit quaternion (±1e-3)");
   p.orientation = {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
   return p;
}

void check_limits(const std::vector<double> &joints, const std::string &path, const HandShape &hand) {
   if (!hand.model) return;
   for (size_t i = 0; i < joints.size(); ++i) {
      const double lo = hand.model->lower(i), hi = hand.model->upper(i);
      if (joints[i] < lo - kJointTolerance || joints[i] > hi + kJointTolerance)
         fail(index_path(path, i), std::to_string(joints[i]) + " is outside the limits [" + std::to_string(lo) + ", " +
                                       std::to_string(hi) + "] of joint \"" + hand.model->joint_name(i) + "\"");
   }
}

uint32_t link_index(const json &value, const std::string &path, uint32_t link_count) {
   if (!value.is_number_integer()) fail(path, "expected a link index (an integer), got " + shown(value));
   if (value.is_number_unsigned() ? value.get<uint64_t>() >= link_count : (value.get<int64_t>() < 0 || value.get<int64_t>() >= link_count))
      fail(path, shown(value) + " is not a link of the hand (0 ≤ link < " + std::to_string(link_count) + ")");
   return static_cast<uint32_t>(value.get<int64_t>());
}

double number_or_nan(const json &grasp, const char *key, const std::string &path) {
   const json *v = optional(grasp, key);
   return v ? number(*v, path + "." + key) : std::numeric_limits<double>::quiet_NaN();
}

PlannedGrasp read_grasp(const json &value, const std::string &path, const HandShape &hand) {
   object(value, path, {"grasp_type", "trajectory", "squeeze_joints", "log_likelihood", "quality", "clearance", "contacts",
                        "link_normals"});
   PlannedGrasp g;
   const json &type = required(value, "grasp_type", path);
   if (!type.is_string() || type.get<std::string>().empty())
      fail(path + ".grasp_type", "expected a non-empty string, got " + shown(type));
   g.grasp_type = type.get<std::string>();
   if (g.grasp_type.find('\0') != std::string::npos) fail(path + ".grasp_type", "holds a NUL character");

   const std::string tpath = path + ".trajectory";
   const json &trajectory = array(required(value, "trajectory", path), tpath);
   if (trajectory.empty()) fail(tpath, "is empty (a grasp needs ≥ 1 waypoint; the last is the grasp)");
   for (size_t w = 0; w < trajectory.size(); ++w) {
      const std::string wpath = index_path(tpath, w);
      object(trajectory[w], wpath, {"wrist", "joints"});
      PlannedGrasp::Waypoint waypoint;
      waypoint.wrist = pose(required(trajectory[w], "wrist", wpath), wpath + ".wrist");
      waypoint.joints = numbers(required(trajectory[w], "joints", wpath), wpath + ".joints", hand.joint_count,
                                "joint values (hand_info.joint_count)");
      check_limits(waypoint.joints, wpath + ".joints", hand);
      g.trajectory.push_back(std::move(waypoint));
   }
   if (const json *squeeze = optional(value, "squeeze_joints"))
      g.squeeze_joints = numbers(*squeeze, path + ".squeeze_joints", hand.joint_count, "joint values (hand_info.joint_count)");

   g.log_likelihood = number(required(value, "log_likelihood", path), path + ".log_likelihood");
   g.quality = number_or_nan(value, "quality", path);
   g.clearance = number_or_nan(value, "clearance", path);

   if (const json *contacts = optional(value, "contacts")) {
      const std::string cpath = path + ".contacts";
      array(*contacts, cpath);
      double sum = 0.0;
      for (size_t i = 0; i < contacts->size(); ++i) {
         const std::string at = index_path(cpath, i);
         const json &c = object((*contacts)[i], at, {"position", "normal", "link", "weight"});
         gaze_contact_t contact{};
         contact.position = vec3(required(c, "position", at), at + ".position");
         contact.normal = unit_vec3(required(c, "normal", at), at + ".normal");
         contact.link = link_index(required(c, "link", at), at + ".link", hand.link_count);
         contact.weight = number(required(c, "weight", at), at + ".weight");
         if (contact.weight < 0) fail(at + ".weight", shown(c["weight"]) + " is negative");
         sum += contact.weight;
         g.contacts.push_back(contact);
      }
      if (!g.contacts.empty()) {
         if (!(sum > 0)) fail(cpath, "the weights sum to 0; at least one must be positive");
         for (gaze_contact_t &c : g.contacts) c.weight /= sum;
      }
   }
   if (const json *normals = optional(value, "link_normals")) {
      const std::string npath = path + ".link_normals";
      array(*normals, npath);
      for (size_t i = 0; i < normals->size(); ++i) g.link_normals.push_back(unit_vec3((*normals)[i], index_path(npath, i)));
   }
   return g;
}

} // namespace

Response read_response(const std::string &text, const HandShape &hand, uint32_t max_grasps) {
   json document;
   try {
      document = json::parse(text);
   } catch (const json::parse_error &e) {
      throw ProtocolError("response: not valid JSON (byte " + std::to_string(e.byte) + "): " + e.what());
   } catch (const json::exception &e) {  // e.g. a number beyond double's range
      throw ProtocolError(std::string("response: not valid JSON: ") + e.what());
   }
   object(document, "response", {"protocol", "grasps", "error"});
   const json &protocol = required(document, "protocol", "response");
   if (protocol != kProtocol) fail("response.protocol", "expected \"" + std::string(kProtocol) + "\", got " + shown(protocol));
   const bool has_grasps = document.contains("grasps"), has_error = document.contains("error");
   if (has_grasps == has_error) fail("response", "expected exactly one of \"grasps\" and \"error\"");
   Response out;
   if (has_error) {
      const json &error = document["error"];
      if (!error.is_string()) fail("response.error", "expected a string, got " + shown(error));
      out.is_error = true;
      out.error = error.get<std::string>();
      return out;
   }
   const json &grasps = array(document["grasps"], "response.grasps");
   out.grasps.reserve(grasps.size());
   for (size_t i = 0; i < grasps.size(); ++i) out.grasps.push_back(read_grasp(grasps[i], index_path("response.grasps", i), hand));
   std::stable_sort(out.grasps.begin(), out.grasps.end(),
                    [](const PlannedGrasp &a, const PlannedGrasp &b) { return a.log_likelihood > b.log_likelihood; });
   if (max_grasps > 0 && out.grasps.size() > max_grasps) {
      out.dropped = out.grasps.size() - max_grasps;
      out.grasps.resize(max_grasps);
   }
   return out;
}

GraspView::GraspView(const PlannedGrasp &g) {
   waypoints_.reserve(g.trajectory.size());
   for (const PlannedGrasp::Waypoint &w : g.trajectory) {
      gaze_waypoint_t v{};
      v.wrist = w.wrist;
      v.joints = w.joints.data();
      v.joint_count = static_cast<uint32_t>(w.joints.size());
      waypoints_.push_back(v);
   }
   grasp_.grasp_type = g.grasp_type.c_str();
   grasp_.trajectory.waypoints = waypoints_.data();
   grasp_.trajectory.waypoint_count = static_cast<uint32_t>(waypoints_.size());
   grasp_.trajectory.squeeze_joint_count = static_cast<uint32_t>(g.squeeze_joints.size());
   grasp_.trajectory.squeeze_joints = g.squeeze_joints.empty() ? nullptr : g.squeeze_joints.data();
   grasp_.log_likelihood = g.log_likelihood;
   grasp_.quality = g.quality;
   grasp_.clearance = g.clearance;
   grasp_.contacts = g.contacts.empty() ? nullptr : g.contacts.data();
   grasp_.contact_count = static_cast<uint32_t>(g.contacts.size());
   grasp_.link_normals = g.link_normals.empty() ? nullptr : g.link_normals.data();
   grasp_.link_normal_count = static_cast<uint32_t>(g.link_normals.size());
}

} // namespace gaze::external
