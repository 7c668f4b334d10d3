#include "plugins/robot-sim/lift_scene.h"

#include "plugins/robot-sim/hand_mjcf.h"
#include "plugins/robot-sim/mjcf_text.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <sstream>
#include <string>

namespace gaze::sim {

namespace {

using mjcf::number;
using mjcf::placement;
using mjcf::vec3;

// Collision bits: the table and the object carry contype 1, the hand contype 2; the table accepts
// both, the object accepts the hand, the hand accepts nothing, so hand geoms never touch each other
// while hand-object, hand-table and object-table pairs collide.
constexpr const char *kTableBits = "contype=\"1\" conaffinity=\"3\"";
constexpr const char *kObjectBits = "contype=\"1\" conaffinity=\"2\"";
// A piece that does not touch the table (a stand-in's shell, core/objects/object_from_points.h)
// carries contype 4, which neither the table nor the hand accepts, and accepts the hand (contype 2).
constexpr const char *kHandOnlyBits = "contype=\"4\" conaffinity=\"2\"";

void write_piece(std::ostringstream &out, const ConvexPiece &p) {
   out << "    <geom name=\"object_" << p.name << "\" " << (p.touches_table ? kObjectBits : kHandOnlyBits) << " ";
   switch (p.shape) {
   case PieceShape::box: out << "type=\"box\" size=\"" << vec3(p.size) << "\""; break;
   case PieceShape::capsule: out << "type=\"capsule\" size=\"" << number(p.size.x()) << " " << number(p.size.y()) << "\""; break;
   case PieceShape::cylinder: out << "type=\"cylinder\" size=\"" << number(p.size.x()) << " " << number(p.size.y()) << "\""; break;
   case PieceShape::sphere: out << "type=\"sphere\" size=\"" << number(p.size.x()) << "\""; break;
   case PieceShape::mesh: out << "type=\"mesh\" mesh=\"mesh_" << p.name << "\""; break;
   }
   out << " " << placement(p.pose) << "/>\n";
}

} // namespace

std::string lift_scene_mjcf(const HandModel &hand, const ObjectModel &object, const gaze_pose_t &object_pose,
                            const gaze_pose_t &wrist, const LiftSceneOptions &o) {
   std::ostringstream out;
   out << "<mujoco model=\"lift_" << object.id << "\">\n"
       << "<compiler angle=\"radian\" autolimits=\"true\"/>\n"
       << "<option timestep=\"" << number(o.timestep)
       << "\" integrator=\"implicit\" solver=\"Newton\" tolerance=\"1e-10\" cone=\"elliptic\" impratio=\"10\""
          " noslip_iterations=\"10\"/>\n"
       << "<size nconmax=\"200\" njmax=\"1000\"/>\n"
       << "<default>\n"
       << "  <default class=\"hand\">\n"
       << "    <geom contype=\"2\" conaffinity=\"0\" condim=\"4\" priority=\"1\" friction=\"" << number(o.hand_friction)
       << " 0.02 0.0001\" solref=\"0.005 1\"/>\n"
       << "    <joint armature=\"0.001\" damping=\"0.1\"/>\n"
       << "  </default>\n"
       << "  <geom friction=\"" << number(o.table_friction) << " 0.005 0.0001\"/>\n"
       << "</default>\n";

   bool meshes = false;
   for (const ConvexPiece &p : object.pieces) meshes = meshes || p.shape == PieceShape::mesh;
   if (meshes) {
      out << "<asset>\n";
      for (const ConvexPiece &p : object.pieces) {
         if (p.shape != PieceShape::mesh) continue;
         out << "  <mesh name=\"mesh_" << p.name << "\" vertex=\"";
         for (size_t i = 0; i < p.vertices.size(); ++i) out << (i ? " " : "") << number(static_cast<double>(p.vertices[i]));
         out << "\"/>\n";
      }
      out << "</asset>\n";
   }

   out << "<worldbody>\n"
       << "  <geom name=\"table\" type=\"plane\" size=\"2 2 0.02\" " << kTableBits << "/>\n";

   // The object: explicit mass properties (the inertia's principal axes as the inertial frame).
   out << "  <body name=\"object\" " << placement(to_isometry(object_pose)) << ">\n"
       << "    <freejoint name=\"object_free\"/>\n";
   {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(object.inertia);
      Eigen::Matrix3d axes = solver.eigenvectors();
      if (axes.determinant() < 0) axes.col(2) *= -1.0;
      Eigen::Vector3d diagonal = solver.eigenvalues().cwiseMax(1e-9);
      Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
      frame.linear() = axes;
      frame.translation() = object.centre_of_mass;
      out << "    <inertial " << placement(frame) << " mass=\"" << number(object.mass) << "\" diaginertia=\""
          << vec3(diagonal) << "\"/>\n";
   }
   for (const ConvexPiece &p : object.pieces) write_piece(out, p);
   out << "  </body>\n";

   // The hand: a free body welded to the mocap target, the hand's root link at its origin.
   const std::string at = placement(to_isometry(wrist));
   HandMjcfOptions hand_options;
   hand_options.geom_class = "hand";
   out << "  <body name=\"hand_target\" mocap=\"true\" " << at << "/>\n"
       << "  <body name=\"hand_base\" " << at << " childclass=\"hand\">\n"
       << "    <freejoint name=\"hand_free\"/>\n"
       << "    <inertial pos=\"0 0 0\" mass=\"" << number(o.hand_base_mass) << "\" diaginertia=\"1e-4 1e-4 1e-4\"/>\n"
       << hand_bodies_mjcf(hand, hand_options) << "  </body>\n"
       << "</worldbody>\n";

   out << "<equality>\n"
       << "  <weld name=\"hand_weld\" body1=\"hand_target\" body2=\"hand_base\" relpose=\"0 0 0 1 0 0 0\" solref=\"0.005 1\"/>\n";
   std::string couplings = hand_couplings_mjcf(hand, hand_options);
   for (size_t at_pos = 0; (at_pos = couplings.find("<joint ", at_pos)) != std::string::npos; at_pos += 7)
      couplings.insert(at_pos + 7, "solref=\"0.005 1\" ");
   out << couplings << "</equality>\n";

   out << "<actuator>\n";
   for (size_t i = 0; i < hand.joint_count(); ++i)
      out << "  <position name=\"act_" << hand.joint_name(i) << "\" joint=\"hand_" << hand.joint_name(i) << "\" kp=\""
          << number(o.kp) << "\" ctrlrange=\"" << number(hand.lower(i)) << " " << number(hand.upper(i))
          << "\" forcerange=\"" << number(-o.force_limit) << " " << number(o.force_limit) << "\"/>\n";
   out << "</actuator>\n</mujoco>\n";
   return out.str();
}

} // namespace gaze::sim
