#include "plugins/camera-sim/scene_config.h"

#include "core/common/error.h"
#include "core/objects/mesh_file.h"
#include "core/objects/paper_objects.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace gaze::camera_sim {

using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string &path, const std::string &what) { throw ConfigError(path + ": " + what); }

std::string list_text(const char *const *names) {
   std::string text;
   for (const char *const *n = names; *n; ++n) text += std::string(text.empty() ? "" : ", ") + *n;
   return text;
}

bool listed(const char *const *names, const std::string &key) {
   for (const char *const *n = names; *n; ++n)
      if (key == *n) return true;
   return false;
}

void require_object(const json &value, const std::string &path) {
   if (!value.is_object()) refuse(path, "expected a JSON object, got " + value.dump());
}

/// Refuses every key of `object` not in `known`.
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

bool boolean(const json &value, const std::string &path) {
   if (!value.is_boolean()) refuse(path, "expected true or false, got " + value.dump());
   return value.get<bool>();
}

/// A JSON array of exactly `n` finite numbers.
std::vector<double> number_array(const json &value, size_t n, const std::string &path) {
   if (!value.is_array() || value.size() != n)
      refuse(path, "expected an array of " + std::to_string(n) + " numbers, got " + value.dump());
   std::vector<double> out;
   for (size_t i = 0; i < n; ++i) out.push_back(finite_number(value[i], path + "[" + std::to_string(i) + "]"));
   return out;
}

TableSpec parse_table(const json &value, const std::string &path) {
   require_object(value, path);
   static const char *const kKeys[] = {"enabled", "size", "thickness", "center", nullptr};
   refuse_unknown_keys(value, kKeys, path);
   TableSpec t;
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

// ---- Mesh sources: each reads the keys of its row from an entry of "meshes". ----

void mesh_from_file(const json &entry, const std::string &path, SceneMesh &out) {
   const std::string where = path + ".mesh";
   if (!entry["mesh"].is_string() || entry["mesh"].get<std::string>().empty())
      refuse(where, "expected the path of an OBJ, STL or PLY file, got " + entry["mesh"].dump());
   try {
      out.mesh = load_mesh(entry["mesh"].get<std::string>()).mesh;  // validated, degenerate triangles dropped
   } catch (const Error &e) {
      refuse(where, e.what());
   }
}

/// One of the paper's objects (core/objects) resting on the table; "seed" picks a variation (0: paper14).
void mesh_from_object(const json &entry, const std::string &path, SceneMesh &out) {
   const std::string where = path + ".object";
   if (!entry["object"].is_string()) refuse(where, "expected a paper object id such as \"mug1\", got " + entry["object"].dump());
   uint64_t seed = 0;
   if (entry.contains("seed")) {
      if (!entry["seed"].is_number_unsigned()) refuse(path + ".seed", "expected an integer >= 0, got " + entry["seed"].dump());
      seed = entry["seed"].get<uint64_t>();
   }
   try {
      ObjectModel model = make_paper_object(entry["object"].get<std::string>(), seed);
      out.mesh = std::move(model.mesh);
      out.transparent = model.transparent;
   } catch (const Error &e) {
      refuse(where, e.what());
   }
}

void mesh_from_arrays(const json &entry, const std::string &path, SceneMesh &out) {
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
   void (*load)(const json &entry, const std::string &path, SceneMesh &out);  ///< sets the mesh (and material)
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

std::vector<std::string> mesh_source_keys() {
   std::vector<std::string> keys;
   for (const MeshSource &s : kMeshSources) keys.emplace_back(s.key);
   return keys;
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
      if (!(std::fabs(norm - 1.0) <= 1e-3))
         refuse(where, "|q| = " + std::to_string(norm) + " is not a unit quaternion (x y z w, |q| within 1e-3 of 1)");
      pose.orientation = {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
   }
   return pose;
}

SceneMesh parse_scene_mesh(const json &entry, const std::string &path) {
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
   source->load(entry, path, mesh);
   if (entry.contains("transparent")) mesh.transparent = boolean(entry["transparent"], path + ".transparent");
   return mesh;
}

SceneDescription parse_scene(const json &scene, const std::string &path) {
   SceneDescription out;
   if (scene.is_null()) return out;  // the table alone
   require_object(scene, path);
   static const char *const kKeys[] = {"table", "meshes", nullptr};
   refuse_unknown_keys(scene, kKeys, path);
   if (scene.contains("table")) out.table = parse_table(scene["table"], path + ".table");
   if (scene.contains("meshes")) {
      const json &meshes = scene["meshes"];
      if (!meshes.is_array()) refuse(path + ".meshes", "expected an array of mesh entries, got " + meshes.dump());
      for (size_t i = 0; i < meshes.size(); ++i)
         out.meshes.push_back(parse_scene_mesh(meshes[i], path + ".meshes[" + std::to_string(i) + "]"));
   }
   return out;
}

} // namespace gaze::camera_sim
