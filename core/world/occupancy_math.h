#pragma once
/// @file occupancy_math.h
/// @brief The per-voxel mathematics of the occupancy map Λ (SPEC.md Eqs. 7–16): OctoMap's inverse
/// sensor model, log-odds ↔ probability, voxel entropy, the predicted update of an imaginary
/// measurement, information gain, u₂ from sums, and the collision terms κ of a swept volume.
///
/// Everything a visibility or swept-volume loop calls per voxel is inline and allocation-free; the
/// constants derived from the sensor model are computed once (SensorLogOdds, CollisionTerms).
/// Natural logarithms throughout, so entropies and gains are in nats.
///
/// @note The map stores log-odds, so the hot functions take log-odds. A NaN log-odds means "no node",
/// i.e. a voxel never observed (DenseGrid's kUnknownLogOdds); those functions that take stored values
/// say how they treat it. OctoMap treats a missing node as p = 0.5, L = 0 (SPEC.md, visible set).

#include <gaze/host/world.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace gaze {

/// @brief OctoMap's inverse sensor model and occupancy rule, as probabilities; the defaults are
/// OctoMap's (OccupancyOcTreeBase: hit 0.7, miss 0.4, clamping 0.1192 / 0.971, threshold 0.5).
struct SensorModel {
   double prob_hit = 0.7;               ///< p(occupied | hit): L_occ of Eq. 9
   double prob_miss = 0.4;              ///< p(occupied | ray passed through): L_miss of Eq. 9
   double clamping_min = 0.1192;        ///< lower clamp of a voxel's probability (log-odds −2.0)
   double clamping_max = 0.971;         ///< upper clamp (log-odds 3.511)
   double occupancy_threshold = 0.5;    ///< p at or above it is occupied, below it free
};

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what`.<field> unless every probability lies in
/// (0, 1), prob_hit > 0.5 > prob_miss (a hit raises the log-odds, a miss lowers it) and
/// clamping_min < clamping_max.
void check_sensor_model(const SensorModel &model, const std::string &what = "sensor_model");

/// @brief Eq. 10 inverted: L = ln(p / (1 − p)); −∞ at p = 0, +∞ at p = 1.
/// @note The same expression as OctoMap's `logodds()`, so `static_cast<float>(log_odds(p))` is the
/// float OctoMap stores for p.
inline double log_odds(double p) noexcept {
   if (p >= 1.0) return p == 1.0 ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
   return std::log(p / (1.0 - p));
}

/// @brief Eq. 10: p = 1 − 1 / (1 + e^L), evaluated as 1 / (1 + e^−L), which is the same number
/// but keeps full relative precision for very negative L (free voxels).
inline double probability(double log_odds_value) noexcept { return 1.0 / (1.0 + std::exp(-log_odds_value)); }

/// @brief Eq. 7: H = −p ln p − (1 − p) ln(1 − p) in nats; exactly 0 at p = 0 and p = 1, NaN
/// outside [0, 1].
inline double entropy(double p) noexcept {
   if (p == 0.0 || p == 1.0) return 0.0;
   return -p * std::log(p) - (1.0 - p) * std::log1p(-p);
}

/// @brief Eq. 7 of the probability of Eq. 10, straight from log-odds:
/// H = ln(1 + e^−|L|) + |L| e^−|L| / (1 + e^−|L|). One exp and one log1p, stable for any |L|,
/// 0 at L = ±∞, ln 2 at L = 0.
inline double entropy_of_log_odds(double log_odds_value) noexcept {
   const double a = std::fabs(log_odds_value);
   if (a == std::numeric_limits<double>::infinity()) return 0.0;
   const double e = std::exp(-a);
   return std::log1p(e) + a * e / (1.0 + e);
}

/// @brief How Eq. 8 treats the sum of log-odds.
enum class UpdateMode {
   clamped,   ///< OctoMap's clamping, as the map would store the update (default)
   unclamped  ///< the literal Eq. 8: L + L(o′) with no bounds
};

/// @brief The sensor model in log-odds, derived once from a checked SensorModel.
struct SensorLogOdds {
   double hit;                  ///< L_occ = ln(0.7 / 0.3) = 0.8473 by default
   double miss;                 ///< L_miss = ln(0.4 / 0.6) = −0.4055
   double clamp_min;            ///< ln(0.1192 / 0.8808) = −2.0000
   double clamp_max;            ///< ln(0.971 / 0.029) = 3.5110
   double occupancy_threshold;  ///< ln(0.5 / 0.5) = 0

   /// @brief OctoMap's defaults.
   SensorLogOdds() noexcept : SensorLogOdds(SensorModel{}, Unchecked{}) {}
   /// @brief Checks `model` (check_sensor_model) and converts it.
   explicit SensorLogOdds(const SensorModel &model) : SensorLogOdds(checked(model), Unchecked{}) {}

private:
   struct Unchecked {};
   static const SensorModel &checked(const SensorModel &m) {
      check_sensor_model(m);
      return m;
   }
   SensorLogOdds(const SensorModel &m, Unchecked) noexcept
       : hit(log_odds(m.prob_hit)), miss(log_odds(m.prob_miss)), clamp_min(log_odds(m.clamping_min)),
         clamp_max(log_odds(m.clamping_max)), occupancy_threshold(log_odds(m.occupancy_threshold)) {}
};

/// @brief Eq. 8: the log-odds after one more measurement whose inverse sensor model is
/// `measurement_log_odds` (L_occ or L_miss of Eq. 9).
/// @note Clamped mode mirrors OctoMap's updateNode exactly: a voxel already at or beyond the clamp in
/// the direction of the update is left unchanged, otherwise the sum is clamped to
/// [clamp_min, clamp_max]. For voxels inside the clamps this is clamp(L + L(o′)).
inline double predicted_log_odds(double log_odds_value, double measurement_log_odds, const SensorLogOdds &model,
                                 UpdateMode mode = UpdateMode::clamped) noexcept {
   if (mode == UpdateMode::unclamped) return log_odds_value + measurement_log_odds;
   if (measurement_log_odds >= 0.0 ? log_odds_value >= model.clamp_max : log_odds_value <= model.clamp_min)
      return log_odds_value;
   return std::clamp(log_odds_value + measurement_log_odds, model.clamp_min, model.clamp_max);
}

/// @brief Eq. 11 with p(occupied) = p(free) = 0.5: H′ = ½ H(L ⊕ L_occ) + ½ H(L ⊕ L_miss), ⊕ the
/// update of Eq. 8 in `mode`.
inline double expected_entropy(double log_odds_value, const SensorLogOdds &model,
                               UpdateMode mode = UpdateMode::clamped) noexcept {
   return 0.5 * entropy_of_log_odds(predicted_log_odds(log_odds_value, model.hit, model, mode)) +
          0.5 * entropy_of_log_odds(predicted_log_odds(log_odds_value, model.miss, model, mode));
}

/// @brief The entropy terms of one voxel, computed together because a visibility summary needs both
/// ΣH and ΣI.
struct VoxelInformation {
   double entropy;           ///< H(s), Eq. 7
   double expected_entropy;  ///< H′(s), Eq. 11
   double gain;              ///< I(ξ, s) = H − H′, Eq. 12
};

/// @brief Eqs. 7, 11 and 12 for a voxel of log-odds L.
/// @note I does not depend on the view ξ, only on the voxel: a caller scoring many views can compute
/// it once per voxel (VoxelInformationCache). It is negative for known-free voxels (p below about
/// 0.302 with the defaults, SPEC.md gap 7) and for voxels at the upper clamp.
inline VoxelInformation voxel_information(double log_odds_value, const SensorLogOdds &model,
                                          UpdateMode mode = UpdateMode::clamped) noexcept {
   const double h = entropy_of_log_odds(log_odds_value);
   const double h_next = expected_entropy(log_odds_value, model, mode);
   return {h, h_next, h - h_next};
}

/// @brief Eq. 12: I(ξ, s) = H(s) − H′(s) for a voxel of log-odds L.
inline double information_gain(double log_odds_value, const SensorLogOdds &model,
                               UpdateMode mode = UpdateMode::clamped) noexcept {
   return voxel_information(log_odds_value, model, mode).gain;
}

/// @brief Eq. 13: u₂ = (1/D) Σ I over the D visible voxels; 0 when D = 0 (a view that sees nothing
/// of the region gains nothing).
inline double average_information_gain(double information_sum, uint64_t visible_count) noexcept {
   return visible_count == 0 ? 0.0 : information_sum / static_cast<double>(visible_count);
}

/// @brief A voxel's class; the values are the ABI's GAZE_VOXEL_* constants.
enum class VoxelClass : int32_t {
   unknown = GAZE_VOXEL_UNKNOWN,   ///< never observed: no node, p = 0.5
   free = GAZE_VOXEL_FREE,         ///< p below the occupancy threshold
   occupied = GAZE_VOXEL_OCCUPIED  ///< p at or above it
};

/// @brief The class of a stored log-odds value: NaN (no node) is unknown; otherwise occupied when
/// L ≥ the threshold's log-odds, free below it.
/// @note Compared in float, as OctoMap's isNodeOccupied compares its float log-odds with its float
/// threshold, so the dense mirror and the tree classify every voxel alike.
inline VoxelClass classify(double stored_log_odds, const SensorLogOdds &model) noexcept {
   if (std::isnan(stored_log_odds)) return VoxelClass::unknown;
   return static_cast<float>(stored_log_odds) >= static_cast<float>(model.occupancy_threshold) ? VoxelClass::occupied
                                                                                              : VoxelClass::free;
}

/// @brief The log-odds a stored value stands for: an unknown voxel (NaN) counts as L = 0, p = 0.5.
inline double effective_log_odds(double stored_log_odds) noexcept {
   return std::isnan(stored_log_odds) ? 0.0 : stored_log_odds;
}

/// @brief A small exact memo of voxel_information keyed by the stored float, for loops that meet
/// the same few values again and again (clamped maps hold mostly unknown, clamp_min and clamp_max
/// voxels). Direct-mapped, 256 slots; a miss computes and replaces, so results are always exact.
/// @note Not thread-safe: use one per thread.
class VoxelInformationCache {
public:
   /// @brief A cache for `model` and `mode`; both are copied.
   VoxelInformationCache(const SensorLogOdds &model, UpdateMode mode) noexcept : model_(model), mode_(mode) {
      slots_.fill(Slot{kEmpty, {0.0, 0.0, 0.0}});
   }

   /// @brief voxel_information(effective_log_odds(stored)): NaN counts as unknown (L = 0).
   const VoxelInformation &operator()(float stored_log_odds) noexcept {
      const float value = std::isnan(stored_log_odds) ? 0.0f : stored_log_odds;
      uint32_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      Slot &slot = slots_[(bits * 0x9E3779B1u) >> (32 - kSlotBits)];
      if (slot.bits != bits) slot = Slot{bits, voxel_information(value, model_, mode_)};
      return slot.value;
   }

   const SensorLogOdds &model() const noexcept { return model_; }
   UpdateMode mode() const noexcept { return mode_; }

private:
   static constexpr int kSlotBits = 8;
   /// A NaN bit pattern: never a key, since NaN is mapped to 0 before lookup.
   static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
   struct Slot {
      uint32_t bits;
      VoxelInformation value;
   };
   SensorLogOdds model_;
   UpdateMode mode_;
   std::array<Slot, size_t{1} << kSlotBits> slots_;
};

// ---------------------------------------------------------------------------------------------
// Collision probability of a swept volume Λ_c (Eqs. 15–16, SPEC.md gap 8)

/// @brief Which occupancy probability each swept voxel contributes to κ (SPEC.md gap 8).
enum class CollisionModel {
   literal,    ///< every voxel's own p (unknown: 0.5), Eq. 15 as written; saturates near 1
   classified  ///< p_free for free voxels, p_unknown for unknown ones, the voxel's p for occupied ones
};

/// @brief Options of the collision estimate.
/// @note p_free = 1e-6 is provisional until the ablation of gap 8: it makes 10⁵ swept free voxels
/// (a hand at 2.5 mm) cost about 0.1, so that one unknown voxel (0.5) dominates, which is what the
/// classified model is for.
struct CollisionParameters {
   CollisionModel model = CollisionModel::literal;  ///< the one a single number reports
   double p_free = 1e-6;                            ///< p of a known-free voxel, classified model
   double p_unknown = 0.5;                          ///< p of an unknown voxel, classified model
};

/// @brief Default radius around each contact whose voxels leave Λ_c: one phalanx radius, so the
/// object surface a planned finger touches (and slightly penetrates) is not counted as collision.
/// Provisional, an option.
inline constexpr double kDefaultContactRadius = 0.01;

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming `what`.<field> unless p_free and p_unknown lie
/// in [0, 1] and the model is one of the enumerators.
void check_collision_parameters(const CollisionParameters &parameters,
                                const std::string &what = "collision_parameters");

/// @brief "literal" or "classified".
const char *collision_model_name(CollisionModel model) noexcept;

/// @brief One voxel's term of Eq. 16, ln(1 − p), by log1p so that tiny p keep their digits.
inline double log_free_probability(double p) noexcept { return std::log1p(-p); }

/// @brief ln(1 − p) for p of Eq. 10, from log-odds: −ln(1 + e^L), evaluated without overflow
/// (= −L − ln(1 + e^−L) for L > 0); −∞ at L = +∞.
inline double log_free_probability_of_log_odds(double log_odds_value) noexcept {
   if (log_odds_value > 0.0) return -log_odds_value - std::log1p(std::exp(-log_odds_value));
   return -std::log1p(std::exp(log_odds_value));
}

/// @brief Eq. 16: p_collision = 1 − e^κ, by expm1 so that κ near 0 (a nearly certainly free
/// sweep) keeps its digits; 0 at κ = 0, 1 at κ = −∞.
inline double collision_probability(double kappa) noexcept { return -std::expm1(kappa); }

/// @brief The per-voxel terms of both collision models, with the class constants taken once.
struct CollisionTerms {
   double log_free_free;     ///< ln(1 − p_free)
   double log_free_unknown;  ///< ln(1 − p_unknown)

   /// @brief Checks `parameters` and takes the logarithms.
   explicit CollisionTerms(const CollisionParameters &parameters = {});

   /// @brief The literal term of a stored value: ln(1 − p_s), unknown (NaN) as p = 0.5.
   static double literal(double stored_log_odds) noexcept {
      return log_free_probability_of_log_odds(effective_log_odds(stored_log_odds));
   }
   /// @brief The classified term of a voxel of class `voxel_class` and stored log-odds.
   double classified(VoxelClass voxel_class, double stored_log_odds) const noexcept {
      switch (voxel_class) {
      case VoxelClass::unknown: return log_free_unknown;
      case VoxelClass::free: return log_free_free;
      case VoxelClass::occupied: break;
      }
      return log_free_probability_of_log_odds(stored_log_odds);
   }
};

/// @brief κ of both models and the class counts of a swept volume, accumulated voxel by voxel
/// (Eq. 16 in log space: the product of Eq. 15 over 10⁵ voxels would underflow). Mirrors the ABI's
/// gaze_collision_estimate_t; merge() combines partial sums of parallel loops.
struct CollisionAccumulator {
   uint64_t swept_count = 0;
   uint64_t unknown_count = 0, free_count = 0, occupied_count = 0;
   double kappa_literal = 0.0;     ///< Σ ln(1 − p_s) with each voxel's p
   double kappa_classified = 0.0;  ///< the same with the class probabilities

   /// @brief Adds one voxel of Λ_c by its stored log-odds (NaN: unknown).
   void add(double stored_log_odds, const SensorLogOdds &model, const CollisionTerms &terms) noexcept {
      const VoxelClass c = classify(stored_log_odds, model);
      ++swept_count;
      if (c == VoxelClass::unknown) ++unknown_count;
      else if (c == VoxelClass::free) ++free_count;
      else ++occupied_count;
      kappa_literal += CollisionTerms::literal(stored_log_odds);
      kappa_classified += terms.classified(c, stored_log_odds);
   }
   /// @brief Adds another accumulator's voxels (disjoint from this one's).
   void merge(const CollisionAccumulator &other) noexcept {
      swept_count += other.swept_count;
      unknown_count += other.unknown_count;
      free_count += other.free_count;
      occupied_count += other.occupied_count;
      kappa_literal += other.kappa_literal;
      kappa_classified += other.kappa_classified;
   }
   double p_collision_literal() const noexcept { return collision_probability(kappa_literal); }
   double p_collision_classified() const noexcept { return collision_probability(kappa_classified); }
   /// @brief κ of the chosen model.
   double kappa(CollisionModel model) const noexcept {
      return model == CollisionModel::literal ? kappa_literal : kappa_classified;
   }
   /// @brief p_collision of the chosen model.
   double p_collision(CollisionModel model) const noexcept { return collision_probability(kappa(model)); }
   /// @brief The ABI record.
   gaze_collision_estimate_t estimate() const noexcept {
      return {swept_count, unknown_count, free_count, occupied_count, kappa_literal, kappa_classified,
              p_collision_literal(), p_collision_classified()};
   }
};

} // namespace gaze
