#include "core/scene/scene_meshes.h"

#include "core/common/error.h"
#include "core/objects/mesh_file.h"
#include "core/objects/paper_objects.h"
#include "core/scene/scene_json.h"

#include <cmath>
#include <filesystem>
#include <limits>

namespace gaze {

using nlohmann::json;
using namespace scene_json;

namespace {

// ---- Mesh sources: each reads the keys of its row from an entry of "meshes". ----

void mesh_from_file(const json &entry, const std::string &path, const std::string &base_dir, SceneMesh &out) {
   const std::string where = path + ".mesh";
   const std::string file = resolve_scene_path(text(entry["mesh"], "the path of an OBJ, STL or PLY file", where), base_dir);
   try {
      out.mesh = load_mesh(file).mesh;  // validated, degenerate triangles dropped
   } catch (const Error &e) {
      refuse(where, e.what());
   }
}

/// One of the paper's objects (core/objects) resting on the table; "seed" picks a variation (0: paper14).
void mesh_from_object(const json &entry, const std::string &path, const std::string &, SceneMesh &out) {
   const std::string where = path + ".object";
   if (!entry["object"].is_string()) refuse(where, "expected a paper object id such as \"mug1\", got " + entry["object"].dump());
   const uint64_t seed = entry.contains("seed") ? unsigned_integer(entry["seed"], path + ".seed") : 0;
   try {
      ObjectModel model = make_paper_object(entry["object"].get<std::string>(), seed);
      out.mesh = std::move(model.mesh);
      out.transparent = model.transparent;
   } catch (const Error &e) {
      refuse(where, e.what());
   }
}

void mesh_from_arrays(const json &entry, const std::string &path, const std::string &, SceneMesh &out) {
   const std::string vpath = path + ".vertices", tpath = path + ".triangles";
   if (!entry.contains("triangles")) refuse(tpath, "missing: \"vertices\" needs \"triangles\" (three vertex indices per triangle)");
   const json &v = entry["vertices"], &t = entry["triangles"];
   if (!v.is_array() || v.empty() || v.size() % 3 != 0)
      refuse(vpath, "expected a flat array of x y z numbers (a multiple of 3, at least 3)");
   if (!t.is_array() || t.empty() || t.size() % 3 != 0)
      refuse(tpath, "expected a flat array of vertex indices (a multiple of 3, at least 3)");
   TriangleMesh mesh;
   mesh.vertices.reserve(v.size());
   for (size_t i = 0; i < v.size(); ++i) {
      const std::string at = vpath + "[" + std::to_string(i) + "]";
      const double d = finite_number(v[i], at);
      if (std::fabs(d) > std::numeric_limits<float>::max()) refuse(at, "is beyond the float range");
      mesh.vertices.push_back(static_cast<float>(d));
   }
   const size_t vertex_count = mesh.vertex_count();
   mesh.triangles.reserve(t.size());
   for (size_t i = 0; i < t.size(); ++i) {
      const std::string at = tpath + "[" + std::to_string(i) + "]";
      if (!t[i].is_number_integer()) refuse(at, "expected a vertex index (an integer), got " + t[i].dump());
      const long long index = t[i].get<long long>();
      if (index < 0 || static_cast<unsigned long long>(index) >= vertex_count)
         refuse(at, "index " + std::to_string(index) + " is out of range (" + std::to_string(vertex_count) + " vertices)");
      mesh.triangles.push_back(static_cast<uint32_t>(index));
   }
   out.mesh = std::move(mesh);
}

struct MeshSource {
   const char *key;           ///< the key that selects this source
   const char *const *keys;   ///< every key it reads, `key` first; NULL-terminated
   void (*load)(const json &entry, const std::string &path, const std::string &base_dir, SceneMesh &out);
};

const char *const kFileKeys[] = {"mesh", nullptr};
const char *const kObjectKeys[] = {"object", "seed", nullptr};
const char *const kArrayKeys[] = {"vertices", "triangles", nullptr};

const MeshSource kMeshSources[] = {
   {"mesh", kFileKeys, &mesh_from_file},
   {"object", kObjectKeys, &mesh_from_object},
   {"vertices", kArrayKeys, &mesh_from_arrays},
};

const char *const kEntryKeys[] = {"pose", "transparent", "name", nullptr};

} // namespace

std::string resolve_scene_path(const std::string &path, const std::string &base_dir) {
   if (base_dir.empty() || std::filesystem::path(path).is_absolute()) return path;
   return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

std::vector<std::string> mesh_source_keys() {
   std::vector<std::string> keys;
   for (const MeshSource &s : kMeshSources) keys.emplace_back(s.key);
   return keys;
}

SceneTable parse_scene_table(const json &value, const std::string &path) {
   require_object(value, path);
   static const char *const kKeys[] = {"enabled", "size", "thickness", "center", nullptr};
   refuse_unknown_keys(value, kKeys, path);
   SceneTable t;
   if (value.contains("enabled")) t.enabled = boolean(value["enabled"], path + ".enabled");
   if (value.contains("size")) {
      const std::vector<double> s = number_array(value["size"], 2, path + ".size");
      for (size_t i = 0; i < 2; ++i)
         if (!(s[i] > 0)) refuse(path + ".size[" + std::to_string(i) + "]", "must be positive");
      t.size_x = s[0];
      t.size_y = s[1];
   }
   if (value.contains("thickness")) t.thickness = positive_number(value["thickness"], path + ".thickness");
   if (value.contains("center")) {
      const std::vector<double> c = number_array(value["center"], 2, path + ".center");
      t.center_x = c[0];
      t.center_y = c[1];
   }
   return t;
}

SceneMesh parse_scene_mesh(const json &entry, const std::string &path, const std::string &base_dir) {
   require_object(entry, path);
   const MeshSource *source = nullptr;
   for (const MeshSource &s : kMeshSources)
      if (entry.contains(s.key)) {
         if (source) refuse(path, std::string("has both \"") + source->key + "\" and \"" + s.key + "\"; give one mesh source");
         source = &s;
      }
   std::string sources;
   for (const MeshSource &s : kMeshSources) sources += std::string(sources.empty() ? "\"" : ", \"") + s.key + "\"";
   if (!source) refuse(path, "no mesh: give one of " + sources);
   for (const auto &item : entry.items())
      if (!listed(source->keys, item.key()) && !listed(kEntryKeys, item.key()))
         refuse(path + "." + item.key(), "unknown key (known keys here: " + list_text(source->keys) + ", " +
                                             list_text(kEntryKeys) + ")");
   SceneMesh mesh;
   mesh.name = path;
   if (entry.contains("name")) {
      if (!entry["name"].is_string()) refuse(path + ".name", "expected a string, got " + entry["name"].dump());
      mesh.name = entry["name"].get<std::string>();
   }
   if (entry.contains("pose")) mesh.pose = parse_pose(entry["pose"], path + ".pose");
   source->load(entry, path, base_dir, mesh);
   if (entry.contains("transparent")) mesh.transparent = boolean(entry["transparent"], path + ".transparent");
   return mesh;
}

} // namespace gaze
