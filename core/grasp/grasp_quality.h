#pragma once
/// @file grasp_quality.h
/// @brief The Ferrari–Canny quality ε of a set of point contacts with Coulomb friction: the radius
/// of the largest ball about the origin inside the convex hull of the contacts' unit wrenches (the
/// L1 grasp wrench space), docs/grasp-quality.md.
///
/// Conventions:
/// - Contacts are gaze_contact_t: n_i points out of the object, toward the finger (SPEC.md gap 6).
///   The finger pushes along the inward normal −n_i. `weight` and `link` play no part in ε.
/// - Each friction cone is an inscribed polygonal cone of `cone_edges` edges
///   f_ij = −n_i + μ (cos θ_j t1 + sin θ_j t2), θ_j = 2πj/m: the normal component of every edge is 1,
///   so the hull bounds the sum of the normal forces by 1 (Ferrari & Canny's L1 grasp, the form
///   GraspIt! computes) and ε never decreases as μ grows.
/// - Wrench w_ij = (f_ij, λ (p_i − c) × f_ij) with c the object's reference point (the centroid of
///   its cloud) and λ the torque scale, 1/m: forces and torques are made commensurate so the hull
///   is a hull in one unit. The default λ is 1 / max_i |p_i − c|, which makes ε invariant under a
///   uniform scaling of the grasp; a planner ranking grasps of one object passes one λ for all of
///   them (object_torque_scale()).

#include <gaze/types.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace gaze {

/// @brief Below this ε the origin counts as on the hull's boundary: no force closure.
inline constexpr double kForceClosureTolerance = 1e-9;

/// @brief The options of ferrari_canny_epsilon().
struct GraspQualityOptions {
   double friction = 0.5;     ///< μ, Coulomb coefficient, ≥ 0 and finite
   int cone_edges = 8;        ///< edges of each polygonal friction cone, 3 … 64
   double torque_scale = 0.0; ///< λ in 1/m, > 0; 0 chooses 1 / max_i |p_i − c|
};

/// @brief ε and what the hull says about the grasp.
struct GraspQuality {
   double epsilon = 0.0;          ///< Ferrari–Canny ε ≥ 0; 0 when not in force closure
   bool force_closure = false;    ///< whether the origin is strictly inside the hull (ε > kForceClosureTolerance)
   double facet_margin = 0.0;     ///< signed margin of the nearest facet (HullOriginMargin::margin); 0 when no hull
   std::array<double, 6> weakest_wrench{};  ///< unit normal of the nearest facet: the disturbance the grasp resists least
   int wrench_rank = 0;           ///< dimension spanned by the contact wrenches (6 needed for closure)
   double torque_scale = 0.0;     ///< the λ used, 1/m
   size_t wrench_count = 0;       ///< contacts × cone edges
   std::string reason;            ///< empty in force closure, otherwise why ε = 0
};

/// @brief ε of the contacts about `reference` (the object's centroid).
/// Fewer than two contacts, wrenches spanning fewer than six dimensions, a Qhull failure and an
/// origin outside or on the hull all give ε = 0 with `reason` saying which; never an abort.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT naming the contact and field for a non-finite
/// position or normal, a zero normal (|n| < 1e-9; any other length is normalised), a non-finite
/// reference; GAZE_ERROR_CONFIG naming the option for μ, cone_edges or torque_scale
/// out of range. [thread-safe]
GraspQuality ferrari_canny_epsilon(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference,
                                   const GraspQualityOptions &options = {});

/// @brief The unit wrenches w_ij of the contacts, 6 values each, contact-major (as ε uses them);
/// checked as ferrari_canny_epsilon(), λ must be given (> 0).
std::vector<double> contact_wrenches(const std::vector<gaze_contact_t> &contacts, const Eigen::Vector3d &reference,
                                     double friction, int cone_edges, double torque_scale);

/// @brief 1 / max |x − reference| over the finite points of a cloud (x y z floats, `count` points):
/// one torque scale per object, so the ε of its grasps compare.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT when no finite point lies away from the reference.
double object_torque_scale(const float *xyz, size_t count, const Eigen::Vector3d &reference);

} // namespace gaze
