#pragma once
/// @file object_model.h
/// @brief An object to grasp: its triangle mesh (rendering, ground truth, FCL), its compound of
/// convex pieces (MuJoCo collides a mesh as its convex hull, so a hollow object is many pieces),
/// and its mass properties. Conventions (docs/objects.md):
/// - **Object frame, resting pose.** The object rests stably on a table whose top is the plane z = 0;
///   z points up. The mesh's lowest point is on z = 0, and the origin is the centre of the footprint:
///   the centre of the xy bounding box of the vertices within kFootprintTolerance of the table.
///   Placing the object frame on the table top (z = 0 in the world) puts the object at rest.
/// - Units are metres, kilograms and seconds. Every pose is the child frame in the object frame.
/// - Pieces follow MuJoCo's geom conventions: a capsule or a cylinder runs along its local z axis.

#include "core/objects/mesh_geometry.h"
#include "core/objects/triangle_mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <utility>
#include <vector>

namespace gaze {

/// @brief Vertices within this height (m) of the lowest point form the footprint.
inline constexpr double kFootprintTolerance = 1e-3;

/// @brief The shape of a convex piece.
enum class PieceShape {
   box,       ///< size = half extents along local x, y, z
   capsule,   ///< size = (radius, half-length of the axis segment along local z, 0)
   cylinder,  ///< size = (radius, half-height along local z, 0)
   sphere,    ///< size = (radius, 0, 0)
   mesh       ///< the convex hull of `vertices`; size unused (zero)
};

/// @brief "box", "capsule", "cylinder", "sphere" or "mesh".
const char *piece_shape_name(PieceShape shape) noexcept;

/// @brief One convex collision piece of an object, for the physics simulator.
struct ConvexPiece {
   std::string name;  ///< unique within the object: "wall_07", "bottom", "handle_2"; walls start with "wall"
   PieceShape shape = PieceShape::box;
   Eigen::Vector3d size = Eigen::Vector3d::Zero();           ///< as MuJoCo's geom size, see PieceShape
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   ///< the piece frame in the object frame
   std::vector<float> vertices;  ///< mesh: x y z per vertex in the piece frame; empty for the other shapes
   /// @brief false: the piece collides with the hand only, not with the table (a stand-in's shell,
   /// object_from_points.h, rests on one foot piece instead of dozens of boxes).
   bool touches_table = true;
};

/// @brief A box piece.
ConvexPiece box_piece(std::string name, const Eigen::Vector3d &half_extents, const Eigen::Isometry3d &pose);
/// @brief A cylinder piece along the pose's z axis.
ConvexPiece cylinder_piece(std::string name, double radius, double half_height, const Eigen::Isometry3d &pose);
/// @brief A capsule piece along the pose's z axis.
ConvexPiece capsule_piece(std::string name, double radius, double half_length, const Eigen::Isometry3d &pose);
/// @brief A sphere piece centred at the pose's origin.
ConvexPiece sphere_piece(std::string name, double radius, const Eigen::Isometry3d &pose);
/// @brief A convex-hull piece of `vertices` (x y z floats, object frame; the pose is the identity).
ConvexPiece mesh_piece(std::string name, std::vector<float> vertices);

/// @brief The bounds of a piece in the object frame (exact for every shape).
Aabb piece_bounds(const ConvexPiece &piece);

/// @brief An object: mesh, convex pieces and mass properties, in its resting pose (see the file's brief).
struct ObjectModel {
   std::string id;                    ///< "mug1", or the id given to object_from_mesh()
   TriangleMesh mesh;                 ///< closed where the object is, outward winding, object frame
   std::vector<ConvexPiece> pieces;   ///< the physics approximation
   double mass = 0.0;                 ///< kg
   double density = 0.0;              ///< kg/m³ that gives `mass` over the mesh's volume
   Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< object frame
   Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         ///< kg·m² about the centre of mass, object axes
   bool transparent = false;          ///< a depth camera sees (almost) nothing of it (glass)
   /// @brief The generator's parameters (metres, kg/m³) for reports; empty for meshes from files.
   std::vector<std::pair<std::string, double>> parameters;
};

/// @brief The footprint's bounds: the vertices within kFootprintTolerance of the lowest point.
/// Empty for a mesh without vertices.
Aabb footprint_bounds(const TriangleMesh &mesh);

/// @brief The translation that puts a mesh in the resting-pose convention: lowest point on z = 0,
/// footprint centred on the origin. Orientation is kept: the mesh's z axis must already point up.
Eigen::Vector3d table_offset(const TriangleMesh &mesh);

/// @brief Translates the mesh, the pieces and the centre of mass by table_offset(model.mesh).
void place_on_table(ObjectModel &model);

} // namespace gaze
