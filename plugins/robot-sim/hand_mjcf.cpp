#include "plugins/robot-sim/hand_mjcf.h"

#include "plugins/robot-sim/mjcf_text.h"

#include <Eigen/Geometry>

#include <sstream>
#include <string>

namespace gaze::sim {

namespace {

using mjcf::number;
using mjcf::placement;
using mjcf::quat;
using mjcf::vec3;

const char *shape_name(gaze_primitive_shape_t shape) {
   switch (shape) {
   case GAZE_PRIMITIVE_CAPSULE: return "capsule";
   case GAZE_PRIMITIVE_BOX: return "box";
   default: return "sphere";
   }
}

std::string geom_size(const LinkPrimitive &p) {
   switch (p.shape) {
   case GAZE_PRIMITIVE_CAPSULE: return number(p.size[0]) + " " + number(p.size[1]);
   case GAZE_PRIMITIVE_BOX: return number(p.size[0]) + " " + number(p.size[1]) + " " + number(p.size[2]);
   default: return number(p.size[0]);
   }
}

void write_body(std::ostringstream &out, const HandModel &hand, int link, const HandMjcfOptions &o, int depth) {
   const LinkDescription &l = hand.links()[link];
   const std::string indent(static_cast<size_t>(2 * depth), ' ');
   out << indent << "<body name=\"" << o.prefix << l.name << "\" " << placement(l.parent < 0 ? Eigen::Isometry3d::Identity() : l.joint.origin)
       << ">\n";
   if (l.inertial.present) {
      const Eigen::Matrix3d axes = rotation_from_rpy(l.inertial.rpy);
      out << indent << "  <inertial pos=\"" << vec3(l.inertial.xyz) << "\" quat=\"" << quat(axes) << "\" mass=\""
          << number(l.inertial.mass) << "\" diaginertia=\"" << vec3(l.inertial.diagonal_inertia) << "\"/>\n";
   }
   if (l.parent >= 0 && l.joint.type == JointType::revolute)
      out << indent << "  <joint name=\"" << o.prefix << l.joint.name << "\" type=\"hinge\" pos=\"0 0 0\" axis=\""
          << vec3(l.joint.axis) << "\" range=\"" << number(l.joint.lower) << " " << number(l.joint.upper) << "\"/>\n";
   for (size_t i = 0; i < l.collision.size(); ++i) {
      const LinkPrimitive &p = l.collision[i];
      const std::string name = p.name.empty() ? l.name + "_" + std::to_string(i) : p.name;
      out << indent << "  <geom name=\"" << o.prefix << name << "\" type=\"" << shape_name(p.shape) << "\" size=\""
          << geom_size(p) << "\" " << placement(p.origin);
      if (!o.geom_class.empty()) out << " class=\"" << o.geom_class << "\"";
      out << "/>\n";
   }
   for (size_t child = 0; child < hand.link_count(); ++child)
      if (hand.links()[child].parent == link) write_body(out, hand, static_cast<int>(child), o, depth + 1);
   out << indent << "</body>\n";
}

} // namespace

std::string hand_bodies_mjcf(const HandModel &hand, const HandMjcfOptions &options) {
   std::ostringstream out;
   write_body(out, hand, hand.root(), options, 0);
   return out.str();
}

std::string hand_couplings_mjcf(const HandModel &hand, const HandMjcfOptions &options) {
   std::ostringstream out;
   for (const LinkDescription &l : hand.links()) {
      if (l.joint.coupled_to < 0) continue;
      const JointDescription &master = hand.links()[l.joint.coupled_to].joint;
      out << "<joint joint1=\"" << options.prefix << l.joint.name << "\" joint2=\"" << options.prefix << master.name
          << "\" polycoef=\"" << number(l.joint.offset) << " " << number(l.joint.ratio) << " 0 0 0\"/>\n";
   }
   return out.str();
}

std::string hand_only_model_mjcf(const HandModel &hand, const gaze_pose_t &wrist, const HandMjcfOptions &options) {
   const Eigen::Isometry3d root = to_isometry(wrist);
   std::ostringstream out;
   out << "<mujoco model=\"" << hand.name() << "\">\n"
       << "<compiler angle=\"radian\" autolimits=\"true\"/>\n"
       << "<option gravity=\"0 0 0\"/>\n"
       << "<worldbody>\n<body name=\"" << options.prefix << "mount\" " << placement(root) << ">\n"
       << hand_bodies_mjcf(hand, options) << "</body>\n</worldbody>\n";
   const std::string couplings = hand_couplings_mjcf(hand, options);
   if (!couplings.empty()) out << "<equality>\n" << couplings << "</equality>\n";
   out << "</mujoco>\n";
   return out.str();
}

} // namespace gaze::sim
