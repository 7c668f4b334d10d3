#pragma once
/// @file view_set.h
/// @brief View sets Ξ: the candidate camera poses, numbered by position. Built from the paper's two
/// concentric hemispheres (hemisphere_views), from an explicit pose list, or from JSON.
///
/// A view's index is its position in the set; ties between equal utilities go to the lower index
/// (SPEC.md Eq. 6), and view 0 is the fixed first view of Alg. 2.

#include "core/views/camera_frame.h"

#include <gaze/types.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gaze {

/// @brief Most views a set may hold: guards configs against accidental huge allocations.
inline constexpr size_t kMaxViews = 1000000;

/// @brief Ξ: an ordered list of camera poses (optical frame → world), each with `index` = position.
class ViewSet {
public:
   /// @brief The empty set.
   ViewSet() = default;

   /// @brief The set of `poses` in order. Each pose is checked (check_pose, named "views[i]") and its
   /// quaternion scaled to unit length with w ≥ 0. Throws GAZE_ERROR_INVALID_ARGUMENT.
   explicit ViewSet(const std::vector<gaze_pose_t> &poses);

   size_t size() const noexcept { return views_.size(); }
   bool empty() const noexcept { return views_.empty(); }
   /// @brief The view at `position` (unchecked).
   const gaze_view_t &operator[](size_t position) const noexcept { return views_[position]; }
   /// @brief The view at `position`; GAZE_ERROR_INVALID_ARGUMENT naming it when out of range.
   const gaze_view_t &at(size_t position) const;
   /// @brief All views, `views()[i].index == i`: the array a utility query borrows.
   const std::vector<gaze_view_t> &views() const noexcept { return views_; }
   /// @brief The poses alone, in order.
   std::vector<gaze_pose_t> poses() const;

private:
   std::vector<gaze_view_t> views_;
};

/// @brief The paper's layout: shells (concentric hemispheres) around the workspace centre, each a
/// golden-angle spiral over an equal-area elevation band, every view looking at the centre.
/// Angles in degrees (the `_deg` suffix says so); lengths in metres.
struct HemisphereParameters {
   gaze_vec3_t centre = {0.0, 0.0, 0.1};  ///< what every view looks at: 10 cm above the table top (z = 0)
   std::vector<double> radii = {0.45, 0.65};  ///< one per shell; the frustum holds the object, the Carmine's range (0.35–1.4 m) holds both
   std::vector<uint32_t> counts = {17, 17};   ///< views per shell, paper: 34 in all
   double elevation_min_deg = 20.0;  ///< above the centre's horizontal plane; lower views graze the table
   double elevation_max_deg = 80.0;  ///< higher views crowd the zenith, where the azimuth stops mattering
   double azimuth_deg = 0.0;         ///< azimuth of view 0 (from world +x, counter-clockwise about +z)
   double shell_azimuth_offset_deg = 180.0;  ///< shell s turns by s times this: 180° puts the shells' views furthest apart
};

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what`.<field> unless the centre is finite, there
/// is at least one shell, radii and counts have equal lengths, every radius is finite and positive,
/// every count ≥ 1 with at most kMaxViews in all, 0 ≤ elevation_min_deg ≤ elevation_max_deg ≤ 90,
/// and the azimuths are finite.
void check_hemisphere_parameters(const HemisphereParameters &parameters, const std::string &what = "hemisphere");

/// @brief Parameters from a JSON object with any of the keys centre, radii, counts, elevation_min_deg,
/// elevation_max_deg, azimuth_deg, shell_azimuth_offset_deg; absent keys keep their defaults.
/// Unknown keys, wrong types and invalid values throw GAZE_ERROR_CONFIG naming the key.
HemisphereParameters hemisphere_parameters_from_json(const nlohmann::json &config);

/// @brief Every parameter as JSON (the effective config a results record stores).
nlohmann::json hemisphere_parameters_to_json(const HemisphereParameters &parameters);

/// @brief The view set of `parameters` (checked first).
///
/// Shell s (radius radii[s], n = counts[s] views) places its spiral point k = 0 … n−1 at elevation e_k
/// with sin e_k = sin e_min + (k + ½)/n · (sin e_max − sin e_min), which gives each view an equal
/// area of the band, and at azimuth φ_k = azimuth_deg + s · shell_azimuth_offset_deg + (k − ⌊n/2⌋) · g,
/// g = 180°(3 − √5) the golden angle. Shells are listed in order; within a shell the views run from
/// the middle point k = ⌊n/2⌋ up the spiral, then on from k = 0.
///
/// View 0, the fixed first view, is thus shell 0's middle point: with the defaults the camera is
/// 0.45 m from the centre at azimuth 0° (on the +x side) and elevation 41.6°, seeing the object's
/// top and one side with the table around it.
ViewSet hemisphere_views(const HemisphereParameters &parameters = {});

/// @brief A set from a JSON array whose entries are {"position": [x, y, z], "orientation":
/// [x, y, z, w]} or {"position": [x, y, z], "look_at": [x, y, z]} (look_at with the default up hint).
/// Throws GAZE_ERROR_CONFIG naming the entry and the field (e.g. "views[3].orientation: …") for a
/// non-array, a non-object entry, a missing, extra or unknown key, a wrong type or length, a value
/// that is not finite, a quaternion further than 1e-3 from unit length, or a look_at point at the
/// position. Quaternions are normalised.
ViewSet view_set_from_json(const nlohmann::json &list);

/// @brief view_set_from_json of parsed `text`; text that is not JSON throws GAZE_ERROR_CONFIG.
ViewSet view_set_from_json_text(const std::string &text);

/// @brief The set as a JSON array of {"position", "orientation"}; doubles are written so they read
/// back bit for bit.
nlohmann::json view_set_to_json(const ViewSet &views);

} // namespace gaze
