#include "core/scene/scene_file.h"

#include "core/common/error.h"
#include "core/scene/scene_camera.h"
#include "core/scene/scene_json.h"
#include "core/scene/scene_meshes.h"
#include "core/scene/scene_object.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gaze {

using nlohmann::json;
using namespace scene_json;

namespace {

const char *const kSceneKeys[] = {"format", "table", "object", "meshes", "camera", "hand", nullptr};

std::string parse_hand(const json &value, const std::string &path, const std::string &base_dir) {
   const std::string file = resolve_scene_path(text(value, "the path of a gaze.hand/1 file", path), base_dir);
   std::error_code ignored;
   if (!std::filesystem::is_regular_file(file, ignored)) refuse(path, file + ": no such file");
   return file;
}

void check_format(const json &scene, const std::string &path, bool required) {
   if (!scene.contains("format")) {
      if (required) refuse(path + ".format", std::string("missing: a scene file starts with \"format\": \"") + kSceneFormat + "\"");
      return;
   }
   const json &f = scene["format"];
   if (!f.is_string() || f.get<std::string>() != kSceneFormat)
      refuse(path + ".format", f.dump() + " is not \"" + kSceneFormat + "\"");
}

Scene parse_checked(const json &scene, const std::string &path, const std::string &base_dir, bool format_required) {
   require_object(scene, path);
   refuse_unknown_keys(scene, kSceneKeys, path);
   check_format(scene, path, format_required);
   Scene out;
   if (scene.contains("table")) out.table = parse_scene_table(scene["table"], path + ".table");
   if (scene.contains("object")) out.object = parse_scene_object(scene["object"], path + ".object", base_dir);
   if (scene.contains("meshes")) {
      const json &meshes = scene["meshes"];
      if (!meshes.is_array()) refuse(path + ".meshes", "expected an array of mesh entries, got " + meshes.dump());
      for (size_t i = 0; i < meshes.size(); ++i)
         out.meshes.push_back(parse_scene_mesh(meshes[i], path + ".meshes[" + std::to_string(i) + "]", base_dir));
   }
   if (scene.contains("camera")) out.camera = parse_scene_camera(scene["camera"], path + ".camera");
   if (scene.contains("hand")) out.hand = parse_hand(scene["hand"], path + ".hand", base_dir);
   return out;
}

} // namespace

Scene parse_scene(const json &scene, const std::string &path, const std::string &base_dir) {
   return parse_checked(scene, path, base_dir, false);
}

Scene load_scene_file(const std::string &file) {
   std::error_code ec;
   if (!std::filesystem::exists(file, ec)) fail(GAZE_ERROR_NOT_FOUND, file + ": no such scene file");
   if (std::filesystem::is_directory(file, ec)) fail(GAZE_ERROR_IO, file + ": is a folder, not a scene file");
   std::ifstream in(file, std::ios::binary);
   std::stringstream bytes;
   if (!in || !(bytes << in.rdbuf())) fail(GAZE_ERROR_IO, file + ": cannot read the scene file");
   json scene;
   try {
      scene = json::parse(bytes.str());
   } catch (const json::parse_error &e) {
      fail(GAZE_ERROR_CONFIG, file + ": not valid JSON (byte " + std::to_string(e.byte) + "): " + e.what());
   }
   const std::string folder = std::filesystem::absolute(file, ec).parent_path().string();
   try {
      return parse_checked(scene, "scene", folder, true);
   } catch (const Error &e) {
      fail(e.status(), file + ": " + e.what());
   }
}

Scene scene_from_config(const json &value, const std::string &path) {
   if (value.is_string()) {
      if (value.get<std::string>().empty()) refuse(path, "expected a scene object or the path of a scene file, got \"\"");
      return load_scene_file(value.get<std::string>());
   }
   if (!value.is_object()) refuse(path, "expected a scene object or the path of a scene file, got " + value.dump());
   return parse_scene(value, path);
}

} // namespace gaze
