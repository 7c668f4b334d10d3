#include "core/scene/scene_camera.h"

#include "core/scene/scene_json.h"

namespace gaze {

using nlohmann::json;
using namespace scene_json;

namespace {

struct CameraModel {
   const char *name;
   gaze_intrinsics_t (*intrinsics)() noexcept;
};

const CameraModel kModels[] = {{"carmine", &carmine_intrinsics}};

const char *const kProfiles[] = {"nguyen2012", "ideal", nullptr};

uint32_t image_side(const json &value, const std::string &path) {
   if (!value.is_number_integer() || value.get<long long>() < 1 || value.get<long long>() > kMaxSceneImageSide)
      refuse(path, "expected an integer number of pixels in [1, " + std::to_string(kMaxSceneImageSide) + "], got " + value.dump());
   return static_cast<uint32_t>(value.get<long long>());
}

gaze_intrinsics_t parse_intrinsics(const json &value, gaze_intrinsics_t k, const std::string &path) {
   require_object(value, path);
   static const char *const kKeys[] = {"width", "height", "fx", "fy", "cx", "cy", "min_range", "max_range", nullptr};
   refuse_unknown_keys(value, kKeys, path);
   if (value.contains("width")) k.width = image_side(value["width"], path + ".width");
   if (value.contains("height")) k.height = image_side(value["height"], path + ".height");
   if (value.contains("fx")) k.fx = positive_number(value["fx"], path + ".fx");
   if (value.contains("fy")) k.fy = positive_number(value["fy"], path + ".fy");
   if (value.contains("cx")) k.cx = finite_number(value["cx"], path + ".cx");
   if (value.contains("cy")) k.cy = finite_number(value["cy"], path + ".cy");
   if (value.contains("min_range")) {
      k.min_range = finite_number(value["min_range"], path + ".min_range");
      if (!(k.min_range >= 0)) refuse(path + ".min_range", "must be >= 0 metres, got " + value["min_range"].dump());
   }
   if (value.contains("max_range")) k.max_range = positive_number(value["max_range"], path + ".max_range");
   if (!(k.min_range < k.max_range))
      refuse(path, "min_range " + json(k.min_range).dump() + " must be less than max_range " + json(k.max_range).dump());
   return k;
}

} // namespace

std::vector<std::string> scene_camera_models() {
   std::vector<std::string> names;
   for (const CameraModel &m : kModels) names.emplace_back(m.name);
   return names;
}

SceneCamera parse_scene_camera(const json &value, const std::string &path) {
   require_object(value, path);
   static const char *const kKeys[] = {"model", "profile", "dropout", "transparent_dropout", "intrinsics", nullptr};
   refuse_unknown_keys(value, kKeys, path);
   SceneCamera camera;
   if (value.contains("model")) {
      const json &m = value["model"];
      const CameraModel *found = nullptr;
      for (const CameraModel &model : kModels)
         if (m.is_string() && m.get<std::string>() == model.name) found = &model;
      if (!found) {
         std::string names;
         for (const CameraModel &model : kModels) names += std::string(names.empty() ? "\"" : ", \"") + model.name + "\"";
         refuse(path + ".model", m.dump() + " is not a camera model (known: " + names + ")");
      }
      camera.model = found->name;
      camera.intrinsics = found->intrinsics();
   }
   if (value.contains("profile")) {
      const json &p = value["profile"];
      if (!p.is_string() || !listed(kProfiles, p.get<std::string>()))
         refuse(path + ".profile", p.dump() + " is not a sensor profile (known: " + list_text(kProfiles) + ")");
      camera.profile = p.get<std::string>();
   }
   if (value.contains("dropout")) camera.dropout = number_in(value["dropout"], 0.0, 0.2, path + ".dropout");
   if (value.contains("transparent_dropout"))
      camera.transparent_dropout = number_in(value["transparent_dropout"], 0.0, 1.0, path + ".transparent_dropout");
   if (value.contains("intrinsics")) camera.intrinsics = parse_intrinsics(value["intrinsics"], camera.intrinsics, path + ".intrinsics");
   return camera;
}

} // namespace gaze
