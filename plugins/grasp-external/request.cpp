#include "plugins/grasp-external/request.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace gaze::external {

namespace {

/// A non-finite value (a sensor's undefined normal) has no JSON number: it is sent as null.
void append_float(std::string &out, float value) {
   if (!std::isfinite(value)) {
      out += "null";
      return;
   }
   char text[32];
   const std::to_chars_result r = std::to_chars(text, text + sizeof text, value);
   out.append(text, r.ec == std::errc() ? static_cast<size_t>(r.ptr - text) : 0);
}

/// `[[a, b, c], ...]` of `values`, `width` floats a row.
void append_rows(std::string &out, const std::vector<float> &values, size_t width) {
   out += '[';
   for (size_t i = 0; i < values.size(); i += width) {
      out += i == 0 ? "[" : ", [";
      for (size_t k = 0; k < width; ++k) {
         if (k) out += ", ";
         append_float(out, values[i + k]);
      }
      out += ']';
   }
   out += ']';
}

} // namespace

std::string write_request(const RequestHeader &header, const sdk::CloudCopy &cloud, const nlohmann::json &hand,
                          const HandShape &shape) {
   const nlohmann::json info = {{"name", shape.name}, {"joint_count", shape.joint_count}, {"link_count", shape.link_count}};
   const nlohmann::json origin = {cloud.sensor_origin.x, cloud.sensor_origin.y, cloud.sensor_origin.z};
   std::string out;
   out.reserve(64 * cloud.size() * (1 + cloud.has_normals() + cloud.has_curvatures()) + (1 << 16));
   out += "{\"protocol\": ";
   out += nlohmann::json(kProtocol).dump();
   out += ", \"seed\": " + std::to_string(header.seed);
   out += ", \"max_grasps\": " + std::to_string(header.max_grasps);
   out += ", \"time_limit\": " + nlohmann::json(header.time_limit).dump();
   out += ",\n \"hand_info\": " + info.dump();
   out += ",\n \"hand\": " + hand.dump();
   // Γ last: the largest part, so a reader sees everything else first.
   out += ",\n \"cloud\": {\"sensor_origin\": " + origin.dump() + ", \"points\": ";
   append_rows(out, cloud.positions, 3);
   out += ", \"normals\": ";
   if (cloud.has_normals()) append_rows(out, cloud.normals, 3);
   else out += "null";
   out += ", \"curvatures\": ";
   if (cloud.has_curvatures()) append_rows(out, cloud.curvatures, 5);
   else out += "null";
   out += "}}\n";
   return out;
}

} // namespace gaze::external
