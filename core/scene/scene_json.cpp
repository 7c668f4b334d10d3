#include "core/scene/scene_json.h"

#include "core/common/error.h"
#include "core/common/pose_check.h"

#include <cmath>

namespace gaze::scene_json {

using nlohmann::json;

void refuse(const std::string &path, const std::string &what) { fail(GAZE_ERROR_CONFIG, path + ": " + what); }

std::string list_text(const char *const *names) {
   std::string out;
   for (const char *const *n = names; *n; ++n) out += std::string(out.empty() ? "" : ", ") + *n;
   return out;
}

bool listed(const char *const *names, const std::string &key) {
   for (const char *const *n = names; *n; ++n)
      if (key == *n) return true;
   return false;
}

void require_object(const json &value, const std::string &path) {
   if (!value.is_object()) refuse(path, "expected a JSON object, got " + value.dump());
}

void refuse_unknown_keys(const json &object, const char *const *known, const std::string &path) {
   for (const auto &item : object.items())
      if (!listed(known, item.key()))
         refuse(path + "." + item.key(), "unknown key (known keys here: " + list_text(known) + ")");
}

double finite_number(const json &value, const std::string &path) {
   if (!value.is_number()) refuse(path, "expected a number, got " + value.dump());
   const double d = value.get<double>();
   if (!std::isfinite(d)) refuse(path, "expected a finite number");
   return d;
}

double positive_number(const json &value, const std::string &path) {
   const double d = finite_number(value, path);
   if (!(d > 0)) refuse(path, "must be positive, got " + value.dump());
   return d;
}

double number_in(const json &value, double lo, double hi, const std::string &path) {
   const double d = finite_number(value, path);
   if (!(d >= lo && d <= hi)) refuse(path, value.dump() + " is outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
   return d;
}

bool boolean(const json &value, const std::string &path) {
   if (!value.is_boolean()) refuse(path, "expected true or false, got " + value.dump());
   return value.get<bool>();
}

uint64_t unsigned_integer(const json &value, const std::string &path) {
   if (!value.is_number_unsigned()) refuse(path, "expected an integer >= 0, got " + value.dump());
   return value.get<uint64_t>();
}

std::string text(const json &value, const std::string &what, const std::string &path) {
   if (!value.is_string() || value.get<std::string>().empty()) refuse(path, "expected " + what + ", got " + value.dump());
   return value.get<std::string>();
}

std::vector<double> number_array(const json &value, size_t n, const std::string &path) {
   if (!value.is_array() || value.size() != n)
      refuse(path, "expected an array of " + std::to_string(n) + " numbers, got " + value.dump());
   std::vector<double> out;
   for (size_t i = 0; i < n; ++i) out.push_back(finite_number(value[i], path + "[" + std::to_string(i) + "]"));
   return out;
}

gaze_pose_t parse_pose(const json &value, const std::string &path) {
   require_object(value, path);
   static const char *const kKeys[] = {"position", "orientation", nullptr};
   refuse_unknown_keys(value, kKeys, path);
   gaze_pose_t pose{{0, 0, 0}, {0, 0, 0, 1}};
   if (value.contains("position")) {
      const std::vector<double> p = number_array(value["position"], 3, path + ".position");
      pose.position = {p[0], p[1], p[2]};
   }
   if (value.contains("orientation")) {
      const std::string where = path + ".orientation";
      const std::vector<double> q = number_array(value["orientation"], 4, where);
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::fabs(norm - 1.0) <= kQuaternionNormTolerance))
         refuse(where, "|q| = " + std::to_string(norm) + " is not a unit quaternion (x y z w, |q| within 1e-3 of 1)");
      pose.orientation = {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
   }
   return pose;
}

} // namespace gaze::scene_json
