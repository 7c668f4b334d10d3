#include "core/scene/scene_object.h"

#include "core/common/error.h"
#include "core/objects/mesh_file.h"
#include "core/objects/object_from_mesh.h"
#include "core/objects/paper_objects.h"
#include "core/scene/scene_json.h"
#include "core/scene/scene_meshes.h"

#include <filesystem>

namespace gaze {

using nlohmann::json;
using namespace scene_json;

namespace {

const char *const kIdKeys[] = {"id", "seed", "transparent", "pose", "placement", nullptr};
const char *const kMeshKeys[] = {"mesh", "mass", "transparent", "pose", "placement", nullptr};

void object_from_id(const json &value, const std::string &path, SceneObject &out) {
   const std::string where = path + ".id";
   out.source = text(value["id"], "a paper object id such as \"mug1\"", where);
   out.seed = value.contains("seed") ? unsigned_integer(value["seed"], path + ".seed") : 0;
   try {
      out.model = make_paper_object(out.source, out.seed);
   } catch (const Error &e) {
      refuse(where, e.what());
   }
}

void object_from_file(const json &value, const std::string &path, const std::string &base_dir, SceneObject &out) {
   const std::string where = path + ".mesh";
   out.source = resolve_scene_path(text(value["mesh"], "the path of an OBJ, STL or PLY file", where), base_dir);
   const double mass = value.contains("mass") ? positive_number(value["mass"], path + ".mass") : kDefaultMeshObjectMass;
   try {
      out.model = object_from_mesh(load_mesh(out.source).mesh, std::filesystem::path(out.source).stem().string(), mass);
   } catch (const Error &e) {
      refuse(where, e.what());
   }
}

} // namespace

ObjectPlacement parse_placement(const json &value, const std::string &path) {
   require_object(value, path);
   static const char *const kKeys[] = {"seed", "yaw", "offset", nullptr};
   refuse_unknown_keys(value, kKeys, path);
   if (!value.contains("seed")) refuse(path + ".seed", "missing: a placement needs the seed it is drawn from");
   ObjectPlacement p;
   p.seed = unsigned_integer(value["seed"], path + ".seed");
   if (value.contains("yaw")) {
      const std::vector<double> yaw = number_array(value["yaw"], 2, path + ".yaw");
      if (!(yaw[0] <= yaw[1])) refuse(path + ".yaw", "expected [min, max] radians with min <= max, got " + value["yaw"].dump());
      p.yaw_min = yaw[0];
      p.yaw_max = yaw[1];
   }
   if (value.contains("offset")) {
      p.offset = finite_number(value["offset"], path + ".offset");
      if (!(p.offset >= 0)) refuse(path + ".offset", "expected a radius >= 0 metres, got " + value["offset"].dump());
   }
   return p;
}

SceneObject parse_scene_object(const json &value, const std::string &path, const std::string &base_dir) {
   require_object(value, path);
   const bool by_id = value.contains("id"), by_mesh = value.contains("mesh");
   if (by_id && by_mesh) refuse(path, "has both \"id\" and \"mesh\"; give one");
   if (!by_id && !by_mesh) refuse(path, "no object: give \"id\" (a paper object) or \"mesh\" (an OBJ, STL or PLY file)");
   refuse_unknown_keys(value, by_id ? kIdKeys : kMeshKeys, path);
   SceneObject out;
   if (value.contains("pose")) out.pose = parse_pose(value["pose"], path + ".pose");
   if (value.contains("placement")) out.placement = parse_placement(value["placement"], path + ".placement");
   if (by_id) object_from_id(value, path, out);
   else object_from_file(value, path, base_dir, out);
   if (value.contains("transparent")) out.model.transparent = boolean(value["transparent"], path + ".transparent");
   out.world_pose = out.placement ? placed_pose(out.pose, *out.placement) : out.pose;
   return out;
}

} // namespace gaze
