#include "core/grasp/grasp_quality.h"

#include "core/common/error.h"
#include "core/grasp/wrench_hull.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gaze {

namespace {

constexpr int kWrenchDimension = 6;
/// A singular value below this fraction of the largest counts as zero in the rank of the wrenches.
constexpr double kRankTolerance = 1e-9;

bool finite(const gaze_vec3_t &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
Eigen::Vector3d vector(const gaze_vec3_t &v) { return {v.x, v.y, v.z}; }

std::string contact_field(size_t i, const char *field) {
   return "contacts[" + std::to_string(i) + "]." + field;
}

void check_options(double friction, int cone_edges, double torque_scale) {
   if (!(std::isfinite(friction) && friction >= 0))
      fail(GAZE_ERROR_CONFIG, "friction: μ = " + std::to_string(friction) + " must be finite and ≥ 0");
   if (cone_edges < 3 || cone_edges > 64)
      fail(GAZE_ERROR_CONFIG, "cone_edges: " + std::to_string(cone_edges) + " must lie in 3 … 64");
   if (!(std::isfinite(torque_scale) && torque_scale >= 0))
      fail(GAZE_ERROR_CONFIG, "torque_scale: " + std::to_string(torque_scale) + " must be finite and ≥ 0 (0: automatic)");
}

void check_contacts(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference) {
   if (!reference.allFinite()) fail(GAZE_ERROR_INVALID_ARGUMENT, "reference point is not finite");
   for (size_t i = 0; i < contacts.size(); ++i) {
      if (!finite(contacts[i].position)) fail(GAZE_ERROR_INVALID_ARGUMENT, contact_field(i, "position") + " is not finite");
      if (!finite(contacts[i].normal)) fail(GAZE_ERROR_INVALID_ARGUMENT, contact_field(i, "normal") + " is not finite");
      if (vector(contacts[i].normal).norm() < 1e-9)
         fail(GAZE_ERROR_INVALID_ARGUMENT, contact_field(i, "normal") + " has zero length");
   }
}

/// λ = 1 / max_i |p_i − c|, or 0 when every contact sits on the reference point.
double contact_torque_scale(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference) {
   double largest = 0.0;
   for (const gaze_contact_t &c : contacts) largest = std::max(largest, (vector(c.position) - reference).norm());
   return largest > 0 ? 1.0 / largest : 0.0;
}

/// The unit wrenches, unchecked: options and contacts are valid, torque_scale > 0.
std::vector<double> wrenches(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference,
                             double friction, int cone_edges, double torque_scale) {
   std::vector<double> out;
   out.reserve(contacts.size() * static_cast<size_t>(cone_edges) * kWrenchDimension);
   for (const gaze_contact_t &c : contacts) {
      const Eigen::Vector3d inward = -vector(c.normal).normalized();
      // Any tangent basis will do; the cone polygon's phase about the normal follows from it.
      const Eigen::Vector3d helper = std::fabs(inward.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      const Eigen::Vector3d t1 = inward.cross(helper).normalized();
      const Eigen::Vector3d t2 = inward.cross(t1);
      const Eigen::Vector3d arm = torque_scale * (vector(c.position) - reference);
      for (int j = 0; j < cone_edges; ++j) {
         const double angle = 2.0 * M_PI * j / cone_edges;
         const Eigen::Vector3d force = inward + friction * (std::cos(angle) * t1 + std::sin(angle) * t2);
         const Eigen::Vector3d torque = arm.cross(force);
         out.insert(out.end(), {force.x(), force.y(), force.z(), torque.x(), torque.y(), torque.z()});
      }
   }
   return out;
}

int wrench_rank(const std::vector<double> &w) {
   const Eigen::Index count = static_cast<Eigen::Index>(w.size() / kWrenchDimension);
   const Eigen::Map<const Eigen::Matrix<double, kWrenchDimension, Eigen::Dynamic>> matrix(w.data(), kWrenchDimension, count);
   const Eigen::JacobiSVD<Eigen::Matrix<double, kWrenchDimension, Eigen::Dynamic>> svd(matrix);
   const auto &values = svd.singularValues();
   if (values.size() == 0 || values(0) <= 0) return 0;
   int rank = 0;
   for (Eigen::Index i = 0; i < values.size(); ++i)
      if (values(i) > kRankTolerance * values(0)) ++rank;
   return rank;
}

} // namespace

std::vector<double> contact_wrenches(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference,
                                     double friction, int cone_edges, double torque_scale) {
   check_options(friction, cone_edges, torque_scale);
   if (!(torque_scale > 0)) fail(GAZE_ERROR_CONFIG, "torque_scale: must be > 0 for contact_wrenches");
   check_contacts(contacts, reference);
   return wrenches(contacts, reference, friction, cone_edges, torque_scale);
}

GraspQuality ferrari_canny_epsilon(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference,
                                   const GraspQualityOptions &options) {
   check_options(options.friction, options.cone_edges, options.torque_scale);
   check_contacts(contacts, reference);
   GraspQuality q;
   q.wrench_count = contacts.size() * static_cast<size_t>(options.cone_edges);
   if (contacts.size() < 2) {
      q.reason = std::to_string(contacts.size()) + " contact(s): force closure needs at least 2";
      return q;
   }
   q.torque_scale = options.torque_scale > 0 ? options.torque_scale : contact_torque_scale(contacts, reference);
   if (!(q.torque_scale > 0) || !std::isfinite(q.torque_scale)) {
      q.torque_scale = 0;
      q.reason = "every contact lies on the reference point: no torque scale";
      return q;
   }
   const std::vector<double> w = wrenches(contacts, reference, options.friction, options.cone_edges, q.torque_scale);
   q.wrench_rank = wrench_rank(w);
   if (q.wrench_rank < kWrenchDimension) {
      q.reason = "the contact wrenches span " + std::to_string(q.wrench_rank) +
                 " of 6 dimensions: some disturbance cannot be resisted";
      return q;
   }
   const HullOriginMargin hull = hull_origin_margin(w, kWrenchDimension);
   if (!hull.built) {
      q.reason = "Qhull could not build the wrench hull: " + hull.error;
      return q;
   }
   q.facet_margin = hull.margin;
   std::copy(hull.nearest_normal.begin(), hull.nearest_normal.end(), q.weakest_wrench.begin());
   if (hull.margin <= kForceClosureTolerance) {
      std::ostringstream os;
      os << "the origin is not strictly inside the wrench hull (nearest facet margin " << hull.margin
         << "): no force closure";
      q.reason = os.str();
      return q;
   }
   q.epsilon = hull.margin;
   q.force_closure = true;
   return q;
}

double object_torque_scale(const float *xyz, size_t count, const Eigen::Vector3d &reference) {
   if (!reference.allFinite()) fail(GAZE_ERROR_INVALID_ARGUMENT, "reference point is not finite");
   if (count > 0 && !xyz) fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud: NULL positions with " + std::to_string(count) + " points");
   double largest = 0.0;
   for (size_t i = 0; i < count; ++i) {
      const Eigen::Vector3d p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      if (p.allFinite()) largest = std::max(largest, (p - reference).norm());
   }
   if (!(largest > 0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "cloud: no finite point away from the reference point, no torque scale");
   return 1.0 / largest;
}

} // namespace gaze
