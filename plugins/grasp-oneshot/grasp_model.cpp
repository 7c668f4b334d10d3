#include "plugins/grasp-oneshot/grasp_model.h"

#include "core/common/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gaze::oneshot {

namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string &source, const std::string &key, const std::string &why) {
   fail(GAZE_ERROR_CONFIG, source + ": " + key + ": " + why);
}

const json &member(const json &object, const char *key, const std::string &source, const std::string &path) {
   if (!object.is_object()) bad(source, path, "not an object");
   const auto it = object.find(key);
   if (it == object.end()) bad(source, path.empty() ? key : path + "." + key, "missing");
   return *it;
}

std::string join(const std::string &path, const std::string &key) { return path.empty() ? key : path + "." + key; }

double number(const json &value, const std::string &source, const std::string &path) {
   if (!value.is_number()) bad(source, path, "not a number");
   const double v = value.get<double>();
   if (!std::isfinite(v)) bad(source, path, "not finite");
   return v;
}

std::vector<double> numbers(const json &value, size_t expected, const std::string &source, const std::string &path) {
   if (!value.is_array()) bad(source, path, "not an array");
   if (expected > 0 && value.size() != expected)
      bad(source, path, "has " + std::to_string(value.size()) + " values, expected " + std::to_string(expected));
   std::vector<double> out;
   out.reserve(value.size());
   for (size_t i = 0; i < value.size(); ++i) out.push_back(number(value[i], source, path + "[" + std::to_string(i) + "]"));
   return out;
}

std::string text(const json &value, const std::string &source, const std::string &path) {
   if (!value.is_string()) bad(source, path, "not a string");
   return value.get<std::string>();
}

void check_keys(const json &object, std::initializer_list<const char *> allowed, const std::string &source,
                const std::string &path) {
   for (auto it = object.begin(); it != object.end(); ++it) {
      bool known = false;
      for (const char *a : allowed) known = known || it.key() == a;
      if (!known) bad(source, join(path, it.key()), "unknown key");
   }
}

json pose_json(const Eigen::Isometry3d &pose) {
   const Eigen::Quaterniond q(pose.linear());
   const Eigen::Vector3d t = pose.translation();
   return json{{"position", {t.x(), t.y(), t.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

Eigen::Isometry3d pose_from(const json &value, const std::string &source, const std::string &path) {
   check_keys(value, {"position", "orientation"}, source, path);
   const std::vector<double> p = numbers(member(value, "position", source, path), 3, source, join(path, "position"));
   const std::vector<double> q = numbers(member(value, "orientation", source, path), 4, source, join(path, "orientation"));
   const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
   if (std::fabs(rotation.norm() - 1.0) > 1e-6) bad(source, join(path, "orientation"), "not a unit quaternion (x y z w)");
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.linear() = rotation.normalized().toRotationMatrix();
   pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
   return pose;
}

} // namespace

json grasp_model_to_json(const GraspModel &model) {
   json contacts = json::array();
   for (const ContactModel &c : model.contacts) {
      json kernels = json::array();
      for (const ContactKernel &k : c.kernels)
         kernels.push_back({k.position.x(), k.position.y(), k.position.z(), k.orientation.x(), k.orientation.y(),
                            k.orientation.z(), k.orientation.w(), k.k1, k.k2, k.weight});
      contacts.push_back({{"link", c.link}, {"link_name", c.link_name}, {"kernels", std::move(kernels)}});
   }
   json approach = json::array();
   for (const ApproachWaypoint &w : model.approach) approach.push_back({{"wrist", pose_json(w.wrist)}, {"joints", w.joints}});
   const LearningParameters &p = model.parameters;
   json j{{"format", kGraspModelFormat},
               {"grasp_type", model.grasp_type},
               {"hand", model.hand},
               {"joint_count", model.joint_count},
               {"parameters",
                {{"contact_distance", p.contact_distance}, {"lambda", p.lambda}, {"min_points", p.min_points},
                 {"max_kernels", p.max_kernels}}},
               {"kernel_layout", "x y z qx qy qz qw k1 k2 weight"},
               {"contacts", std::move(contacts)},
               {"excluded_links", model.excluded_links},
               {"approach", std::move(approach)}};
   if (!model.squeeze.empty()) j["squeeze"] = model.squeeze;
   j["frames"] = model.gravity_signed_frames ? "gravity-signed" : "unsigned";
   return j;
}

GraspModel grasp_model_from_json(const json &j, const std::string &source) {
   if (!j.is_object()) bad(source, "(top level)", "not a JSON object");
   check_keys(j, {"format", "grasp_type", "hand", "joint_count", "parameters", "kernel_layout", "contacts",
                  "excluded_links", "approach", "squeeze", "frames"},
              source, "");
   const std::string format = text(member(j, "format", source, ""), source, "format");
   if (format != kGraspModelFormat) bad(source, "format", "is \"" + format + "\", expected \"" + kGraspModelFormat + "\"");
   GraspModel m;
   m.grasp_type = text(member(j, "grasp_type", source, ""), source, "grasp_type");
   if (m.grasp_type.empty()) bad(source, "grasp_type", "empty");
   m.hand = text(member(j, "hand", source, ""), source, "hand");
   const double joints = number(member(j, "joint_count", source, ""), source, "joint_count");
   if (joints < 1 || joints > 1000 || joints != std::floor(joints)) bad(source, "joint_count", "not a count in 1 … 1000");
   m.joint_count = static_cast<uint32_t>(joints);
   if (j.contains("parameters")) {
      const json &p = j["parameters"];
      check_keys(p, {"contact_distance", "lambda", "min_points", "max_kernels"}, source, "parameters");
      if (p.contains("contact_distance")) m.parameters.contact_distance = number(p["contact_distance"], source, "parameters.contact_distance");
      if (p.contains("lambda")) m.parameters.lambda = number(p["lambda"], source, "parameters.lambda");
      if (p.contains("min_points")) m.parameters.min_points = static_cast<uint32_t>(std::max(0.0, number(p["min_points"], source, "parameters.min_points")));
      if (p.contains("max_kernels")) m.parameters.max_kernels = static_cast<uint32_t>(std::max(0.0, number(p["max_kernels"], source, "parameters.max_kernels")));
   }
   const json &contacts = member(j, "contacts", source, "");
   if (!contacts.is_array() || contacts.empty()) bad(source, "contacts", "not a non-empty array (a model needs ≥ 1 contact model)");
   for (size_t i = 0; i < contacts.size(); ++i) {
      const std::string at = "contacts[" + std::to_string(i) + "]";
      const json &c = contacts[i];
      check_keys(c, {"link", "link_name", "kernels"}, source, at);
      ContactModel model;
      const double link = number(member(c, "link", source, at), source, at + ".link");
      if (link < 0 || link != std::floor(link) || link > 1e6) bad(source, at + ".link", "not a link index");
      model.link = static_cast<int>(link);
      model.link_name = text(member(c, "link_name", source, at), source, at + ".link_name");
      const json &kernels = member(c, "kernels", source, at);
      if (!kernels.is_array() || kernels.empty()) bad(source, at + ".kernels", "not a non-empty array");
      for (size_t k = 0; k < kernels.size(); ++k) {
         const std::string kat = at + ".kernels[" + std::to_string(k) + "]";
         const std::vector<double> v = numbers(kernels[k], 10, source, kat);
         ContactKernel kernel;
         kernel.position = Eigen::Vector3d(v[0], v[1], v[2]);
         kernel.orientation = Eigen::Quaterniond(v[6], v[3], v[4], v[5]);
         if (std::fabs(kernel.orientation.norm() - 1.0) > 1e-6) bad(source, kat, "orientation is not a unit quaternion");
         kernel.orientation.normalize();
         kernel.k1 = v[7];
         kernel.k2 = v[8];
         if (kernel.k1 < kernel.k2) bad(source, kat, "k1 < k2");
         kernel.weight = v[9];
         if (!(kernel.weight > 0)) bad(source, kat, "weight is not > 0");
         model.kernels.push_back(kernel);
      }
      if (!m.contacts.empty() && m.contacts.back().link >= model.link) bad(source, at + ".link", "links are not ascending");
      m.contacts.push_back(std::move(model));
   }
   if (j.contains("excluded_links")) {
      const json &e = j["excluded_links"];
      if (!e.is_array()) bad(source, "excluded_links", "not an array");
      for (size_t i = 0; i < e.size(); ++i) m.excluded_links.push_back(text(e[i], source, "excluded_links[" + std::to_string(i) + "]"));
   }
   const json &approach = member(j, "approach", source, "");
   if (!approach.is_array() || approach.size() < 2) bad(source, "approach", "not an array of ≥ 2 waypoints");
   for (size_t i = 0; i < approach.size(); ++i) {
      const std::string at = "approach[" + std::to_string(i) + "]";
      check_keys(approach[i], {"wrist", "joints"}, source, at);
      ApproachWaypoint w;
      w.wrist = pose_from(member(approach[i], "wrist", source, at), source, at + ".wrist");
      w.joints = numbers(member(approach[i], "joints", source, at), m.joint_count, source, at + ".joints");
      m.approach.push_back(std::move(w));
   }
   if (j.contains("squeeze")) {
      m.squeeze = numbers(j["squeeze"], m.joint_count, source, "squeeze");
   }
   if (j.contains("frames")) {
      const std::string frames = text(j["frames"], source, "frames");
      if (frames != "gravity-signed" && frames != "unsigned")
         bad(source, "frames", "is \"" + frames + "\", expected \"gravity-signed\" or \"unsigned\"");
      m.gravity_signed_frames = frames == "gravity-signed";
   }
   return m;
}

void save_grasp_model(const GraspModel &model, const std::string &path) {
   std::ofstream out(path);
   if (!out) fail(GAZE_ERROR_IO, path + ": cannot open for writing");
   out << grasp_model_to_json(model).dump(1) << '\n';
   if (!out) fail(GAZE_ERROR_IO, path + ": write failed");
}

GraspModel load_grasp_model(const std::string &path) {
   std::error_code ec;
   if (!std::filesystem::exists(path, ec)) fail(GAZE_ERROR_NOT_FOUND, path + ": no such grasp model file");
   std::ifstream in(path);
   if (!in) fail(GAZE_ERROR_IO, path + ": cannot open");
   std::stringstream buffer;
   buffer << in.rdbuf();
   json j;
   try {
      j = json::parse(buffer.str());
   } catch (const json::parse_error &e) {
      fail(GAZE_ERROR_CONFIG, path + ": not JSON (byte " + std::to_string(e.byte) + ")");
   }
   return grasp_model_from_json(j, path);
}

void check_model_for_hand(const GraspModel &model, const HandModel &hand, const std::string &source) {
   if (model.joint_count != hand.joint_count())
      fail(GAZE_ERROR_CONFIG, source + ": joint_count " + std::to_string(model.joint_count) + " differs from the hand's " +
                                  std::to_string(hand.joint_count()) + " (" + hand.name() + ")");
   for (size_t i = 0; i < model.contacts.size(); ++i) {
      const ContactModel &c = model.contacts[i];
      if (c.link >= static_cast<int>(hand.link_count()) || hand.links()[static_cast<size_t>(c.link)].name != c.link_name)
         fail(GAZE_ERROR_CONFIG, source + ": contacts[" + std::to_string(i) + "]: link " + std::to_string(c.link) + " \"" +
                                     c.link_name + "\" is not a link of the hand " + hand.name());
   }
}

} // namespace gaze::oneshot
