#include "core/views/view_set.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"

#include <cmath>
#include <sstream>

namespace gaze {

namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * (kPi / 180.0); }

std::string indexed(const std::string &what, size_t i) { return what + "[" + std::to_string(i) + "]"; }

[[noreturn]] void refuse(gaze_status_t status, const std::string &field, double value, const char *why) {
   std::ostringstream os;
   os.precision(17);
   os << field << " = " << value << ": " << why;
   fail(status, os.str());
}

void check_hemisphere(const HemisphereParameters &p, const std::string &what, gaze_status_t status) {
   if (!(std::isfinite(p.centre.x) && std::isfinite(p.centre.y) && std::isfinite(p.centre.z)))
      fail(status, what + ".centre is not finite");
   if (p.radii.empty()) fail(status, what + ".radii is empty: at least one shell is needed");
   if (p.radii.size() != p.counts.size()) {
      std::ostringstream os;
      os << what << ".radii has " << p.radii.size() << " entries but " << what << ".counts has " << p.counts.size()
         << ": one count per shell";
      fail(status, os.str());
   }
   size_t total = 0;
   for (size_t s = 0; s < p.radii.size(); ++s) {
      if (!(std::isfinite(p.radii[s]) && p.radii[s] > 0.0))
         refuse(status, indexed(what + ".radii", s), p.radii[s], "must be a finite positive distance in metres");
      if (p.counts[s] == 0) fail(status, indexed(what + ".counts", s) + " = 0: every shell needs at least one view");
      total += p.counts[s];
   }
   if (total > kMaxViews) {
      std::ostringstream os;
      os << what << ".counts add up to " << total << " views, more than the limit of " << kMaxViews;
      fail(status, os.str());
   }
   if (!(p.elevation_min_deg >= 0.0 && p.elevation_min_deg <= 90.0))
      refuse(status, what + ".elevation_min_deg", p.elevation_min_deg, "must lie in [0, 90]");
   if (!(p.elevation_max_deg >= 0.0 && p.elevation_max_deg <= 90.0))
      refuse(status, what + ".elevation_max_deg", p.elevation_max_deg, "must lie in [0, 90]");
   if (p.elevation_min_deg > p.elevation_max_deg) {
      std::ostringstream os;
      os << what << ".elevation_min_deg = " << p.elevation_min_deg << " exceeds " << what
         << ".elevation_max_deg = " << p.elevation_max_deg;
      fail(status, os.str());
   }
   if (!std::isfinite(p.azimuth_deg)) refuse(status, what + ".azimuth_deg", p.azimuth_deg, "must be finite");
   if (!std::isfinite(p.shell_azimuth_offset_deg))
      refuse(status, what + ".shell_azimuth_offset_deg", p.shell_azimuth_offset_deg, "must be finite");
}

// ---- JSON reading: every failure is GAZE_ERROR_CONFIG naming the field ----------------------------

[[noreturn]] void config_error(const std::string &field, const std::string &why) {
   fail(GAZE_ERROR_CONFIG, field + ": " + why);
}

const char *type_name(const nlohmann::json &value) { return value.type_name(); }

double number(const nlohmann::json &value, const std::string &field) {
   if (!value.is_number()) config_error(field, std::string("expected a number, got ") + type_name(value));
   const double v = value.get<double>();
   if (!std::isfinite(v)) config_error(field, "is not finite");
   return v;
}

std::vector<double> numbers(const nlohmann::json &value, const std::string &field, size_t expected_size) {
   if (!value.is_array() || (expected_size != 0 && value.size() != expected_size)) {
      std::ostringstream os;
      os << "expected an array of " << (expected_size ? std::to_string(expected_size) + " " : "") << "numbers, got ";
      if (value.is_array()) os << "an array of " << value.size();
      else os << type_name(value);
      config_error(field, os.str());
   }
   std::vector<double> out;
   out.reserve(value.size());
   for (size_t i = 0; i < value.size(); ++i) out.push_back(number(value[i], indexed(field, i)));
   return out;
}

gaze_vec3_t point(const nlohmann::json &value, const std::string &field) {
   const std::vector<double> v = numbers(value, field, 3);
   return {v[0], v[1], v[2]};
}

/// Refuses keys of `object` outside `known` (a comma-separated list for the message).
void refuse_unknown_keys(const nlohmann::json &object, const std::string &field, std::initializer_list<const char *> known,
                         const char *known_text) {
   for (auto it = object.begin(); it != object.end(); ++it) {
      bool found = false;
      for (const char *key : known) found = found || it.key() == key;
      if (!found) config_error(field, "unknown key \"" + it.key() + "\" (known keys: " + known_text + ")");
   }
}

gaze_view_t view_from_json(const nlohmann::json &entry, size_t i) {
   const std::string field = indexed("views", i);
   if (!entry.is_object()) config_error(field, std::string("expected an object, got ") + type_name(entry));
   refuse_unknown_keys(entry, field, {"position", "orientation", "look_at"}, "position, orientation, look_at");
   if (!entry.contains("position")) config_error(field, "missing key \"position\"");
   const bool has_orientation = entry.contains("orientation"), has_look_at = entry.contains("look_at");
   if (has_orientation == has_look_at)
      config_error(field, has_orientation ? "has both \"orientation\" and \"look_at\": give one"
                                          : "missing key \"orientation\" or \"look_at\"");
   gaze_view_t view{};
   view.index = static_cast<uint32_t>(i);
   view.pose.position = point(entry["position"], field + ".position");
   if (has_orientation) {
      const std::vector<double> q = numbers(entry["orientation"], field + ".orientation", 4);
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (std::fabs(norm - 1.0) > kQuaternionNormTolerance) {
         std::ostringstream os;
         os << "quaternion has norm " << norm << ", expected unit length (x, y, z, w order)";
         config_error(field + ".orientation", os.str());
      }
      view.pose.orientation = canonical_quaternion({q[0], q[1], q[2], q[3]});
   } else {
      const gaze_vec3_t target = point(entry["look_at"], field + ".look_at");
      const gaze_vec3_t &p = view.pose.position;
      if (target.x == p.x && target.y == p.y && target.z == p.z)
         config_error(field + ".look_at", "coincides with the position: nothing to look at");
      view.pose = look_at(p, target);
   }
   return view;
}

} // namespace

ViewSet::ViewSet(const std::vector<gaze_pose_t> &poses) {
   if (poses.size() > kMaxViews) {
      std::ostringstream os;
      os << "views: " << poses.size() << " poses, more than the limit of " << kMaxViews;
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   views_.reserve(poses.size());
   for (size_t i = 0; i < poses.size(); ++i) {
      check_pose(poses[i], indexed("views", i));
      gaze_view_t view{};
      view.index = static_cast<uint32_t>(i);
      view.pose.position = poses[i].position;
      view.pose.orientation = canonical_quaternion(poses[i].orientation);
      views_.push_back(view);
   }
}

const gaze_view_t &ViewSet::at(size_t position) const {
   if (position >= views_.size()) {
      std::ostringstream os;
      os << "view index " << position << " is out of range: the set has " << views_.size() << " views";
      fail(GAZE_ERROR_INVALID_ARGUMENT, os.str());
   }
   return views_[position];
}

std::vector<gaze_pose_t> ViewSet::poses() const {
   std::vector<gaze_pose_t> out;
   out.reserve(views_.size());
   for (const gaze_view_t &v : views_) out.push_back(v.pose);
   return out;
}

void check_hemisphere_parameters(const HemisphereParameters &parameters, const std::string &what) {
   check_hemisphere(parameters, what, GAZE_ERROR_INVALID_ARGUMENT);
}

HemisphereParameters hemisphere_parameters_from_json(const nlohmann::json &config) {
   const std::string what = "hemisphere";
   if (!config.is_object()) config_error(what, std::string("expected a JSON object, got ") + type_name(config));
   refuse_unknown_keys(config, what,
                       {"centre", "radii", "counts", "elevation_min_deg", "elevation_max_deg", "azimuth_deg",
                        "shell_azimuth_offset_deg"},
                       "centre, radii, counts, elevation_min_deg, elevation_max_deg, azimuth_deg, "
                       "shell_azimuth_offset_deg");
   HemisphereParameters p;
   if (config.contains("centre")) p.centre = point(config["centre"], what + ".centre");
   if (config.contains("radii")) p.radii = numbers(config["radii"], what + ".radii", 0);
   if (config.contains("counts")) {
      const nlohmann::json &counts = config["counts"];
      if (!counts.is_array()) config_error(what + ".counts", std::string("expected an array of integers, got ") + type_name(counts));
      p.counts.clear();
      for (size_t s = 0; s < counts.size(); ++s) {
         const nlohmann::json &c = counts[s];
         // JSON integers only: 17.0 or -1 is a mistake worth reporting, not rounding.
         // nlohmann keeps integers built in C++ as signed: accept those that are non-negative too.
         const bool whole = c.is_number_unsigned() || (c.is_number_integer() && c.get<int64_t>() >= 0);
         if (!whole || c.get<uint64_t>() > kMaxViews)
            config_error(indexed(what + ".counts", s),
                         "expected a view count, an integer in [1, " + std::to_string(kMaxViews) + "], got " + c.dump());
         p.counts.push_back(c.get<uint32_t>());
      }
   }
   const auto read = [&](const char *key, double &into) {
      if (config.contains(key)) into = number(config[key], what + "." + key);
   };
   read("elevation_min_deg", p.elevation_min_deg);
   read("elevation_max_deg", p.elevation_max_deg);
   read("azimuth_deg", p.azimuth_deg);
   read("shell_azimuth_offset_deg", p.shell_azimuth_offset_deg);
   check_hemisphere(p, what, GAZE_ERROR_CONFIG);
   return p;
}

nlohmann::json hemisphere_parameters_to_json(const HemisphereParameters &p) {
   return {{"centre", {p.centre.x, p.centre.y, p.centre.z}},
           {"radii", p.radii},
           {"counts", p.counts},
           {"elevation_min_deg", p.elevation_min_deg},
           {"elevation_max_deg", p.elevation_max_deg},
           {"azimuth_deg", p.azimuth_deg},
           {"shell_azimuth_offset_deg", p.shell_azimuth_offset_deg}};
}

ViewSet hemisphere_views(const HemisphereParameters &p) {
   check_hemisphere_parameters(p);
   // Fibonacci lattice on a spherical zone: sin(elevation) uniform gives equal areas (Archimedes),
   // the golden angle between consecutive azimuths spreads the points evenly around.
   const double golden = kPi * (3.0 - std::sqrt(5.0));
   const double s_min = std::sin(radians(p.elevation_min_deg));
   const double s_max = std::sin(radians(p.elevation_max_deg));
   const Eigen::Vector3d centre = to_eigen(p.centre);
   std::vector<gaze_pose_t> poses;
   for (size_t shell = 0; shell < p.radii.size(); ++shell) {
      const uint32_t n = p.counts[shell];
      const uint32_t middle = n / 2;
      const double azimuth_of_middle = radians(p.azimuth_deg + static_cast<double>(shell) * p.shell_azimuth_offset_deg);
      for (uint32_t i = 0; i < n; ++i) {
         const uint32_t k = (middle + i) % n;
         const double s = s_min + (k + 0.5) / n * (s_max - s_min);
         const double c = std::sqrt(std::max(0.0, 1.0 - s * s));
         const double azimuth = azimuth_of_middle + (static_cast<double>(k) - static_cast<double>(middle)) * golden;
         const Eigen::Vector3d direction(c * std::cos(azimuth), c * std::sin(azimuth), s);
         poses.push_back(look_at(to_vec3(centre + p.radii[shell] * direction), p.centre));
      }
   }
   return ViewSet(poses);
}

ViewSet view_set_from_json(const nlohmann::json &list) {
   if (!list.is_array()) config_error("views", std::string("expected a JSON array of views, got ") + type_name(list));
   if (list.size() > kMaxViews) config_error("views", std::to_string(list.size()) + " views, more than the limit of " +
                                                          std::to_string(kMaxViews));
   std::vector<gaze_pose_t> poses;
   poses.reserve(list.size());
   for (size_t i = 0; i < list.size(); ++i) poses.push_back(view_from_json(list[i], i).pose);
   return ViewSet(poses);
}

ViewSet view_set_from_json_text(const std::string &text) {
   nlohmann::json list;
   try {
      list = nlohmann::json::parse(text);
   } catch (const nlohmann::json::parse_error &e) {
      config_error("views", std::string("not valid JSON: ") + e.what());
   }
   return view_set_from_json(list);
}

nlohmann::json view_set_to_json(const ViewSet &views) {
   nlohmann::json list = nlohmann::json::array();
   for (const gaze_view_t &v : views.views()) {
      const gaze_pose_t &p = v.pose;
      list.push_back({{"position", {p.position.x, p.position.y, p.position.z}},
                      {"orientation", {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w}}});
   }
   return list;
}

} // namespace gaze
