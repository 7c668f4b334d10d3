#include "plugins/grasp-oneshot/demonstration.h"

#include "core/common/error.h"
#include "core/objects/mesh_builder.h"
#include "core/world/world.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace gaze::oneshot {

namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string &source, const std::string &key, const std::string &why) {
   fail(GAZE_ERROR_CONFIG, source + ": " + key + ": " + why);
}

double number(const json &j, const std::string &source, const std::string &key) {
   if (!j.is_number() || !std::isfinite(j.get<double>())) bad(source, key, "not a finite number");
   return j.get<double>();
}

std::vector<double> numbers(const json &j, size_t n, const std::string &source, const std::string &key) {
   if (!j.is_array() || (n > 0 && j.size() != n)) bad(source, key, "not an array of " + std::to_string(n) + " numbers");
   std::vector<double> out;
   for (size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], source, key + "[" + std::to_string(i) + "]"));
   return out;
}

const json &need(const json &j, const char *key, const std::string &source, const std::string &at) {
   if (!j.is_object() || !j.contains(key)) bad(source, at.empty() ? key : at + "." + key, "missing");
   return j[key];
}

TriangleMesh shape_mesh(const DemonstrationFile &d) {
   if (d.shape == "cylinder") return cylinder_mesh(d.radius, 0.0, d.height, 96);
   TriangleMesh box = box_mesh(d.size / 2);
   for (size_t v = 0; v < box.vertex_count(); ++v) box.vertices[3 * v + 2] += static_cast<float>(d.size.z() / 2);
   return box;
}

} // namespace

DemonstrationFile demonstration_from_json(const json &j, const std::string &source) {
   if (!j.is_object()) bad(source, "(top level)", "not a JSON object");
   for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "format" && it.key() != "grasp_type" && it.key() != "shape" && it.key() != "views" &&
          it.key() != "spacing" && it.key() != "waypoints" && it.key() != "parameters" && it.key() != "comment")
         bad(source, it.key(), "unknown key");
   const json &format = need(j, "format", source, "");
   if (!format.is_string() || format.get<std::string>() != "gaze.grasp-demo/1") bad(source, "format", "expected \"gaze.grasp-demo/1\"");
   DemonstrationFile d;
   const json &type = need(j, "grasp_type", source, "");
   if (!type.is_string() || type.get<std::string>().empty()) bad(source, "grasp_type", "not a non-empty string");
   d.demonstration.grasp_type = type.get<std::string>();
   const json &shape = need(j, "shape", source, "");
   const json &kind = need(shape, "type", source, "shape");
   if (!kind.is_string()) bad(source, "shape.type", "not a string");
   d.shape = kind.get<std::string>();
   if (d.shape == "cylinder") {
      d.radius = number(need(shape, "radius", source, "shape"), source, "shape.radius");
      d.height = number(need(shape, "height", source, "shape"), source, "shape.height");
      if (!(d.radius > 0) || !(d.height > 0)) bad(source, "shape", "radius and height must be > 0");
   } else if (d.shape == "box") {
      const std::vector<double> s = numbers(need(shape, "size", source, "shape"), 3, source, "shape.size");
      d.size = Eigen::Vector3d(s[0], s[1], s[2]);
      if (!(d.size.minCoeff() > 0)) bad(source, "shape.size", "edges must be > 0");
   } else {
      bad(source, "shape.type", "\"" + d.shape + "\" is neither cylinder nor box");
   }
   const json &views = need(j, "views", source, "");
   if (!views.is_array() || views.empty()) bad(source, "views", "not a non-empty array of sensor origins");
   for (size_t i = 0; i < views.size(); ++i) {
      const std::vector<double> v = numbers(views[i], 3, source, "views[" + std::to_string(i) + "]");
      d.views.emplace_back(v[0], v[1], v[2]);
   }
   if (j.contains("spacing")) d.spacing = number(j["spacing"], source, "spacing");
   if (!(d.spacing >= 5e-4 && d.spacing <= 0.02)) bad(source, "spacing", "must lie in [0.0005, 0.02] m");
   const json &waypoints = need(j, "waypoints", source, "");
   if (!waypoints.is_array() || waypoints.size() < 2) bad(source, "waypoints", "needs ≥ 2 waypoints (pre-grasp … grasp)");
   for (size_t i = 0; i < waypoints.size(); ++i) {
      const std::string at = "waypoints[" + std::to_string(i) + "]";
      const json &wrist = need(waypoints[i], "wrist", source, at);
      const std::vector<double> p = numbers(need(wrist, "position", source, at + ".wrist"), 3, source, at + ".wrist.position");
      const std::vector<double> q = numbers(need(wrist, "orientation", source, at + ".wrist"), 4, source, at + ".wrist.orientation");
      Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
      if (std::fabs(rotation.norm() - 1.0) > 1e-6) bad(source, at + ".wrist.orientation", "not a unit quaternion (x y z w)");
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = rotation.normalized().toRotationMatrix();
      pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
      d.demonstration.wrists.push_back(pose);
      d.demonstration.joints.push_back(numbers(need(waypoints[i], "joints", source, at), 0, source, at + ".joints"));
   }
   if (j.contains("parameters")) {
      const json &p = j["parameters"];
      if (!p.is_object()) bad(source, "parameters", "not an object");
      if (p.contains("contact_distance")) d.parameters.contact_distance = number(p["contact_distance"], source, "parameters.contact_distance");
      if (p.contains("lambda")) d.parameters.lambda = number(p["lambda"], source, "parameters.lambda");
      if (p.contains("min_points")) d.parameters.min_points = static_cast<uint32_t>(std::max(0.0, number(p["min_points"], source, "parameters.min_points")));
      if (p.contains("max_kernels")) d.parameters.max_kernels = static_cast<uint32_t>(std::max(1.0, number(p["max_kernels"], source, "parameters.max_kernels")));
   }
   return d;
}

DemonstrationFile load_demonstration(const std::string &path) {
   std::error_code ec;
   if (!std::filesystem::exists(path, ec)) fail(GAZE_ERROR_NOT_FOUND, path + ": no such demonstration file");
   std::ifstream in(path);
   if (!in) fail(GAZE_ERROR_IO, path + ": cannot open");
   std::stringstream text;
   text << in.rdbuf();
   json j;
   try {
      j = json::parse(text.str());
   } catch (const json::parse_error &e) {
      fail(GAZE_ERROR_CONFIG, path + ": not JSON (byte " + std::to_string(e.byte) + ")");
   }
   return demonstration_from_json(j, path);
}

std::vector<FeaturePoint> training_cloud(const DemonstrationFile &demo) {
   const TriangleMesh mesh = shape_mesh(demo);
   // Area-weighted surface samples, reproducible (fixed seed).
   std::mt19937_64 rng(20160101);
   std::uniform_real_distribution<double> unit(0.0, 1.0);
   std::vector<Eigen::Vector3d> points, normals;
   for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      Eigen::Vector3d v[3];
      for (int k = 0; k < 3; ++k) {
         const uint32_t i = mesh.triangles[3 * t + k];
         v[k] = Eigen::Vector3d(mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]);
      }
      const Eigen::Vector3d cross = (v[1] - v[0]).cross(v[2] - v[0]);
      const double expected = 0.5 * cross.norm() / (demo.spacing * demo.spacing);
      const int n = static_cast<int>(std::floor(expected + unit(rng)));
      for (int s = 0; s < n; ++s) {
         double a = unit(rng), b = unit(rng);
         if (a + b > 1) {
            a = 1 - a;
            b = 1 - b;
         }
         points.push_back(v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]));
         normals.push_back(cross.normalized());
      }
   }
   WorldConfig config;
   config.perception.table.enabled = false;  // the training shape stands alone
   World world(config);
   for (const Eigen::Vector3d &origin : demo.views) {
      std::vector<float> xyz;
      for (size_t i = 0; i < points.size(); ++i)
         if (normals[i].dot(origin - points[i]) > 0)  // faces the sensor: visible on a convex shape
            for (int a = 0; a < 3; ++a) xyz.push_back(static_cast<float>(points[i][a]));
      gaze_cloud_t cloud{};
      cloud.count = xyz.size() / 3;
      cloud.stride = 3 * sizeof(float);
      cloud.positions = xyz.data();
      cloud.sensor_origin = {origin.x(), origin.y(), origin.z()};
      world.integrate_cloud(cloud);
   }
   const gaze_cloud_t gamma = world.object_cloud().as_cloud();
   const size_t stride = gamma.stride / sizeof(float);
   return feature_cloud(gamma.positions, stride, gamma.normals, stride, gamma.curvatures, stride, gamma.count);
}

} // namespace gaze::oneshot
