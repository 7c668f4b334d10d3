#include "plugins/robot-sim/lift_test.h"

#include "core/common/error.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace gaze::sim {

void MujocoModel::ModelDeleter::operator()(mjModel_ *m) const { mj_deleteModel(m); }
void MujocoModel::DataDeleter::operator()(mjData_ *d) const { mj_deleteData(d); }

namespace {

// MuJoCo's default error handler prints, waits for Enter and exits. While a guarded call runs, errors
// jump back to it (MuJoCo is C: no destructors run in its frames) and warnings are recorded.
thread_local std::jmp_buf *t_jump = nullptr;
thread_local std::string t_message;

void on_error(const char *message) {
   t_message = std::string("MuJoCo error: ") + message;
   if (t_jump) std::longjmp(*t_jump, 1);
   // Outside a guarded call there is nowhere to return to.
   std::fprintf(stderr, "%s\n", t_message.c_str());
   std::abort();
}

void on_warning(const char *message) {
   if (t_message.empty()) t_message = std::string("MuJoCo warning: ") + message;
}

void install_handlers() {
   mju_user_error = on_error;
   mju_user_warning = on_warning;
}

/// One guarded step loop; no object with a destructor lives in this frame across setjmp.
bool step_loop(const mjModel *m, mjData *d, int steps) {
   std::jmp_buf jump;
   std::jmp_buf *previous = t_jump;
   t_jump = &jump;
   if (setjmp(jump) != 0) {
      t_jump = previous;
      return false;
   }
   for (int i = 0; i < steps; ++i) mj_step(m, d);
   t_jump = previous;
   return true;
}

} // namespace

MujocoModel load_mjcf(const std::string &xml, std::string &error) {
   install_handlers();
   MujocoModel out;
   std::unique_ptr<mjVFS> vfs(new mjVFS);
   mj_defaultVFS(vfs.get());
   const char *name = "lift_scene.xml";
   if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
      error = "cannot create the model file in MuJoCo's virtual file system";
      return out;
   }
   const int index = mj_findFileVFS(vfs.get(), name);
   std::memcpy(vfs->filedata[index], xml.data(), xml.size());
   char message[1000] = {0};
   t_message.clear();
   mjModel *m = mj_loadXML(name, vfs.get(), message, sizeof message);
   mj_deleteVFS(vfs.get());
   if (!m) {
      error = message[0] ? message : "mj_loadXML failed";
      return out;
   }
   out.model.reset(m);
   out.data.reset(mj_makeData(m));
   if (!out.data) {
      out.model.reset();
      error = "mj_makeData failed";
   }
   return out;
}

std::string warnings_of(const mjData *d) {
   static const char *const kNames[mjNWARNING] = {"singular inertia", "contact list full", "constraint list full",
                                                  "visual geoms full", "bad qpos", "bad qvel", "bad qacc", "bad ctrl"};
   std::string text;
   for (int i = 0; i < mjNWARNING; ++i)
      if (d->warning[i].number > 0)
         text += (text.empty() ? "" : ", ") + std::string(kNames[i]) + " (" + std::to_string(d->warning[i].number) + ")";
   return text.empty() ? text : "MuJoCo warnings: " + text;
}

bool guarded_steps(const mjModel *m, mjData *d, int steps, std::string &error) {
   install_handlers();
   t_message.clear();
   const bool ok = step_loop(m, d, steps);
   const std::string counted = warnings_of(d);
   if (ok && counted.empty() && t_message.empty()) return true;
   error = !t_message.empty() ? t_message : counted;
   if (!ok) mj_resetData(m, d);
   return false;
}

namespace {

Eigen::Isometry3d body_pose(const mjData *d, int body) {
   Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
   t.translation() = Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
   t.linear() = Eigen::Quaterniond(d->xquat[4 * body], d->xquat[4 * body + 1], d->xquat[4 * body + 2], d->xquat[4 * body + 3])
                   .normalized()
                   .toRotationMatrix();
   return t;
}

void set_mocap(mjData *d, const Eigen::Isometry3d &pose) {
   const Eigen::Quaterniond q(pose.linear());
   for (int k = 0; k < 3; ++k) d->mocap_pos[k] = pose.translation()[k];
   d->mocap_quat[0] = q.w();
   d->mocap_quat[1] = q.x();
   d->mocap_quat[2] = q.y();
   d->mocap_quat[3] = q.z();
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double s) {
   Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
   t.translation() = (1 - s) * a.translation() + s * b.translation();
   t.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
   return t;
}

double smooth(double s) {
   s = std::clamp(s, 0.0, 1.0);
   return s * s * (3 - 2 * s);
}

LiftOutcome failed(LiftOutcome o, gaze_grasp_result_t result, std::string reason) {
   o.result = result;
   o.lifted = false;
   o.clean = false;
   o.reason = std::move(reason);
   return o;
}

} // namespace

LiftOutcome run_lift_test(const HandModel &hand, const ObjectModel &object, const gaze_pose_t &object_pose,
                          const gaze_grasp_t &grasp, const LiftTestOptions &o) {
   LiftOutcome out;
   const gaze_trajectory_t &tau = grasp.trajectory;
   const size_t nj = hand.joint_count();
   if (tau.waypoint_count == 0 || !tau.waypoints) return failed(out, GAZE_GRASP_ERROR, "the trajectory has no waypoints");
   // Joint vectors must be the hand's and within its limits: the servos would clamp silently.
   try {
      for (uint32_t i = 0; i < tau.waypoint_count; ++i)
         hand.check_joints(tau.waypoints[i].joints, tau.waypoints[i].joint_count, "waypoint " + std::to_string(i));
      if (tau.squeeze_joint_count != 0) hand.check_joints(tau.squeeze_joints, tau.squeeze_joint_count, "squeeze_joints");
   } catch (const Error &e) {
      return failed(out, GAZE_GRASP_ERROR, e.what());
   }

   std::string error;
   MujocoModel sim = load_mjcf(lift_scene_mjcf(hand, object, object_pose, tau.waypoints[0].wrist, o.scene), error);
   if (!sim.model) return failed(out, GAZE_GRASP_ERROR, "the scene does not load: " + error);
   const mjModel *m = sim.model.get();
   mjData *d = sim.data.get();
   if (m->nu != static_cast<int>(nj)) return failed(out, GAZE_GRASP_ERROR, "actuator count differs from the joint count");

   const int object_body = mj_name2id(m, mjOBJ_BODY, "object");
   const int hand_body = mj_name2id(m, mjOBJ_BODY, "hand_base");
   const int first_hand_body = hand_body;
   const int last_hand_body = m->nbody - 1;  // the hand's bodies come last in the worldbody

   // Start the fingers at the first waypoint's configuration (coupled joints included).
   auto clamp_joint = [&](size_t i, double q) { return std::clamp(q, hand.lower(i), hand.upper(i)); };
   {
      std::vector<double> angles(hand.link_count(), 0.0);
      hand.joint_angles(tau.waypoints[0].joints, angles.data());
      for (size_t l = 0; l < hand.link_count(); ++l) {
         const LinkDescription &link = hand.links()[l];
         if (link.parent < 0 || link.joint.type != JointType::revolute) continue;
         const int j = mj_name2id(m, mjOBJ_JOINT, ("hand_" + link.joint.name).c_str());
         if (j >= 0) d->qpos[m->jnt_qposadr[j]] = angles[l];
      }
      for (size_t i = 0; i < nj; ++i) d->ctrl[i] = clamp_joint(i, tau.waypoints[0].joints[i]);
      mj_forward(m, d);
   }

   const double dt = m->opt.timestep;
   auto steps_of = [dt](double seconds) { return std::max(0, static_cast<int>(std::lround(seconds / dt))); };
   // Calls visit(contact index, hand geom) for every contact between a hand geom and the object.
   auto for_each_hand_contact = [&](const auto &visit) {
      for (int c = 0; c < d->ncon; ++c) {
         const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
         const int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
         const bool h1 = b1 >= first_hand_body && b1 <= last_hand_body, h2 = b2 >= first_hand_body && b2 <= last_hand_body;
         if (h1 && b2 == object_body) visit(c, g1);
         if (h2 && b1 == object_body) visit(c, g2);
      }
   };
   std::set<int> touching;
   auto record_contacts = [&]() { for_each_hand_contact([&](int, int geom) { touching.insert(geom); }); };
   // Runs `seconds` of simulation calling `control(s)` with s ∈ (0, 1] before every step.
   auto phase = [&](double seconds, const auto &control, bool watch) -> bool {
      const int n = steps_of(seconds);
      for (int k = 0; k < n; ++k) {
         control(static_cast<double>(k + 1) / n);
         if (!guarded_steps(m, d, 1, error)) return false;
         if (watch) record_contacts();
      }
      out.simulated_seconds += n * dt;
      return true;
   };
   auto hand_pose = [&]() { return body_pose(d, hand_body); };
   auto object_now = [&]() { return body_pose(d, object_body); };
   Eigen::Isometry3d object_settled = Eigen::Isometry3d::Identity();
   auto end_phase = [&](const char *name) {
      LiftPhase phase;
      phase.name = name;
      const Eigen::Isometry3d now = object_now();
      const Eigen::Vector3d shift = now.translation() - object_settled.translation();
      for (int k = 0; k < 3; ++k) phase.shift[k] = shift[k];
      phase.turn = Eigen::AngleAxisd(object_settled.linear().transpose() * now.linear()).angle();
      std::set<int> bodies;
      for_each_hand_contact([&](int c, int geom) {
         mjtNum force[6];
         mj_contactForce(m, d, c, force);
         phase.grip_force += force[0];
         bodies.insert(m->geom_bodyid[geom]);
      });
      for (int b : bodies) {
         const char *body_name = mj_id2name(m, mjOBJ_BODY, b);
         std::string link = body_name ? body_name : "body " + std::to_string(b);
         if (link.rfind("hand_", 0) == 0) link.erase(0, 5);
         phase.touching.push_back(std::move(link));
      }
      out.phases.push_back(std::move(phase));
   };

   // Settle.
   if (!phase(o.settle, [](double) {}, false)) return failed(out, GAZE_GRASP_ERROR, "settling: " + error);
   object_settled = object_now();

   // Approach: the wrist along the waypoints, the joints along all but the last waypoint's.
   const size_t nw = tau.waypoint_count;
   std::vector<Eigen::Isometry3d> wrists(nw);
   for (size_t i = 0; i < nw; ++i) wrists[i] = to_isometry(tau.waypoints[i].wrist);
   std::vector<double> target(nj), from(nj);
   if (nw > 1) {
      const auto approach = [&](double s) {
         const double u = s * static_cast<double>(nw - 1);
         const size_t seg = std::min(static_cast<size_t>(u), nw - 2);
         const double f = smooth(u - static_cast<double>(seg));
         set_mocap(d, interpolate(wrists[seg], wrists[seg + 1], f));
         const size_t ja = seg, jb = std::min(seg + 1, nw - 2);
         for (size_t i = 0; i < nj; ++i)
            d->ctrl[i] = clamp_joint(i, (1 - f) * tau.waypoints[ja].joints[i] + f * tau.waypoints[jb].joints[i]);
      };
      if (!phase(o.approach, approach, true)) return failed(out, GAZE_GRASP_ERROR, "approach: " + error);
   }
   end_phase("approach");
   out.displacement_before_closure = (object_now().translation() - object_settled.translation()).norm();
   out.contacts_before_closure = static_cast<unsigned>(touching.size());

   // Close to the grasp configuration, then squeeze.
   const double *grasp_joints = tau.waypoints[nw - 1].joints;
   for (size_t i = 0; i < nj; ++i) from[i] = d->ctrl[i];
   const auto close = [&](double s) {
      for (size_t i = 0; i < nj; ++i) d->ctrl[i] = clamp_joint(i, (1 - s) * from[i] + s * grasp_joints[i]);
   };
   if (!phase(o.close, close, false)) return failed(out, GAZE_GRASP_ERROR, "closing: " + error);
   end_phase("close");
   for (size_t i = 0; i < nj; ++i) {
      from[i] = d->ctrl[i];
      if (tau.squeeze_joint_count == nj) {
         target[i] = clamp_joint(i, tau.squeeze_joints[i]);
      } else {
         const bool flexion = std::abs(hand.links()[hand.actuated_links()[i]].joint.axis.z()) < 0.5;
         target[i] = clamp_joint(i, grasp_joints[i] + (flexion ? o.squeeze_angle : 0.0));
      }
   }
   const auto squeeze = [&](double s) {
      for (size_t i = 0; i < nj; ++i) d->ctrl[i] = (1 - s) * from[i] + s * target[i];
   };
   if (!phase(o.squeeze, squeeze, false)) return failed(out, GAZE_GRASP_ERROR, "squeezing: " + error);
   end_phase("squeeze");
   if (!phase(o.hold, [](double) {}, false)) return failed(out, GAZE_GRASP_ERROR, "holding: " + error);
   end_phase("hold");

   // Lift and hold.
   // The slip's translation is the centre of mass's, in the hand's frame: the object frame's origin
   // is a modelling convention (the paper objects' sits on the table), and measured there a turn of
   // θ in the grip moves it by θ times a lever the modeller chose, counting the turn twice.
   auto centre_in_hand = [&]() {
      return hand_pose().inverse() * Eigen::Vector3d(d->xipos[3 * object_body], d->xipos[3 * object_body + 1],
                                                     d->xipos[3 * object_body + 2]);
   };
   const Eigen::Isometry3d grip = hand_pose().inverse() * object_now();
   const Eigen::Vector3d centre_before_lift = centre_in_hand();
   const Eigen::Vector3d object_before_lift = object_now().translation();
   const Eigen::Isometry3d wrist_grasp = wrists[nw - 1];
   const auto lift = [&](double s) {
      Eigen::Isometry3d w = wrist_grasp;
      w.translation().z() += s * o.lift;
      set_mocap(d, w);
   };
   if (!phase(o.lift / o.lift_speed, lift, false)) return failed(out, GAZE_GRASP_ERROR, "lifting: " + error);
   end_phase("lift");
   if (!phase(o.hold_lifted, [](double) {}, false)) return failed(out, GAZE_GRASP_ERROR, "holding lifted: " + error);
   end_phase("hold_lifted");

   const Eigen::Isometry3d change = grip.inverse() * (hand_pose().inverse() * object_now());
   out.lifted_height = object_now().translation().z() - object_before_lift.z();
   out.slip_translation = (centre_in_hand() - centre_before_lift).norm();
   out.slip_rotation = Eigen::AngleAxisd(change.linear()).angle();
   char text[200];
   if (out.lifted_height < o.min_lift_fraction * o.lift) {
      std::snprintf(text, sizeof text, "the object rose %.1f mm of %.0f mm", 1e3 * out.lifted_height, 1e3 * o.lift);
      return failed(out, GAZE_GRASP_DROPPED, text);
   }
   if (out.slip_translation >= o.max_slip_translation || out.slip_rotation >= o.max_slip_rotation) {
      std::snprintf(text, sizeof text, "the object slipped %.1f mm and %.1f deg in the hand", 1e3 * out.slip_translation,
                    out.slip_rotation * 180.0 / M_PI);
      return failed(out, GAZE_GRASP_SLIPPED, text);
   }
   out.result = GAZE_GRASP_LIFTED;
   out.lifted = true;
   out.clean = out.contacts_before_closure == 0 && out.displacement_before_closure < o.max_clean_displacement;
   out.reason = "lifted";
   return out;
}

std::string describe_phases(const std::vector<LiftPhase> &phases) {
   std::string text;
   for (const LiftPhase &p : phases) {
      char part[160];
      const double moved = std::sqrt(p.shift[0] * p.shift[0] + p.shift[1] * p.shift[1] + p.shift[2] * p.shift[2]);
      std::snprintf(part, sizeof part, "%s%s: moved %.1f mm (z %+.1f), turned %.1f deg, grip %.1f N", text.empty() ? "" : "; ",
                    p.name.c_str(), 1e3 * moved, 1e3 * p.shift[2], p.turn * 180.0 / M_PI, p.grip_force);
      text += part;
      if (!p.touching.empty()) {
         text += " (";
         for (size_t i = 0; i < p.touching.size(); ++i) text += (i ? " " : "") + p.touching[i];
         text += ")";
      }
   }
   return text;
}

gaze_grasp_outcome_t to_c_outcome(const LiftOutcome &o) {
   gaze_grasp_outcome_t c{};
   c.result = o.result;
   c.clean = o.clean ? 1 : 0;
   c.lifted_height = o.lifted_height;
   c.slip_translation = o.slip_translation;
   c.slip_rotation = o.slip_rotation;
   c.displacement_before_closure = o.displacement_before_closure;
   c.contacts_before_closure = o.contacts_before_closure;
   std::snprintf(c.reason, sizeof c.reason, "%s", o.reason.c_str());
   return c;
}

} // namespace gaze::sim
