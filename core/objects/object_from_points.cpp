#include "core/objects/object_from_points.h"

#include "core/common/error.h"
#include "core/objects/mesh_geometry.h"
#include "core/objects/voxel_boxes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace gaze {

namespace {

constexpr double kMaxCells = 67108864.0;  // 2^26: 64 MiB of counts is beyond any object's cloud

} // namespace

CloudObject object_from_points(const std::vector<Eigen::Vector3d> &points, double support, std::string id, double mass,
                               double cell, size_t min_points) {
   if (id.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, "object_from_points: the id is empty");
   const std::string what = "object_from_points('" + id + "')";
   if (points.empty()) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": no points");
   if (!(mass > 0.0) || !std::isfinite(mass))
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": mass must be finite and > 0, got " + std::to_string(mass));
   if (!(cell > 0.0) || !std::isfinite(cell))
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": cell must be finite and > 0, got " + std::to_string(cell));
   if (!std::isfinite(support)) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": the support height is not finite");
   if (min_points == 0) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": min_points must be >= 1");
   Aabb bounds;
   for (size_t i = 0; i < points.size(); ++i) {
      if (!points[i].allFinite()) fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": point " + std::to_string(i) + " is not finite");
      bounds.extend(points[i]);
   }
   VoxelGrid grid;
   std::array<double, 3> first{};
   double total = 1.0;
   for (int k = 0; k < 3; ++k) {
      first[k] = std::floor(bounds.min[k] / cell);
      const double last = std::floor(bounds.max[k] / cell);
      const double count = last - first[k] + 1;
      total *= count;
      if (total > kMaxCells)
         fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": the points span more than 2^26 cells of " + std::to_string(cell) + " m");
      grid.counts[k] = static_cast<int>(count);
      grid.origin[k] = first[k] * cell;
      grid.cell[k] = cell;
   }
   std::vector<uint32_t> counts(static_cast<size_t>(total), 0);
   for (const Eigen::Vector3d &p : points) {
      int c[3];
      for (int k = 0; k < 3; ++k)
         c[k] = std::min(grid.counts[k] - 1, std::max(0, static_cast<int>(std::floor(p[k] / cell) - first[k])));
      ++counts[grid.index(c[0], c[1], c[2])];
   }
   grid.solid.assign(counts.size(), 0);
   for (size_t i = 0; i < counts.size(); ++i) grid.solid[i] = counts[i] >= min_points ? 1 : 0;

   CloudObject out;
   ObjectModel &model = out.object;
   model.id = std::move(id);
   model.mass = mass;
   model.pieces = voxel_box_pieces(grid);
   if (model.pieces.empty())
      fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": no cell of " + std::to_string(cell) + " m holds " + std::to_string(min_points) + " points");
   // The mass properties are the shell's: the foot is a device, not part of the object.
   MassProperties unit;  // density 1
   for (const ConvexPiece &p : model.pieces) unit = combine(unit, box_mass_properties(p.size, p.pose, 1.0));
   // The shell's lowest boxes would meet the table in dozens of contacts (a bucket's bottom ring),
   // each a constraint of the solver: the shell touches the hand only, and one thin foot carries it
   // on the support. The foot spans the whole cloud's footprint, so the stand-in stands as the
   // object stood when it was seen (the shell's centre of mass lies over it), however few points
   // the lowest layer has (a single view sees a sliver of the base, a stand's base a thin ring).
   for (ConvexPiece &p : model.pieces) p.touches_table = false;
   const double foot_top = std::max(bounds.min.z(), support) + cell / 2;
   const Eigen::Vector3d half(std::max(bounds.size().x(), cell) / 2, std::max(bounds.size().y(), cell) / 2, (foot_top - support) / 2);
   Eigen::Isometry3d foot_pose = Eigen::Isometry3d::Identity();
   foot_pose.translation() = Eigen::Vector3d(bounds.centre().x(), bounds.centre().y(), (support + foot_top) / 2);
   model.pieces.push_back(box_piece("foot", half, foot_pose));
   model.density = mass / unit.volume;
   model.centre_of_mass = unit.centre_of_mass;
   model.inertia = unit.inertia * model.density;
   // Into the resting-pose frame: the foot's underside centred on the origin.
   out.origin = Eigen::Vector3d(foot_pose.translation().x(), foot_pose.translation().y(), support);
   for (ConvexPiece &p : model.pieces) p.pose.translation() -= out.origin;
   model.centre_of_mass -= out.origin;
   return out;
}

} // namespace gaze
