#pragma once
/// @file sensor_model.h
/// @brief OctoMap's inverse sensor model as the mapping code applies it (SPEC.md, Λ; Eqs. 8–9).

#include "core/common/error.h"

#include <cmath>
#include <sstream>
#include <string>

namespace gaze {

/// @brief Hit and miss probabilities, clamping, occupancy threshold and maximum range of one sensor.
/// @note The defaults are OctoMap's. Log-odds are computed as OctoMap does (a float of
/// ln(p / (1 − p))) so that a map written here and one written by OctoMap hold identical floats.
struct MappingSensorModel {
   double prob_hit = 0.7;              ///< p(occupied | hit), > 0.5
   double prob_miss = 0.4;             ///< p(occupied | ray passed), < 0.5
   double clamp_min = 0.1192;          ///< lower clamping probability; 0 disables the lower clamp
   double clamp_max = 0.971;           ///< upper clamping probability; 1 disables the upper clamp
   double occupancy_threshold = 0.5;   ///< a voxel with p ≥ this is occupied
   double max_range = -1.0;            ///< metres; longer rays mark free space up to here, no hit; < 0: none

   /// @brief OctoMap's log-odds of a probability, as a float.
   static float log_odds(double probability) noexcept {
      return static_cast<float>(std::log(probability / (1.0 - probability)));
   }
   float hit_log_odds() const noexcept { return log_odds(prob_hit); }          ///< L_occ (0.8473)
   float miss_log_odds() const noexcept { return log_odds(prob_miss); }        ///< L_miss (−0.4055)
   float clamp_min_log_odds() const noexcept { return log_odds(clamp_min); }   ///< −2.0 by default
   float clamp_max_log_odds() const noexcept { return log_odds(clamp_max); }   ///< 3.511 by default
   float occupancy_log_odds() const noexcept { return log_odds(occupancy_threshold); }
};

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what` and the field when the model is unusable.
inline void check_sensor_model(const MappingSensorModel &m, const std::string &what) {
   std::ostringstream os;
   if (!(m.prob_hit > 0.5 && m.prob_hit < 1.0)) os << "prob_hit " << m.prob_hit << " must lie in (0.5, 1)";
   else if (!(m.prob_miss > 0.0 && m.prob_miss < 0.5)) os << "prob_miss " << m.prob_miss << " must lie in (0, 0.5)";
   else if (!(m.clamp_min >= 0.0 && m.clamp_min <= m.prob_miss))
      os << "clamp_min " << m.clamp_min << " must lie in [0, prob_miss]";
   else if (!(m.clamp_max >= m.prob_hit && m.clamp_max <= 1.0))
      os << "clamp_max " << m.clamp_max << " must lie in [prob_hit, 1]";
   else if (!(m.occupancy_threshold > 0.0 && m.occupancy_threshold < 1.0))
      os << "occupancy_threshold " << m.occupancy_threshold << " must lie in (0, 1)";
   else if (std::isnan(m.max_range)) os << "max_range is NaN (use a negative value for no limit)";
   else return;
   fail(GAZE_ERROR_INVALID_ARGUMENT, what + ": " + os.str());
}

/// @brief One measurement's update of a voxel's log-odds, exactly as OctoMap's updateNode applies it:
/// no change when already at the clamp in the update's direction, else add and clamp.
/// @note `current` is the voxel's log-odds; an unknown voxel starts at 0, as a new OctoMap node does.
inline float updated_log_odds(float current, float update, float clamp_min, float clamp_max) noexcept {
   if ((update >= 0 && current >= clamp_max) || (update <= 0 && current <= clamp_min)) return current;
   const float sum = current + update;
   if (sum < clamp_min) return clamp_min;
   if (sum > clamp_max) return clamp_max;
   return sum;
}

} // namespace gaze
