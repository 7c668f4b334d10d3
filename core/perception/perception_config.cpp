#include "core/perception/perception_config.h"

#include "core/common/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>

namespace gaze {

namespace {

bool finite(const gaze_vec3_t &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// The shortest text that reads back as `v` ("0.1", not "0.10000000000000001"); integers without ".0".
std::string num(double v) {
   if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
   return nlohmann::json(v).dump();
}

[[noreturn]] void refuse(gaze_status_t status, const std::string &field, double value, const std::string &why) {
   fail(status, field + " = " + num(value) + ": " + why);
}

/// Refuses unless lo ≤ value ≤ hi (lo excluded when `open_lo`).
void in_range(gaze_status_t status, const std::string &field, double value, double lo, double hi, bool open_lo,
              const char *unit) {
   const bool ok = std::isfinite(value) && (open_lo ? value > lo : value >= lo) && value <= hi;
   if (ok) return;
   std::ostringstream os;
   os << "must lie in " << (open_lo ? "(" : "[") << num(lo) << ", " << num(hi) << "]" << unit;
   refuse(status, field, value, os.str());
}

void check(const PerceptionConfig &c, const std::string &what, gaze_status_t status) {
   if (!finite(c.workspace_centre)) fail(status, what + ".workspace_centre is not finite");
   in_range(status, what + ".voxel_size", c.voxel_size, 1e-4, 0.1, false, " metres");
   in_range(status, what + ".box_padding", c.box_padding, 0.0, 1.0, false, " metres");

   const TableSegmentationConfig &t = c.table;
   const std::string tw = what + ".table";
   in_range(status, tw + ".distance_threshold", t.distance_threshold, 0.0, 0.1, true, " metres");
   in_range(status, tw + ".max_iterations", t.max_iterations, 1, 1e6, false, "");
   if (!(t.probability > 0.0 && t.probability < 1.0))
      refuse(status, tw + ".probability", t.probability, "must lie in (0, 1)");
   if (!finite(t.axis)) fail(status, tw + ".axis is not finite");
   if (std::sqrt(t.axis.x * t.axis.x + t.axis.y * t.axis.y + t.axis.z * t.axis.z) < 1e-9)
      fail(status, tw + ".axis is zero: give the table's normal direction, e.g. [0, 0, 1]");
   in_range(status, tw + ".angle_tolerance_deg", t.angle_tolerance_deg, 0.0, 60.0, true, " degrees");
   if (t.min_inliers < 3) refuse(status, tw + ".min_inliers", t.min_inliers, "must be at least 3 (a plane needs 3 points)");
   if (!std::isfinite(t.height_min)) refuse(status, tw + ".height_min", t.height_min, "must be finite");
   if (!std::isfinite(t.height_max)) refuse(status, tw + ".height_max", t.height_max, "must be finite");
   if (!(t.height_min < t.height_max)) {
      fail(status, tw + ".height_min = " + num(t.height_min) + " is not below " + tw + ".height_max = " + num(t.height_max));
   }

   const ClusterSegmentationConfig &k = c.cluster;
   const std::string kw = what + ".cluster";
   if (!(std::isfinite(k.tolerance) && k.tolerance >= c.voxel_size && k.tolerance <= 0.5)) {
      std::ostringstream os;
      os << "must lie in [voxel_size = " << num(c.voxel_size)
         << ", 0.5] metres: neighbours in the thinned view are at least a voxel apart";
      refuse(status, kw + ".tolerance", k.tolerance, os.str());
   }
   if (k.min_size < 1) refuse(status, kw + ".min_size", k.min_size, "must be at least 1");
   if (k.max_size < k.min_size) {
      std::ostringstream os;
      os << kw << ".max_size = " << k.max_size << " is below " << kw << ".min_size = " << k.min_size;
      fail(status, os.str());
   }
   if (!(std::isfinite(k.max_centre_distance) && k.max_centre_distance > 0.0))
      refuse(status, kw + ".max_centre_distance", k.max_centre_distance, "must be a finite positive distance in metres");

   const SurfaceEstimationConfig &s = c.surface;
   const std::string sw = what + ".surface";
   const auto radius = [&](const std::string &field, double r) {
      if (std::isfinite(r) && r > c.voxel_size && r <= 0.5) return;
      std::ostringstream os;
      os << "must lie in (voxel_size = " << num(c.voxel_size) << ", 0.5] metres: a neighbourhood needs more than one voxel";
      refuse(status, field, r, os.str());
   };
   radius(sw + ".normal_radius", s.normal_radius);
   radius(sw + ".curvature_radius", s.curvature_radius);
   if (s.normal_neighbours != 0 && (s.normal_neighbours < 3 || s.normal_neighbours > 1000))
      refuse(status, sw + ".normal_neighbours", s.normal_neighbours, "must be 0 (use normal_radius) or in [3, 1000]");
   if (s.curvature_method != CurvatureMethod::quadric && s.curvature_method != CurvatureMethod::pcl)
      fail(status, sw + ".curvature_method is not a known method");
}

// ---- JSON reading: every failure is GAZE_ERROR_CONFIG naming the key path --------------------------

[[noreturn]] void config_error(const std::string &field, const std::string &why) {
   fail(GAZE_ERROR_CONFIG, field + ": " + why);
}

/// Reads the keys of one JSON object into fields, refusing keys outside `known`.
class ObjectReader {
public:
   ObjectReader(const nlohmann::json &object, std::string path, std::initializer_list<const char *> known)
       : object_(object), path_(std::move(path)) {
      if (!object_.is_object()) config_error(path_, std::string("expected a JSON object, got ") + object_.type_name());
      for (auto it = object_.begin(); it != object_.end(); ++it) {
         bool found = false;
         for (const char *key : known) found = found || it.key() == key;
         if (found) continue;
         std::string list;
         for (const char *key : known) list += (list.empty() ? "" : ", ") + std::string(key);
         config_error(path_, "unknown key \"" + it.key() + "\" (known keys: " + list + ")");
      }
   }

   std::string field(const char *key) const { return path_ + "." + key; }
   const nlohmann::json *find(const char *key) const {
      const auto it = object_.find(key);
      return it == object_.end() ? nullptr : &*it;
   }

   void number(const char *key, double &into) const {
      if (const nlohmann::json *v = find(key)) {
         if (!v->is_number()) config_error(field(key), std::string("expected a number, got ") + v->type_name());
         into = v->get<double>();
         if (!std::isfinite(into)) config_error(field(key), "is not finite");
      }
   }

   template <class Unsigned>
   void integer(const char *key, Unsigned &into) const {
      if (const nlohmann::json *v = find(key)) {
         // JSON integers only: 50.0 or -1 is a mistake worth reporting, not rounding.
         // A non-negative integer parsed from text is number_unsigned; one built in C++ may be number_integer.
         const uint64_t max = std::numeric_limits<Unsigned>::max();
         const bool non_negative = v->is_number_unsigned() || (v->is_number_integer() && v->get<int64_t>() >= 0);
         if (!non_negative || v->get<uint64_t>() > max)
            config_error(field(key), "expected an integer in [0, " + std::to_string(max) + "], got " + v->dump());
         into = static_cast<Unsigned>(v->get<uint64_t>());
      }
   }

   void boolean(const char *key, bool &into) const {
      if (const nlohmann::json *v = find(key)) {
         if (!v->is_boolean()) config_error(field(key), std::string("expected true or false, got ") + v->dump());
         into = v->get<bool>();
      }
   }

   void vector(const char *key, gaze_vec3_t &into) const {
      if (const nlohmann::json *v = find(key)) {
         if (!v->is_array() || v->size() != 3)
            config_error(field(key), "expected an array of 3 numbers [x, y, z], got " + v->dump());
         double xyz[3];
         for (size_t i = 0; i < 3; ++i) {
            const std::string f = field(key) + "[" + std::to_string(i) + "]";
            if (!(*v)[i].is_number()) config_error(f, std::string("expected a number, got ") + (*v)[i].type_name());
            xyz[i] = (*v)[i].get<double>();
            if (!std::isfinite(xyz[i])) config_error(f, "is not finite");
         }
         into = {xyz[0], xyz[1], xyz[2]};
      }
   }

private:
   const nlohmann::json &object_;
   std::string path_;
};

nlohmann::json vec3_json(const gaze_vec3_t &v) { return nlohmann::json::array({v.x, v.y, v.z}); }

} // namespace

const char *curvature_method_name(CurvatureMethod method) noexcept {
   switch (method) {
   case CurvatureMethod::quadric: return "quadric";
   case CurvatureMethod::pcl: return "pcl";
   }
   return "unknown";
}

void check_perception_config(const PerceptionConfig &config, const std::string &what) {
   check(config, what, GAZE_ERROR_INVALID_ARGUMENT);
}

PerceptionConfig perception_config_from_json(const nlohmann::json &json) {
   const std::string what = "perception";
   PerceptionConfig c;
   const ObjectReader top(json, what, {"workspace_centre", "voxel_size", "box_padding", "seed", "table", "cluster", "surface"});
   top.vector("workspace_centre", c.workspace_centre);
   top.number("voxel_size", c.voxel_size);
   top.number("box_padding", c.box_padding);
   top.integer("seed", c.seed);

   if (const nlohmann::json *table = top.find("table")) {
      TableSegmentationConfig &t = c.table;
      const ObjectReader r(*table, top.field("table"),
                           {"enabled", "distance_threshold", "max_iterations", "probability", "axis", "angle_tolerance_deg",
                            "min_inliers", "height_min", "height_max", "refine", "remove_below"});
      r.boolean("enabled", t.enabled);
      r.number("distance_threshold", t.distance_threshold);
      r.integer("max_iterations", t.max_iterations);
      r.number("probability", t.probability);
      r.vector("axis", t.axis);
      r.number("angle_tolerance_deg", t.angle_tolerance_deg);
      r.integer("min_inliers", t.min_inliers);
      r.number("height_min", t.height_min);
      r.number("height_max", t.height_max);
      r.boolean("refine", t.refine);
      r.boolean("remove_below", t.remove_below);
   }
   if (const nlohmann::json *cluster = top.find("cluster")) {
      ClusterSegmentationConfig &k = c.cluster;
      const ObjectReader r(*cluster, top.field("cluster"), {"tolerance", "min_size", "max_size", "max_centre_distance"});
      r.number("tolerance", k.tolerance);
      r.integer("min_size", k.min_size);
      r.integer("max_size", k.max_size);
      r.number("max_centre_distance", k.max_centre_distance);
   }
   if (const nlohmann::json *surface = top.find("surface")) {
      SurfaceEstimationConfig &s = c.surface;
      const ObjectReader r(*surface, top.field("surface"),
                           {"normal_radius", "normal_neighbours", "curvature_radius", "curvature_method"});
      r.number("normal_radius", s.normal_radius);
      r.integer("normal_neighbours", s.normal_neighbours);
      r.number("curvature_radius", s.curvature_radius);
      if (const nlohmann::json *m = r.find("curvature_method")) {
         const std::string field = r.field("curvature_method");
         if (!m->is_string()) config_error(field, "expected \"quadric\" or \"pcl\", got " + m->dump());
         const std::string name = m->get<std::string>();
         if (name == "quadric") s.curvature_method = CurvatureMethod::quadric;
         else if (name == "pcl") s.curvature_method = CurvatureMethod::pcl;
         else config_error(field, "unknown method \"" + name + "\" (known: quadric, pcl)");
      }
   }
   check(c, what, GAZE_ERROR_CONFIG);
   return c;
}

nlohmann::json perception_config_to_json(const PerceptionConfig &c) {
   const TableSegmentationConfig &t = c.table;
   const ClusterSegmentationConfig &k = c.cluster;
   const SurfaceEstimationConfig &s = c.surface;
   return {
       {"workspace_centre", vec3_json(c.workspace_centre)},
       {"voxel_size", c.voxel_size},
       {"box_padding", c.box_padding},
       {"seed", c.seed},
       {"table",
        {{"enabled", t.enabled},
         {"distance_threshold", t.distance_threshold},
         {"max_iterations", t.max_iterations},
         {"probability", t.probability},
         {"axis", vec3_json(t.axis)},
         {"angle_tolerance_deg", t.angle_tolerance_deg},
         {"min_inliers", t.min_inliers},
         {"height_min", t.height_min},
         {"height_max", t.height_max},
         {"refine", t.refine},
         {"remove_below", t.remove_below}}},
       {"cluster",
        {{"tolerance", k.tolerance},
         {"min_size", k.min_size},
         {"max_size", k.max_size},
         {"max_centre_distance", k.max_centre_distance}}},
       {"surface",
        {{"normal_radius", s.normal_radius},
         {"normal_neighbours", s.normal_neighbours},
         {"curvature_radius", s.curvature_radius},
         {"curvature_method", curvature_method_name(s.curvature_method)}}},
   };
}

} // namespace gaze
