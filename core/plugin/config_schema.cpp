#include "core/plugin/config_schema.h"

#include "core/common/error.h"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

namespace gaze {

using nlohmann::json;

const char *param_type_name(gaze_param_type_t type) noexcept {
   switch (type) {
   case GAZE_PARAM_NUMBER: return "number";
   case GAZE_PARAM_INTEGER: return "integer";
   case GAZE_PARAM_BOOLEAN: return "boolean";
   case GAZE_PARAM_STRING: return "string";
   case GAZE_PARAM_JSON: return "json";
   default: return "invalid";
   }
}

namespace {

/// Integers print exactly, other numbers with enough digits to tell them apart.
std::string number_text(double v) {
   std::ostringstream os;
   if (std::isfinite(v) && std::floor(v) == v && std::fabs(v) < 1e18) os << static_cast<long long>(v);
   else os << std::setprecision(15) << v;
   return os.str();
}

std::string range_text(const gaze_param_descriptor_t &p) {
   return "[" + number_text(p.min_value) + ", " + number_text(p.max_value) + "]";
}

std::string choices_text(const char *const *choices) {
   std::string text;
   for (const char *const *c = choices; *c; ++c) text += std::string(text.empty() ? "" : ", ") + "\"" + *c + "\"";
   return text;
}

/// Returns an empty string when `value` fits `param`, else the reason it does not.
std::string mismatch(const gaze_param_descriptor_t &param, const json &value) {
   switch (param.type) {
   case GAZE_PARAM_NUMBER:
      if (!value.is_number()) return "expected a number, got " + value.dump();
      if (!std::isfinite(value.get<double>())) return "expected a finite number";
      if (value.get<double>() < param.min_value || value.get<double>() > param.max_value) {
         return value.dump() + " is outside " + range_text(param);
      }
      return {};
   case GAZE_PARAM_INTEGER: {
      bool integral = value.is_number_integer();
      if (value.is_number_float()) {
         const double d = value.get<double>();
         integral = std::isfinite(d) && std::floor(d) == d;
      }
      if (!integral) return "expected an integer, got " + value.dump();
      const double d = value.get<double>();
      if (d < param.min_value || d > param.max_value) {
         return value.dump() + " is outside " + range_text(param);
      }
      return {};
   }
   case GAZE_PARAM_BOOLEAN:
      return value.is_boolean() ? std::string() : "expected true or false, got " + value.dump();
   case GAZE_PARAM_STRING:
      if (!value.is_string()) return "expected a string, got " + value.dump();
      if (param.choices) {
         for (const char *const *c = param.choices; *c; ++c)
            if (value.get<std::string>() == *c) return {};
         return value.dump() + " is not one of " + choices_text(param.choices);
      }
      return {};
   case GAZE_PARAM_JSON: return {};
   default: return "the plugin declares an invalid type for this key";
   }
}

std::string component_id(const gaze_component_descriptor_t &d) { return d.id ? d.id : "(no id)"; }

} // namespace

void check_param_descriptors(const gaze_component_descriptor_t &d) {
   if (d.param_count > 0 && !d.params)
      fail(GAZE_ERROR_PLUGIN_FAULT, component_id(d) + ": descriptor declares " + std::to_string(d.param_count) +
                                        " params but params is NULL");
   std::set<std::string> names;
   for (uint32_t i = 0; i < d.param_count; ++i) {
      const gaze_param_descriptor_t &p = d.params[i];
      const std::string where = component_id(d) + ": param " + std::to_string(i);
      if (!p.name || !*p.name) fail(GAZE_ERROR_PLUGIN_FAULT, where + " has no name");
      const std::string key = where + " \"" + p.name + "\"";
      if (!names.insert(p.name).second) fail(GAZE_ERROR_PLUGIN_FAULT, key + " is declared twice");
      if (p.type < GAZE_PARAM_NUMBER || p.type > GAZE_PARAM_JSON)
         fail(GAZE_ERROR_PLUGIN_FAULT, key + " has invalid type " + std::to_string(p.type));
      if ((p.type == GAZE_PARAM_NUMBER || p.type == GAZE_PARAM_INTEGER) &&
          !(p.min_value <= p.max_value))
         fail(GAZE_ERROR_PLUGIN_FAULT, key + " has an empty range");
      if (!p.default_json) fail(GAZE_ERROR_PLUGIN_FAULT, key + " has no default");
      json value = json::parse(p.default_json, nullptr, false);
      if (value.is_discarded()) fail(GAZE_ERROR_PLUGIN_FAULT, key + " default is not JSON: " + p.default_json);
      const std::string why = mismatch(p, value);
      if (!why.empty()) fail(GAZE_ERROR_PLUGIN_FAULT, key + " default does not fit: " + why);
   }
}

json effective_config(const gaze_component_descriptor_t &d, const char *config_json) {
   const std::string id = component_id(d);
   json config = json::object();
   if (config_json && *config_json) {
      try {
         config = json::parse(config_json);
      } catch (const json::parse_error &e) {
         fail(GAZE_ERROR_CONFIG, id + ": config is not valid JSON (byte " + std::to_string(e.byte) + "): " + e.what());
      }
      if (!config.is_object()) fail(GAZE_ERROR_CONFIG, id + ": config must be a JSON object, got " + config.dump());
   }
   for (const auto &item : config.items()) {
      const gaze_param_descriptor_t *param = nullptr;
      for (uint32_t i = 0; i < d.param_count; ++i)
         if (item.key() == d.params[i].name) param = &d.params[i];
      if (!param) {
         std::string known;
         for (uint32_t i = 0; i < d.param_count; ++i) known += std::string(known.empty() ? "" : ", ") + d.params[i].name;
         fail(GAZE_ERROR_CONFIG, id + ": unknown config key \"" + item.key() + "\" (known keys: " +
                                     (known.empty() ? "none" : known) + ")");
      }
      const std::string why = mismatch(*param, item.value());
      if (!why.empty()) fail(GAZE_ERROR_CONFIG, id + ": config key \"" + item.key() + "\": " + why);
   }
   for (uint32_t i = 0; i < d.param_count; ++i)
      if (!config.contains(d.params[i].name)) config[d.params[i].name] = json::parse(d.params[i].default_json);
   return config;
}

json params_as_json(const gaze_component_descriptor_t &d) {
   json params = json::array();
   for (uint32_t i = 0; i < d.param_count; ++i) {
      const gaze_param_descriptor_t &p = d.params[i];
      json entry = {{"name", p.name}, {"type", param_type_name(p.type)},
                    {"default", json::parse(p.default_json, nullptr, false)},
                    {"description", p.description ? p.description : ""}};
      if (p.type == GAZE_PARAM_NUMBER || p.type == GAZE_PARAM_INTEGER) {
         entry["min"] = p.min_value;
         entry["max"] = p.max_value;
      }
      if (p.type == GAZE_PARAM_STRING && p.choices) {
         entry["choices"] = json::array();
         for (const char *const *c = p.choices; *c; ++c) entry["choices"].push_back(*c);
      }
      params.push_back(entry);
   }
   return params;
}

} // namespace gaze
