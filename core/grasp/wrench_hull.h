#pragma once
/// @file wrench_hull.h
/// @brief Where the origin lies relative to the convex hull of a point set in R^d (d ≤ 8), computed
/// with Qhull (reentrant libqhull_r): the hull's facet planes and the smallest margin from the origin.
///
/// This is the geometric core of the Ferrari–Canny measure (grasp_quality.h), kept apart so that
/// Qhull's C interface, its error codes and its message stream stay in one file.

#include <cstddef>
#include <string>
#include <vector>

namespace gaze {

/// @brief The outcome of one hull computation.
struct HullOriginMargin {
   /// @brief Whether Qhull built the hull; when false `error` says why and the other fields are unset.
   bool built = false;
   /// @brief min over facets of the origin's signed distance to the facet plane, positive inside:
   /// −offset of Qhull's plane n·x + offset = 0 with unit outward n. Equal to the distance from the
   /// origin to the hull's boundary when positive; ≤ 0 when the origin is not strictly inside (its
   /// magnitude then is not a distance to the hull, only a violation margin).
   double margin = 0.0;
   /// @brief The unit outward normal of the facet that attains `margin` (d values).
   std::vector<double> nearest_normal;
   /// @brief Number of hull facets Qhull reported.
   size_t facet_count = 0;
   /// @brief Whether the hull came from the second, merging pass (the first, unmerged one failed).
   bool merged = false;
   /// @brief Qhull's exit code and the first line of its message when `built` is false.
   int qhull_code = 0;
   std::string error;
};

/// @brief The hull of `count` points of dimension `dimension` stored row by row in `points`.
/// First without facet merging (Qhull's `Q0`: about 4× faster on cone wrenches; where it succeeded
/// its margin agreed with the merged hull's to 1e-13 in 600 test grasps), then, when that reports a
/// precision, topology or wide-facet error, with Qhull's default merging, which handles the coplanar
/// sets polygonal friction cones produce. Qhull's errors (too few points, a flat initial simplex,
/// precision trouble, out of memory) come back as `built == false` with its message, never as an
/// abort or a message on stderr; Qhull's long jumps stay inside qh_new_qhull. One qhT per call:
/// [thread-safe].
/// @note The caller checks that the values are finite and that count > dimension; this function
/// does not refuse NaN, it reports Qhull's failure on it.
HullOriginMargin hull_origin_margin(const std::vector<double> &points, int dimension);

} // namespace gaze
