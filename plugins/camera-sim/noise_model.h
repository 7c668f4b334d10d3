#pragma once
/// @file noise_model.h
/// @brief What a PrimeSense Carmine 1.09 reports for an exact rendering (SIMULATION.md "Depth camera").
///
/// Profile `nguyen2012` (the default), per pixel p, in this order:
///  1. random dropout with probability `dropout`;
///  2. lateral noise: p takes the surface of pixel p + round(σ_L(θ_p) · N(0, I₂)) (clamped to the
///     image), σ_L = 0.8 + 0.035 · θ/(π/2 − θ) px, θ_p the incidence at p (0 where p sees nothing,
///     capped at max_incidence); the rounded shift is drawn exactly from its distribution, tabulated
///     over cos θ;
///  3. that surface: nothing → invalid; transparent → invalid with probability transparent_dropout,
///     else the first opaque surface behind it; not lit by the IR projector → invalid; incidence
///     θ > max_incidence → invalid;
///  4. axial noise: z + σ_z(z, θ) · N(0, 1), σ_z = 0.0012 + 0.0019 (z − 0.4)² + (0.0001/√z) θ²/(π/2 − θ)² m;
///  5. disparity quantisation: d = fx · b / z rounded to a multiple of disparity_step, z = fx · b / d;
///  6. outside [min_range, max_range] → invalid.
/// θ is the angle between the pixel's ray and the surface normal. Profile `ideal` returns the exact
/// first-surface depth (transparent surfaces included), invalid only outside the range.
/// Randomness comes from CounterRng(seed, pixel index) (normals by a ziggurat): bit-identical for
/// any thread count.

#include "plugins/camera-sim/depth_renderer.h"

#include <gaze/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gaze::camera_sim {

enum class NoiseProfile { ideal, nguyen2012 };

/// @brief "ideal" or "nguyen2012".
const char *profile_name(NoiseProfile profile) noexcept;

struct NoiseParams {
   NoiseProfile profile = NoiseProfile::nguyen2012;
   double dropout = 0.02;             ///< random dropout probability (the Carmine loses 1–3 %)
   double transparent_dropout = 0.9;  ///< a transparent first surface gives no depth with this probability
   double max_incidence = 75.0 * 3.14159265358979323846 / 180.0; ///< grazing limit θ (rad), at most 85°
   double baseline = 0.075;           ///< IR projector offset along the camera's x axis (m)
   double disparity_step = 0.125;     ///< px
   bool lateral_noise = true;         ///< step 2; off, each pixel reports its own surface
};

/// @brief Checks the parameters (probabilities in [0, 1], max_incidence in (0, 85°], positive baseline
/// and step); throws std::invalid_argument naming the field.
void check_noise_params(const NoiseParams &params);

/// @brief σ_z of Nguyen et al. 2012 (m) at depth z (m) and incidence θ (rad, < π/2).
double axial_sigma(double z, double theta) noexcept;

/// @brief σ_L of Nguyen et al. 2012 (px) at incidence θ (rad, < π/2).
double lateral_sigma(double theta) noexcept;

/// @brief z after rounding the disparity fx · baseline / z to a multiple of `step` px; 0 when the
/// rounded disparity is 0.
float quantise_depth(double z, double fx, double baseline, double step) noexcept;

/// @brief What the renderer must produce for `params`: projector shadows and surfaces behind
/// transparent ones for nguyen2012, neither for ideal.
RenderOptions render_options_for(const NoiseParams &params) noexcept;

/// @brief The noise model of one camera: `params` with the tables that depend on the intrinsics
/// (per-pixel ray lengths, the depth of each disparity step). Immutable; apply() is thread-safe.
class NoiseModel {
public:
   /// Throws std::invalid_argument for bad parameters or intrinsics.
   NoiseModel(const gaze_intrinsics_t &intrinsics, const NoiseParams &params);

   const gaze_intrinsics_t &intrinsics() const noexcept { return intrinsics_; }
   const NoiseParams &params() const noexcept { return params_; }

   /// @brief Writes the sensor's depth image of `clean` (rendered with these intrinsics and
   /// render_options_for(params)) to `depth` (width · height floats, 0 = invalid), drawing from
   /// CounterRng(seed, pixel index). Rows in parallel (oneTBB).
   void apply(const RenderedImage &clean, uint64_t seed, std::vector<float> &depth) const;

private:
   float sensor_depth(const RenderedImage &clean, uint64_t seed, uint32_t col, uint32_t row) const;

   gaze_intrinsics_t intrinsics_;
   NoiseParams params_;
   double cos_max_incidence_;
   double disparity_units_;           ///< fx · baseline / disparity_step: disparity steps × depth
   std::vector<double> ray_x_, ray_y_; ///< (col − cx) / fx, (row − cy) / fy
   std::vector<float> inverse_ray_length_; ///< 1 / |((col − cx)/fx, (row − cy)/fy, 1)| per pixel
   std::vector<float> step_depth_;    ///< depth of k disparity steps, for the k that give depths in range
};

/// @brief NoiseModel(intrinsics, params).apply(clean, seed, depth), for a single frame.
void apply_noise(const RenderedImage &clean, const gaze_intrinsics_t &intrinsics, const NoiseParams &params,
                 uint64_t seed, std::vector<float> &depth);

} // namespace gaze::camera_sim
