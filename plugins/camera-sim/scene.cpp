#include "plugins/camera-sim/scene.h"

#include "plugins/camera-sim/pose_math.h"
#include "plugins/camera-sim/shapes.h"

namespace gaze::camera_sim {

SceneDescription scene_description(const gaze::Scene &scene) {
   SceneDescription out;
   out.table = scene.table;
   if (scene.object) {
      SceneMesh object;
      object.mesh = scene.object->model.mesh;
      object.pose = scene.object->world_pose;
      object.transparent = scene.object->model.transparent;
      object.name = "scene.object";
      out.meshes.push_back(std::move(object));
   }
   out.meshes.insert(out.meshes.end(), scene.meshes.begin(), scene.meshes.end());
   return out;
}

TriangleMesh table_mesh(const TableSpec &t) {
   const double hx = 0.5 * t.size_x, hy = 0.5 * t.size_y;
   return box_mesh({t.center_x - hx, t.center_y - hy, -t.thickness}, {t.center_x + hx, t.center_y + hy, 0.0});
}

TriangleMesh transformed(const TriangleMesh &mesh, const gaze_pose_t &pose) {
   const Rotation r = rotation_of(pose.orientation);
   TriangleMesh out;
   out.triangles = mesh.triangles;
   out.vertices.resize(mesh.vertices.size());
   for (size_t i = 0; i + 2 < mesh.vertices.size(); i += 3) {
      const auto p = rotate(r, mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2]);
      out.vertices[i] = static_cast<float>(p[0] + pose.position.x);
      out.vertices[i + 1] = static_cast<float>(p[1] + pose.position.y);
      out.vertices[i + 2] = static_cast<float>(p[2] + pose.position.z);
   }
   return out;
}

} // namespace gaze::camera_sim
