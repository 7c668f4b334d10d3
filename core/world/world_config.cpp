#include "core/world/world_config.h"

#include "core/common/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace gaze {

namespace {

using nlohmann::json;

[[noreturn]] void config_error(const std::string &key, const std::string &why) {
   fail(GAZE_ERROR_CONFIG, key + ": " + why);
}

void refuse_unknown_keys(const json &object, const std::string &path, const std::set<std::string> &known) {
   if (!object.is_object()) config_error(path, "expected a JSON object, got " + object.dump());
   for (const auto &item : object.items())
      if (!known.count(item.key())) {
         std::string list;
         for (const std::string &k : known) list += (list.empty() ? "" : ", ") + k;
         config_error(path + "." + item.key(), "unknown key (known: " + list + ")");
      }
}

double number(const json &object, const std::string &path, const char *key, double fallback) {
   if (!object.contains(key)) return fallback;
   const json &value = object.at(key);
   if (!value.is_number() || !std::isfinite(value.get<double>()))
      config_error(path + "." + key, "expected a finite number, got " + value.dump());
   return value.get<double>();
}

std::array<double, 3> point(const json &object, const std::string &path, const char *key, std::array<double, 3> fallback) {
   if (!object.contains(key)) return fallback;
   const json &value = object.at(key);
   if (!value.is_array() || value.size() != 3) config_error(path + "." + key, "expected [x, y, z], got " + value.dump());
   std::array<double, 3> p{};
   for (size_t i = 0; i < 3; ++i) {
      if (!value[i].is_number() || !std::isfinite(value[i].get<double>()))
         config_error(path + "." + key + "[" + std::to_string(i) + "]", "expected a finite number, got " + value[i].dump());
      p[i] = value[i].get<double>();
   }
   return p;
}

/// Turns an argument error of a check into a config error naming the same field.
template <class Check>
void as_config_error(Check &&check) {
   try {
      check();
   } catch (const Error &e) {
      if (e.status() == GAZE_ERROR_INVALID_ARGUMENT) fail(GAZE_ERROR_CONFIG, e.what());
      throw;
   }
}

} // namespace

void check_world_config(const WorldConfig &c) {
   if (!(std::isfinite(c.resolution) && c.resolution > 0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "world.resolution " + std::to_string(c.resolution) + " must be a positive number");
   // OctoMap's keys are 16 bits centred on 0: coordinates must lie within ±32768 voxels.
   const double reach = 32767.0 * c.resolution;
   for (int a = 0; a < 3; ++a) {
      const char *axis = a == 0 ? "x" : a == 1 ? "y" : "z";
      const double lo = c.workspace_min[a], hi = c.workspace_max[a];
      if (!std::isfinite(lo) || !std::isfinite(hi))
         fail(GAZE_ERROR_INVALID_ARGUMENT, std::string("world.workspace: ") + axis + " bounds are not finite");
      if (!(lo < hi))
         fail(GAZE_ERROR_INVALID_ARGUMENT, std::string("world.workspace: ") + axis + " min " + std::to_string(lo) +
                                               " must be below max " + std::to_string(hi));
      if (lo < -reach || hi > reach)
         fail(GAZE_ERROR_INVALID_ARGUMENT, std::string("world.workspace: ") + axis + " range [" + std::to_string(lo) + ", " +
                                               std::to_string(hi) + "] leaves OctoMap's key range ±" + std::to_string(reach) +
                                               " m at resolution " + std::to_string(c.resolution));
   }
   check_sensor_model(c.sensor, "world.sensor");
   if (std::isnan(c.max_range)) fail(GAZE_ERROR_INVALID_ARGUMENT, "world.max_range is NaN (use a negative value for no limit)");
   check_collision_parameters(c.collision, "world.collision");
   if (!(std::isfinite(c.contact_radius) && c.contact_radius >= 0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "world.collision.contact_radius " + std::to_string(c.contact_radius) +
                                            " must be a finite number ≥ 0 (metres)");
}

WorldConfig world_config_from_json(const json &j) {
   WorldConfig c;
   const std::string path = "world";
   refuse_unknown_keys(j, path, {"resolution", "workspace_min", "workspace_max", "sensor", "max_range",
                                 "collision", "perception", "hand"});
   c.resolution = number(j, path, "resolution", c.resolution);
   c.workspace_min = point(j, path, "workspace_min", c.workspace_min);
   c.workspace_max = point(j, path, "workspace_max", c.workspace_max);
   c.max_range = number(j, path, "max_range", c.max_range);
   if (j.contains("sensor")) {
      const json &s = j.at("sensor");
      const std::string sp = path + ".sensor";
      refuse_unknown_keys(s, sp, {"prob_hit", "prob_miss", "clamping_min", "clamping_max", "occupancy_threshold"});
      c.sensor.prob_hit = number(s, sp, "prob_hit", c.sensor.prob_hit);
      c.sensor.prob_miss = number(s, sp, "prob_miss", c.sensor.prob_miss);
      c.sensor.clamping_min = number(s, sp, "clamping_min", c.sensor.clamping_min);
      c.sensor.clamping_max = number(s, sp, "clamping_max", c.sensor.clamping_max);
      c.sensor.occupancy_threshold = number(s, sp, "occupancy_threshold", c.sensor.occupancy_threshold);
   }

   if (j.contains("collision")) {
      const json &s = j.at("collision");
      const std::string cp = path + ".collision";
      refuse_unknown_keys(s, cp, {"model", "p_free", "p_unknown", "contact_radius"});
      if (s.contains("model")) {
         const json &v = s.at("model");
         if (v == "literal") c.collision.model = CollisionModel::literal;
         else if (v == "classified") c.collision.model = CollisionModel::classified;
         else config_error(cp + ".model", "expected \"literal\" or \"classified\", got " + v.dump());
      }
      c.collision.p_free = number(s, cp, "p_free", c.collision.p_free);
      c.collision.p_unknown = number(s, cp, "p_unknown", c.collision.p_unknown);
      c.contact_radius = number(s, cp, "contact_radius", c.contact_radius);
   }
   if (j.contains("hand")) {
      const json &v = j.at("hand");
      if (!v.is_string()) config_error(path + ".hand", "expected the path of a gaze.hand/1 file (or \"\" for none), got " + v.dump());
      c.hand = v.get<std::string>();
   }
   if (j.contains("perception")) c.perception = perception_config_from_json(j.at("perception"));
   as_config_error([&] { check_world_config(c); });
   return c;
}

json world_config_to_json(const WorldConfig &c) {
   return json{{"resolution", c.resolution},
               {"workspace_min", c.workspace_min},
               {"workspace_max", c.workspace_max},
               {"sensor",
                {{"prob_hit", c.sensor.prob_hit},
                 {"prob_miss", c.sensor.prob_miss},
                 {"clamping_min", c.sensor.clamping_min},
                 {"clamping_max", c.sensor.clamping_max},
                 {"occupancy_threshold", c.sensor.occupancy_threshold}}},
               {"max_range", c.max_range},
               {"collision",
                {{"model", collision_model_name(c.collision.model)},
                 {"p_free", c.collision.p_free},
                 {"p_unknown", c.collision.p_unknown},
                 {"contact_radius", c.contact_radius}}},
               {"hand", c.hand},
               {"perception", perception_config_to_json(c.perception)}};
}

} // namespace gaze
