// The objects part of the C API (gaze.h, "objects"): core/objects behind an opaque handle.
#include <gaze/gaze.h>

#include "capi/src/api_error.h"
#include "core/objects/mesh_file.h"
#include "core/objects/mesh_geometry.h"
#include "core/objects/object_from_mesh.h"
#include "core/objects/paper_objects.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

using gaze::api::guarded;
using gaze::api::require;

struct gaze_object {
   gaze::ObjectModel model;
   std::string info_json;
};

namespace {

nlohmann::json vector_json(const Eigen::Vector3d &v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json pose_json(const Eigen::Isometry3d &pose) {
   const Eigen::Quaterniond q(pose.rotation());
   return {{"position", vector_json(pose.translation())}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

std::string info_of(const gaze::ObjectModel &m) {
   nlohmann::json inertia = nlohmann::json::array();
   for (int r = 0; r < 3; ++r) inertia.push_back(vector_json(m.inertia.row(r).transpose()));
   nlohmann::json parameters = nlohmann::json::object();
   for (const auto &[name, value] : m.parameters) parameters[name] = value;
   nlohmann::json pieces = nlohmann::json::array();
   for (const gaze::ConvexPiece &piece : m.pieces)
      pieces.push_back({{"name", piece.name},
                        {"shape", gaze::piece_shape_name(piece.shape)},
                        {"size", vector_json(piece.size)},
                        {"pose", pose_json(piece.pose)},
                        {"vertex_count", piece.vertices.size() / 3}});
   const gaze::Aabb bounds = gaze::mesh_bounds(m.mesh);
   return nlohmann::json{{"id", m.id},
                         {"mass", m.mass},
                         {"density", m.density},
                         {"centre_of_mass", vector_json(m.centre_of_mass)},
                         {"inertia", inertia},
                         {"transparent", m.transparent},
                         {"parameters", parameters},
                         {"vertex_count", m.mesh.vertex_count()},
                         {"triangle_count", m.mesh.triangle_count()},
                         {"closed", gaze::edge_report(m.mesh).closed()},
                         {"bounds", {{"min", vector_json(bounds.min)}, {"max", vector_json(bounds.max)}}},
                         {"pieces", pieces}}
       .dump();
}

gaze_object *wrap(gaze::ObjectModel model) {
   auto object = std::make_unique<gaze_object>();
   object->model = std::move(model);
   object->info_json = info_of(object->model);
   return object.release();
}

const std::vector<std::string> &ids() {
   static const std::vector<std::string> all = gaze::paper_object_ids();
   return all;
}

} // namespace

extern "C" {

GAZE_API uint32_t gaze_object_id_count(void) { return static_cast<uint32_t>(ids().size()); }

GAZE_API const char *gaze_object_id(uint32_t index) { return index < ids().size() ? ids()[index].c_str() : nullptr; }

GAZE_API gaze_status_t gaze_object_create(const char *object_id, uint64_t seed, gaze_object_t **object) {
   if (object) *object = nullptr;
   return guarded([&] {
      require(object_id, "object_id");
      require(object, "object");
      *object = wrap(gaze::make_paper_object(object_id, seed));
   });
}

GAZE_API gaze_status_t gaze_object_load(const char *mesh_path, double mass, gaze_object_t **object) {
   if (object) *object = nullptr;
   return guarded([&] {
      require(mesh_path, "mesh_path");
      require(object, "object");
      gaze::MeshReadResult read = gaze::load_mesh(mesh_path);
      const std::string stem = std::filesystem::path(mesh_path).stem().string();
      *object = wrap(gaze::object_from_mesh(std::move(read.mesh), stem.empty() ? "mesh" : stem, mass));
   });
}

GAZE_API void gaze_object_destroy(gaze_object_t *object) { delete object; }

GAZE_API const char *gaze_object_info(const gaze_object_t *object) { return object ? object->info_json.c_str() : nullptr; }

GAZE_API gaze_status_t gaze_object_mesh(const gaze_object_t *object, gaze_mesh_t *mesh) {
   return guarded([&] {
      require(object, "object");
      require(mesh, "mesh");
      const gaze::TriangleMesh &m = object->model.mesh;
      *mesh = {m.vertices.data(), m.vertex_count(), m.triangles.data(), m.triangle_count()};
   });
}

GAZE_API gaze_status_t gaze_object_save(const gaze_object_t *object, const char *path) {
   return guarded([&] {
      require(object, "object");
      require(path, "path");
      gaze::save_mesh(object->model.mesh, path);
   });
}

} // extern "C"
