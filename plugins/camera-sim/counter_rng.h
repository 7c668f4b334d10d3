#pragma once
/// @file counter_rng.h
/// @brief A counter-based random stream per (seed, pixel): the numbers a pixel draws depend on the
/// seed and its index only, never on which thread renders it or in which order.

#include <cmath>
#include <cstdint>

namespace gaze::camera_sim {

/// @brief SplitMix64's finaliser: a bijective 64-bit mixer.
inline uint64_t mix64(uint64_t x) noexcept {
   x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
   x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
   return x ^ (x >> 31);
}

/// @brief The 128-layer ziggurat of the standard normal density f(x) = exp(−x²/2) (Marsaglia and
/// Tsang 2000): layer i spans [0, x[i]] between heights f(x[i]) and f(x[i+1]); every layer has the
/// area v, layer 0 including the tail beyond r = x[1].
class NormalZiggurat {
public:
   static constexpr int kLayers = 128;
   static constexpr double kR = 3.442619855899;           ///< x[1], where the tail begins
   static constexpr double kV = 9.91256303526217e-3;      ///< the area of each layer

   static const NormalZiggurat &get() {
      static const NormalZiggurat z;
      return z;
   }

   double x[kLayers + 1]; ///< x[0] = v / f(r) (the base layer's width with its tail folded in), x[128] = 0
   double f[kLayers + 1]; ///< f(x[i])

private:
   NormalZiggurat() {
      x[0] = kV / std::exp(-0.5 * kR * kR);
      x[1] = kR;
      for (int i = 1; i < kLayers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(std::exp(-0.5 * x[i] * x[i]) + kV / x[i]));
      x[kLayers] = 0.0;
      for (int i = 0; i <= kLayers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
   }
};

/// @brief Draw k of stream (seed, index) is mix64(key + k · γ) with key = mix64(mix64(seed) + index · γ'),
/// γ the golden-ratio increment: SplitMix64 started at a hashed key.
class CounterRng {
public:
   CounterRng(uint64_t seed, uint64_t index) noexcept
       : key_(mix64(mix64(seed ^ 0x6A09E667F3BCC909ull) + (index + 1) * 0xD1B54A32D192ED03ull)) {}

   uint64_t next() noexcept { return mix64(key_ += 0x9E3779B97F4A7C15ull); }

   /// Uniform in [0, 1), 53 bits.
   double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

   /// One standard normal value (the ziggurat: one draw, a multiply and a compare 98.8 % of the time).
   double normal() noexcept {
      const NormalZiggurat &z = NormalZiggurat::get();
      for (;;) {
         const uint64_t bits = next();
         const int i = static_cast<int>(bits & (NormalZiggurat::kLayers - 1));
         const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;  // [−1, 1), independent of i
         const double v = u * z.x[i];
         if (std::fabs(v) < z.x[i + 1]) return v;  // inside the layer's rectangle under the curve
         if (i == 0) {                              // the tail beyond r (Marsaglia's method)
            double t, y;
            do {
               t = -std::log(1.0 - uniform()) / NormalZiggurat::kR;
               y = -std::log(1.0 - uniform());
            } while (y + y < t * t);
            return u < 0 ? -(NormalZiggurat::kR + t) : NormalZiggurat::kR + t;
         }
         // The wedge between the rectangle and the curve.
         if (z.f[i] + uniform() * (z.f[i + 1] - z.f[i]) < std::exp(-0.5 * v * v)) return v;
      }
   }

private:
   uint64_t key_;
};

} // namespace gaze::camera_sim
