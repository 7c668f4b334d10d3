#include "core/objects/object_model.h"

#include <algorithm>
#include <cmath>

namespace gaze {

const char *piece_shape_name(PieceShape shape) noexcept {
   switch (shape) {
   case PieceShape::box: return "box";
   case PieceShape::capsule: return "capsule";
   case PieceShape::cylinder: return "cylinder";
   case PieceShape::sphere: return "sphere";
   case PieceShape::mesh: return "mesh";
   }
   return "unknown";
}

ConvexPiece box_piece(std::string name, const Eigen::Vector3d &half_extents, const Eigen::Isometry3d &pose) {
   ConvexPiece p;
   p.name = std::move(name);
   p.shape = PieceShape::box;
   p.size = half_extents;
   p.pose = pose;
   return p;
}

ConvexPiece cylinder_piece(std::string name, double radius, double half_height, const Eigen::Isometry3d &pose) {
   ConvexPiece p;
   p.name = std::move(name);
   p.shape = PieceShape::cylinder;
   p.size = {radius, half_height, 0};
   p.pose = pose;
   return p;
}

ConvexPiece capsule_piece(std::string name, double radius, double half_length, const Eigen::Isometry3d &pose) {
   ConvexPiece p = cylinder_piece(std::move(name), radius, half_length, pose);
   p.shape = PieceShape::capsule;
   return p;
}

ConvexPiece sphere_piece(std::string name, double radius, const Eigen::Isometry3d &pose) {
   ConvexPiece p;
   p.name = std::move(name);
   p.shape = PieceShape::sphere;
   p.size = {radius, 0, 0};
   p.pose = pose;
   return p;
}

ConvexPiece mesh_piece(std::string name, std::vector<float> vertices) {
   ConvexPiece p;
   p.name = std::move(name);
   p.shape = PieceShape::mesh;
   p.vertices = std::move(vertices);
   return p;
}

Aabb piece_bounds(const ConvexPiece &piece) {
   Aabb box;
   const Eigen::Matrix3d r = piece.pose.linear();
   const Eigen::Vector3d c = piece.pose.translation();
   Eigen::Vector3d extent = Eigen::Vector3d::Zero();
   switch (piece.shape) {
   case PieceShape::box:
      extent = r.cwiseAbs() * piece.size;
      break;
   case PieceShape::cylinder:
   case PieceShape::capsule:
      for (int k = 0; k < 3; ++k) {
         const double axial = std::abs(r(k, 2));
         const double radial = piece.shape == PieceShape::capsule ? 1.0 : std::sqrt(std::max(0.0, 1.0 - axial * axial));
         extent[k] = axial * piece.size[1] + radial * piece.size[0];
      }
      break;
   case PieceShape::sphere:
      extent.setConstant(piece.size[0]);
      break;
   case PieceShape::mesh:
      for (size_t i = 0; i + 2 < piece.vertices.size(); i += 3)
         box.extend(piece.pose * Eigen::Vector3d(piece.vertices[i], piece.vertices[i + 1], piece.vertices[i + 2]));
      return box;
   }
   box.extend(c - extent);
   box.extend(c + extent);
   return box;
}

Aabb footprint_bounds(const TriangleMesh &mesh) {
   Aabb all = mesh_bounds(mesh), foot;
   if (all.empty()) return foot;
   for (size_t i = 0; i < mesh.vertex_count(); ++i) {
      const Eigen::Vector3d p = vertex(mesh, i);
      if (p.z() <= all.min.z() + kFootprintTolerance) foot.extend(p);
   }
   return foot;
}

Eigen::Vector3d table_offset(const TriangleMesh &mesh) {
   const Aabb foot = footprint_bounds(mesh);
   if (foot.empty()) return Eigen::Vector3d::Zero();
   const Eigen::Vector3d centre = foot.centre();
   return {-centre.x(), -centre.y(), -foot.min.z()};
}

void place_on_table(ObjectModel &model) {
   const Eigen::Vector3d offset = table_offset(model.mesh);
   Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
   shift.translation() = offset;
   transform_mesh(model.mesh, shift);
   for (ConvexPiece &piece : model.pieces) {
      if (piece.shape == PieceShape::mesh) {
         for (size_t i = 0; i + 2 < piece.vertices.size(); i += 3) {
            const Eigen::Vector3d p = piece.pose * Eigen::Vector3d(piece.vertices[i], piece.vertices[i + 1], piece.vertices[i + 2]);
            const Eigen::Vector3d q = piece.pose.inverse() * (p + offset);
            for (int k = 0; k < 3; ++k) piece.vertices[i + k] = static_cast<float>(q[k]);
         }
      } else {
         piece.pose.pretranslate(offset);
      }
   }
   model.centre_of_mass += offset;
}

} // namespace gaze
