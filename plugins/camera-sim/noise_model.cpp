#include "plugins/camera-sim/noise_model.h"

#include "plugins/camera-sim/counter_rng.h"
#include "plugins/camera-sim/pose_math.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gaze::camera_sim {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kMaxIncidenceLimit = 85.0 * kHalfPi / 90.0;

/// Functions of the incidence tabulated over c = cos θ ∈ [0, 1] (kBins + 1 knots), so that no pixel
/// needs acos: g² = (θ / (π/2 − θ))² for σ_z (interpolated linearly: relative error < 1e-5 up to 85°)
/// and, for σ_L(θ) at each knot, the distribution of the lateral shift round(σ_L · N(0, 1)) as
/// cumulative 31-bit thresholds of |shift| = 0, 1, …, kMaxShift − 1.
class IncidenceTables {
public:
   static constexpr int kBins = 4096;
   static constexpr int kMaxShift = 8;

   static const IncidenceTables &get() {
      static const IncidenceTables tables;
      return tables;
   }

   double g_squared(double c) const {
      const double x = std::clamp(c, 0.0, 1.0) * kBins;
      const int i = std::min(static_cast<int>(x), kBins - 1);
      return g2_[i] + (x - i) * (g2_[i + 1] - g2_[i]);
   }

   /// Two independent draws of round(σ_L(θ) · N(0, 1)), θ the incidence of cos θ = c, from 64
   /// random bits: 31 bits of magnitude and a sign bit each.
   void lateral_shifts(double c, uint64_t bits, int &first, int &second) const {
      const uint32_t *t = thresholds_[static_cast<int>(std::clamp(c, 0.0, 1.0) * kBins + 0.5)];
      first = shift(t, static_cast<uint32_t>(bits >> 33), static_cast<int>((bits >> 32) & 1));
      second = shift(t, static_cast<uint32_t>(bits >> 1) & 0x7FFFFFFFu, static_cast<int>(bits & 1));
   }

private:
   static int shift(const uint32_t *t, uint32_t u, int sign) {
      int m = 0;  // |shift|: how many of the increasing thresholds u reaches (no early exit: no branches)
      for (int j = 0; j < kMaxShift; ++j) m += u >= t[j];
      return (m ^ -sign) + sign;  // −m when the sign bit is set
   }

   IncidenceTables() {
      for (int i = 0; i <= kBins; ++i) {
         // Knot 0 (θ = 90°) would be infinite; it is only reached by incidences beyond the 85° limit.
         const double theta = std::min(std::acos(static_cast<double>(i) / kBins), kMaxIncidenceLimit + 1e-3);
         const double g = theta / (kHalfPi - theta);
         g2_[i] = g * g;
         const double sigma = lateral_sigma(theta);
         for (int m = 0; m < kMaxShift; ++m) {
            const double p = std::erf((m + 0.5) / (sigma * std::sqrt(2.0)));  // P(|round(σ N)| ≤ m)
            thresholds_[i][m] = static_cast<uint32_t>(std::min(2147483647.0, std::floor(p * 2147483648.0)));
         }
      }
   }

   double g2_[kBins + 1];
   uint32_t thresholds_[kBins + 1][kMaxShift];
};

} // namespace

const char *profile_name(NoiseProfile profile) noexcept {
   return profile == NoiseProfile::ideal ? "ideal" : "nguyen2012";
}

void check_noise_params(const NoiseParams &p) {
   auto refuse = [](const std::string &what) { throw std::invalid_argument("noise parameters: " + what); };
   if (!(p.dropout >= 0 && p.dropout <= 1)) refuse("dropout must be within [0, 1]");
   if (!(p.transparent_dropout >= 0 && p.transparent_dropout <= 1)) refuse("transparent_dropout must be within [0, 1]");
   if (!(p.max_incidence > 0 && p.max_incidence <= kMaxIncidenceLimit)) refuse("max_incidence must be within (0, 85 degrees]");
   if (!(p.baseline > 0 && std::isfinite(p.baseline))) refuse("baseline must be positive");
   if (!(p.disparity_step > 0 && std::isfinite(p.disparity_step))) refuse("disparity_step must be positive");
}

double axial_sigma(double z, double theta) noexcept {
   const double g = theta / (kHalfPi - theta);
   return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4) + 0.0001 / std::sqrt(z) * g * g;
}

double lateral_sigma(double theta) noexcept { return 0.8 + 0.035 * theta / (kHalfPi - theta); }

float quantise_depth(double z, double fx, double baseline, double step) noexcept {
   const double disparity = std::nearbyint(fx * baseline / z / step) * step;
   return disparity > 0 ? static_cast<float>(fx * baseline / disparity) : 0.0f;
}

RenderOptions render_options_for(const NoiseParams &params) noexcept {
   RenderOptions o;
   const bool sensor = params.profile == NoiseProfile::nguyen2012;
   o.projector_shadows = sensor;
   o.surfaces_behind_transparent = sensor;
   o.projector_baseline = params.baseline;
   return o;
}

NoiseModel::NoiseModel(const gaze_intrinsics_t &intrinsics, const NoiseParams &params)
    : intrinsics_(intrinsics), params_(params), cos_max_incidence_(std::cos(params.max_incidence)),
      disparity_units_(intrinsics.fx * params.baseline / params.disparity_step) {
   check_noise_params(params);
   check_intrinsics(intrinsics);
   const gaze_intrinsics_t &k = intrinsics_;
   for (uint32_t c = 0; c < k.width; ++c) ray_x_.push_back((c - k.cx) / k.fx);
   for (uint32_t r = 0; r < k.height; ++r) ray_y_.push_back((r - k.cy) / k.fy);
   inverse_ray_length_.resize(static_cast<size_t>(k.width) * k.height);
   for (uint32_t r = 0; r < k.height; ++r)
      for (uint32_t c = 0; c < k.width; ++c)
         inverse_ray_length_[static_cast<size_t>(r) * k.width + c] =
            static_cast<float>(1.0 / std::sqrt(ray_x_[c] * ray_x_[c] + ray_y_[r] * ray_y_[r] + 1.0));
   // Beyond these many steps every depth is nearer than min_range.
   const double most = std::floor(disparity_units_ / k.min_range) + 2;
   step_depth_.resize(static_cast<size_t>(std::min(most, 1e7)));
   for (size_t steps = 1; steps < step_depth_.size(); ++steps)
      step_depth_[steps] = static_cast<float>(k.fx * params.baseline / (steps * params.disparity_step));
   IncidenceTables::get();
}

float NoiseModel::sensor_depth(const RenderedImage &clean, uint64_t seed, uint32_t col, uint32_t row) const {
   const NoiseParams &p = params_;
   const IncidenceTables &tables = IncidenceTables::get();
   const uint32_t w = clean.width, h = clean.height;
   // cos θ between the ray through pixel j = (c, r) and the unit normal n (optical frame, facing the camera).
   auto incidence_cosine = [&](uint32_t c, uint32_t r, size_t j, const float *n) {
      return std::min(1.0, -(n[0] * ray_x_[c] + n[1] * ray_y_[r] + n[2]) * static_cast<double>(inverse_ray_length_[j]));
   };
   const size_t i = static_cast<size_t>(row) * w + col;
   CounterRng rng(seed, i);
   if (rng.uniform() < p.dropout) return 0.0f;

   // Lateral noise: p reports the surface of pixel p + round(σ_L(θ_p) · N(0, I₂)).
   uint32_t scol = col, srow = row;
   if (p.lateral_noise) {
      double c = 1.0;  // θ_p = 0 where p sees nothing
      if (clean.depth[i] > 0) c = std::max(incidence_cosine(col, row, i, &clean.normal[3 * i]), cos_max_incidence_);
      int dc, dr;
      tables.lateral_shifts(c, rng.next(), dc, dr);
      scol = static_cast<uint32_t>(std::clamp<long>(static_cast<long>(col) + dc, 0, static_cast<long>(w) - 1));
      srow = static_cast<uint32_t>(std::clamp<long>(static_cast<long>(row) + dr, 0, static_cast<long>(h) - 1));
   }
   const size_t s = static_cast<size_t>(srow) * w + scol;

   double z = clean.depth[s];
   const float *n = &clean.normal[3 * s];
   if (!(z > 0)) return 0.0f;
   if (clean.flags[s] & kSurfaceTransparent) {
      if (rng.uniform() < p.transparent_dropout) return 0.0f;
      z = clean.behind_depth[s];
      n = &clean.behind_normal[3 * s];
      if (!(z > 0)) return 0.0f;
   }
   if (clean.flags[s] & kSurfaceShadowed) return 0.0f;
   const double c = incidence_cosine(scol, srow, s, n);
   if (!(c >= cos_max_incidence_)) return 0.0f;

   // Axial noise: σ_z = 0.0012 + 0.0019 (z − 0.4)² + (0.0001 / √z) · θ² / (π/2 − θ)².
   const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4) + 0.0001 / std::sqrt(z) * tables.g_squared(c);
   z += sigma * rng.normal();
   if (!(z > 0)) return 0.0f;
   // Disparity quantisation: the nearest whole number of steps of fx · baseline / z.
   const double steps = disparity_units_ / z + 0.5;
   if (!(steps >= 1.0 && steps < static_cast<double>(step_depth_.size()))) return 0.0f;
   const float q = step_depth_[static_cast<size_t>(steps)];
   return q >= intrinsics_.min_range && q <= intrinsics_.max_range ? q : 0.0f;
}

void NoiseModel::apply(const RenderedImage &clean, uint64_t seed, std::vector<float> &depth) const {
   if (clean.width != intrinsics_.width || clean.height != intrinsics_.height)
      throw std::invalid_argument("apply_noise: the rendering is " + std::to_string(clean.width) + " x " +
                                  std::to_string(clean.height) + " but the intrinsics say " +
                                  std::to_string(intrinsics_.width) + " x " + std::to_string(intrinsics_.height));
   const uint32_t w = clean.width;
   const float lo = static_cast<float>(intrinsics_.min_range), hi = static_cast<float>(intrinsics_.max_range);
   depth.resize(static_cast<size_t>(w) * clean.height);
   tbb::parallel_for(tbb::blocked_range<uint32_t>(0, clean.height), [&](const tbb::blocked_range<uint32_t> &rows) {
      for (uint32_t row = rows.begin(); row != rows.end(); ++row) {
         float *out = &depth[static_cast<size_t>(row) * w];
         const float *in = &clean.depth[static_cast<size_t>(row) * w];
         if (params_.profile == NoiseProfile::ideal)
            for (uint32_t col = 0; col < w; ++col) out[col] = in[col] >= lo && in[col] <= hi ? in[col] : 0.0f;
         else
            for (uint32_t col = 0; col < w; ++col) out[col] = sensor_depth(clean, seed, col, row);
      }
   });
}

void apply_noise(const RenderedImage &clean, const gaze_intrinsics_t &intrinsics, const NoiseParams &params,
                 uint64_t seed, std::vector<float> &depth) {
   NoiseModel(intrinsics, params).apply(clean, seed, depth);
}

} // namespace gaze::camera_sim
