#include "core/world/world_files.h"

#include "core/common/error.h"
#include "core/io/octree_file_check.h"
#include "core/io/point_cloud_file.h"

#include <nlohmann/json.hpp>
#include <octomap/OcTree.h>

namespace gaze {

namespace {

bool ends_with(const std::string &s, const char *suffix) {
   const std::string t = suffix;
   return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

io::PointCloudData gamma_as_file_cloud(const ObjectCloud &cloud) {
   io::PointCloudData data;
   data.xyz.reserve(cloud.size() * 3);
   data.normals.reserve(cloud.size() * 3);
   data.curvature.reserve(cloud.size());
   for (const ObjectPoint &p : cloud.points()) {
      data.xyz.insert(data.xyz.end(), p.position, p.position + 3);
      data.normals.insert(data.normals.end(), p.normal, p.normal + 3);
      data.curvature.push_back(p.surface_variation);
   }
   if (!cloud.empty()) {
      const gaze_vec3_t origin = cloud.sensor_origin(0);
      data.viewpoint.position = origin;
   }
   return data;
}

} // namespace

void save_world_file(const World &world, const std::string &path) {
   if (ends_with(path, ".ot")) return io::save_octree_ot(world.tree(), path);
   if (ends_with(path, ".bt")) return io::save_octree_bt(world.tree(), path);
   if (ends_with(path, ".pcd")) return io::save_pcd(gamma_as_file_cloud(world.object_cloud()), path, io::PcdEncoding::binary);
   if (ends_with(path, ".ply"))
      return io::save_ply(gamma_as_file_cloud(world.object_cloud()), path, io::PlyFormat::binary_little_endian);
   fail(GAZE_ERROR_INVALID_ARGUMENT, "save " + path + ": unknown extension; use .ot or .bt for the map, .pcd or .ply for the object cloud");
}

nlohmann::json world_load_report_to_json(const WorldLoadReport &r) {
   nlohmann::json j = {{"path", r.path}, {"kind", r.kind}};
   if (r.kind == "map") {
      j["nodes"] = r.nodes;
      j["mirrored_voxels"] = r.mirrored_voxels;
   } else {
      j["file_points"] = r.file_points;
      j["object"] = segmentation_report_to_json(r.object);
   }
   return j;
}

WorldLoadReport load_world_file(World &world, const std::string &path) {
   WorldLoadReport report;
   report.path = path;
   const bool ot = ends_with(path, ".ot"), bt = ends_with(path, ".bt");
   if (ot || bt) {
      std::unique_ptr<octomap::OcTree> tree = ot ? io::load_octree_ot(path) : io::load_octree_bt(path);
      report.kind = "map";
      report.nodes = tree->size();
      report.mirrored_voxels = world.replace_map(std::move(*tree), path);
      return report;
   }
   const bool pcd = ends_with(path, ".pcd"), ply = ends_with(path, ".ply");
   if (!pcd && !ply)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "load " + path + ": unknown extension; use .ot or .bt for the map, .pcd or .ply for the object cloud");
   const io::PointCloudData cloud = pcd ? io::load_pcd(path).cloud : io::load_ply(path).cloud;
   report.kind = "object_cloud";
   report.file_points = cloud.size();
   report.object = world.replace_object_cloud(cloud.xyz, cloud.viewpoint.position);
   return report;
}

} // namespace gaze
