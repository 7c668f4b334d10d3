#include "core/world/occupancy_math.h"

#include "core/test_support.h"

#include <cmath>
#include <limits>
#include <vector>

namespace gaze {
namespace {

const SensorLogOdds kModel;  // OctoMap's defaults
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// I at probability p, the form the reference values of SPEC.md are stated in.
double gain_at(double p, UpdateMode mode = UpdateMode::clamped) { return information_gain(log_odds(p), kModel, mode); }

/// Root of f in [a, b] by bisection (f(a) < 0 < f(b)).
template <class F> double bisect(F f, double a, double b) {
   for (int i = 0; i < 200; ++i) {
      const double m = 0.5 * (a + b);
      (f(m) < 0 ? a : b) = m;
   }
   return 0.5 * (a + b);
}

// ---- SPEC.md "Reference values for tests", each recomputed from the formulas -----------------

TEST(OccupancyMath, SensorModelLogOddsMatchTheReferenceValues) {
   EXPECT_NEAR(kModel.hit, 0.8473, 5e-5);
   EXPECT_NEAR(kModel.miss, -0.4055, 5e-5);
   EXPECT_NEAR(kModel.clamp_min, -2.0, 5e-5);
   EXPECT_NEAR(kModel.clamp_max, 3.511, 5e-4);
   EXPECT_DOUBLE_EQ(kModel.occupancy_threshold, 0.0);
   // Eq. 10 brings the clamps back to the probabilities they came from.
   EXPECT_NEAR(probability(kModel.clamp_min), 0.1192, 1e-12);
   EXPECT_NEAR(probability(kModel.clamp_max), 0.971, 1e-12);
}

TEST(OccupancyMath, EntropyReferenceValues) {
   EXPECT_DOUBLE_EQ(entropy(0.5), std::log(2.0));
   EXPECT_NEAR(entropy(0.5), 0.6931, 5e-5);
   EXPECT_NEAR(entropy(0.971), 0.1312, 5e-5);
   EXPECT_NEAR(entropy(0.1192), 0.3653, 5e-5);
   EXPECT_NEAR(entropy_of_log_odds(kModel.clamp_max), 0.1312, 5e-5);
   EXPECT_NEAR(entropy_of_log_odds(kModel.clamp_min), 0.3653, 5e-5);
}

TEST(OccupancyMath, InformationGainAtUnknownIsTheReferenceValue) {
   EXPECT_NEAR(gain_at(0.5), 0.0512, 5e-5);
   EXPECT_NEAR(information_gain(0.0, kModel), 0.0512, 5e-5);
   // Far from the clamps the two modes agree.
   EXPECT_DOUBLE_EQ(gain_at(0.5, UpdateMode::clamped), gain_at(0.5, UpdateMode::unclamped));
}

TEST(OccupancyMath, InformationGainCrossesZeroNearP0302) {
   // Gap 7: I < 0 below the crossing (known-free voxels), > 0 above it.
   const double root = bisect([](double p) { return gain_at(p); }, 0.2, 0.5);
   EXPECT_NEAR(root, 0.302, 5e-4);
   EXPECT_LT(gain_at(0.29), 0.0);
   EXPECT_GT(gain_at(0.31), 0.0);
   EXPECT_NEAR(bisect([](double p) { return gain_at(p, UpdateMode::unclamped); }, 0.2, 0.5), 0.302, 5e-4);
}

TEST(OccupancyMath, InformationGainPeaksNearP0639At00625) {
   double best_p = 0, best = -kInf;
   for (int i = 1; i < 100000; ++i) {
      const double p = i * 1e-5;
      const double g = gain_at(p);
      if (g > best) best = g, best_p = p;
   }
   EXPECT_NEAR(best_p, 0.639, 5e-4);
   EXPECT_NEAR(best, 0.0625, 5e-5);
}

TEST(OccupancyMath, ClampedGainAtTheClampsIsNegative) {
   EXPECT_NEAR(gain_at(0.1192), -0.0929, 5e-5);
   EXPECT_NEAR(gain_at(0.971), -0.0229, 5e-5);
   EXPECT_NEAR(information_gain(kModel.clamp_min, kModel), -0.0929, 5e-5);
   EXPECT_NEAR(information_gain(kModel.clamp_max, kModel), -0.0229, 5e-5);
}

TEST(OccupancyMath, UnclampedGainAtTheClamps) {
   EXPECT_NEAR(gain_at(0.1192, UpdateMode::unclamped), -0.0529, 5e-5);
   EXPECT_NEAR(gain_at(0.971, UpdateMode::unclamped), +0.0089, 5e-5);
}

TEST(OccupancyMath, KappaAndCollisionReferenceValues) {
   const CollisionTerms terms;
   CollisionAccumulator one;
   one.add(kNaN, kModel, terms);
   EXPECT_DOUBLE_EQ(one.kappa_literal, std::log(0.5));
   EXPECT_DOUBLE_EQ(one.kappa_classified, std::log(0.5));
   EXPECT_NEAR(one.kappa_literal, -0.693, 5e-4);

   // Fifty free voxels at OctoMap's free clamp: 1 − 0.8808⁵⁰.
   CollisionAccumulator fifty;
   for (int i = 0; i < 50; ++i) fifty.add(static_cast<float>(kModel.clamp_min), kModel, terms);
   EXPECT_NEAR(fifty.p_collision_literal(), 0.99825, 5e-6);
   EXPECT_NEAR(fifty.p_collision_literal(), 1.0 - std::pow(0.8808, 50), 1e-6);
   EXPECT_EQ(fifty.free_count, 50u);

   // Ten unknown voxels: 1 − 0.5¹⁰, in both models (p_unknown = 0.5).
   CollisionAccumulator ten;
   for (int i = 0; i < 10; ++i) ten.add(kNaN, kModel, terms);
   EXPECT_NEAR(ten.p_collision_literal(), 0.99902, 5e-6);
   EXPECT_DOUBLE_EQ(ten.p_collision_literal(), 1.0 - std::pow(0.5, 10));
   EXPECT_DOUBLE_EQ(ten.p_collision_classified(), 1.0 - std::pow(0.5, 10));
   EXPECT_EQ(ten.unknown_count, 10u);
}

// ---- The formulas themselves -----------------------------------------------------------------

TEST(OccupancyMath, LogOddsAndProbabilityAreInverse) {
   for (double p : {1e-12, 1e-6, 0.1192, 0.3, 0.5, 0.7, 0.971, 1 - 1e-9}) {
      EXPECT_NEAR(probability(log_odds(p)), p, 1e-15 + 1e-9 * p) << p;
      // Eq. 10 as written.
      EXPECT_NEAR(probability(log_odds(p)), 1.0 - 1.0 / (1.0 + std::exp(log_odds(p))), 1e-15) << p;
   }
   EXPECT_EQ(log_odds(0.0), -kInf);
   EXPECT_EQ(log_odds(1.0), kInf);
   EXPECT_TRUE(std::isnan(log_odds(1.5)));
   EXPECT_EQ(probability(kInf), 1.0);
   EXPECT_EQ(probability(-kInf), 0.0);
   EXPECT_DOUBLE_EQ(probability(-50.0), std::exp(-50.0) / (1 + std::exp(-50.0)));  // no cancellation
}

TEST(OccupancyMath, EntropyIsExactAtTheEndsAndSymmetric) {
   EXPECT_EQ(entropy(0.0), 0.0);
   EXPECT_EQ(entropy(1.0), 0.0);
   EXPECT_EQ(entropy_of_log_odds(kInf), 0.0);
   EXPECT_EQ(entropy_of_log_odds(-kInf), 0.0);
   EXPECT_DOUBLE_EQ(entropy_of_log_odds(0.0), std::log(2.0));
   EXPECT_TRUE(std::isnan(entropy(-0.1)));
   for (double L = -30; L <= 30; L += 0.37) {
      const double p = probability(L);
      const double literal = -p * std::log(p) - (1 - p) * std::log(1 - p);
      EXPECT_NEAR(entropy_of_log_odds(L), literal, 1e-12) << L;
      EXPECT_NEAR(entropy(p), literal, 1e-12) << L;
      EXPECT_DOUBLE_EQ(entropy_of_log_odds(L), entropy_of_log_odds(-L)) << L;
   }
   EXPECT_GT(entropy_of_log_odds(700.0), 0.0);  // tiny but not lost to overflow
}

TEST(OccupancyMath, PredictedUpdateMirrorsOctoMapClamping) {
   // Inside the clamps: clamp(L + L(o')).
   EXPECT_DOUBLE_EQ(predicted_log_odds(0.0, kModel.hit, kModel), kModel.hit);
   EXPECT_DOUBLE_EQ(predicted_log_odds(3.0, kModel.hit, kModel), kModel.clamp_max);
   EXPECT_DOUBLE_EQ(predicted_log_odds(-1.8, kModel.miss, kModel), kModel.clamp_min);
   // At a clamp, an update towards it changes nothing; one away from it applies.
   EXPECT_DOUBLE_EQ(predicted_log_odds(kModel.clamp_max, kModel.hit, kModel), kModel.clamp_max);
   EXPECT_DOUBLE_EQ(predicted_log_odds(kModel.clamp_max, kModel.miss, kModel), kModel.clamp_max + kModel.miss);
   // Beyond a clamp (a map built with other clamps): left alone towards it, clamped away from it.
   EXPECT_DOUBLE_EQ(predicted_log_odds(5.0, kModel.hit, kModel), 5.0);
   EXPECT_DOUBLE_EQ(predicted_log_odds(5.0, kModel.miss, kModel), kModel.clamp_max);
   // Unclamped: the literal sum.
   EXPECT_DOUBLE_EQ(predicted_log_odds(3.4, kModel.hit, kModel, UpdateMode::unclamped), 3.4 + kModel.hit);
}

TEST(OccupancyMath, ExpectedEntropyIsTheMeanOfTheTwoOutcomes) {
   for (double p : {0.05, 0.1192, 0.3, 0.5, 0.64, 0.9, 0.971}) {
      for (UpdateMode mode : {UpdateMode::clamped, UpdateMode::unclamped}) {
         const double L = log_odds(p);
         const double occ = probability(predicted_log_odds(L, kModel.hit, kModel, mode));
         const double free = probability(predicted_log_odds(L, kModel.miss, kModel, mode));
         const double h_next = 0.5 * entropy(occ) + 0.5 * entropy(free);  // Eq. 11
         const VoxelInformation v = voxel_information(L, kModel, mode);
         EXPECT_NEAR(v.expected_entropy, h_next, 1e-14) << p;
         EXPECT_NEAR(v.entropy, entropy(p), 1e-14) << p;
         EXPECT_DOUBLE_EQ(v.gain, v.entropy - v.expected_entropy) << p;  // Eq. 12
      }
   }
}

TEST(OccupancyMath, AverageInformationGainIsZeroWithoutVisibleVoxels) {
   EXPECT_EQ(average_information_gain(0.0, 0), 0.0);
   EXPECT_EQ(average_information_gain(-3.0, 0), 0.0);
   EXPECT_DOUBLE_EQ(average_information_gain(1.5, 3), 0.5);  // Eq. 13
}

TEST(OccupancyMath, ClassifiesByThresholdInFloatLikeOctoMap) {
   EXPECT_EQ(classify(kNaN, kModel), VoxelClass::unknown);
   EXPECT_EQ(classify(0.0, kModel), VoxelClass::occupied);  // p = threshold is occupied (isNodeOccupied: ≥)
   EXPECT_EQ(classify(-1e-3, kModel), VoxelClass::free);
   EXPECT_EQ(classify(kModel.clamp_max, kModel), VoxelClass::occupied);
   EXPECT_EQ(classify(kModel.clamp_min, kModel), VoxelClass::free);
   EXPECT_EQ(static_cast<int>(VoxelClass::free), GAZE_VOXEL_FREE);
   SensorModel m;
   m.occupancy_threshold = 0.6;
   const SensorLogOdds high(m);
   const float threshold = static_cast<float>(std::log(0.6 / 0.4));  // OctoMap's stored float
   EXPECT_EQ(classify(threshold, high), VoxelClass::occupied);
   EXPECT_EQ(classify(std::nextafter(threshold, 0.0f), high), VoxelClass::free);
   // A double just below the threshold that the map would store as the threshold's float is occupied.
   EXPECT_EQ(classify(static_cast<double>(threshold) - 1e-12, high), VoxelClass::occupied);
   EXPECT_EQ(effective_log_odds(kNaN), 0.0);
   EXPECT_EQ(effective_log_odds(-1.25), -1.25);
}

TEST(OccupancyMath, CacheGivesExactlyTheDirectValues) {
   VoxelInformationCache cache(kModel, UpdateMode::clamped);
   std::vector<float> values = {std::numeric_limits<float>::quiet_NaN(), 0.0f, -0.0f,
                                static_cast<float>(kModel.clamp_min), static_cast<float>(kModel.clamp_max)};
   for (int i = 0; i < 2000; ++i) values.push_back(static_cast<float>(-4.0 + 0.004 * i));
   for (int round = 0; round < 3; ++round)
      for (float v : values) {
         const VoxelInformation direct = voxel_information(effective_log_odds(v), kModel, UpdateMode::clamped);
         const VoxelInformation &cached = cache(v);
         EXPECT_EQ(cached.gain, direct.gain);
         EXPECT_EQ(cached.entropy, direct.entropy);
         EXPECT_EQ(cached.expected_entropy, direct.expected_entropy);
      }
   VoxelInformationCache unclamped(kModel, UpdateMode::unclamped);
   EXPECT_EQ(unclamped(static_cast<float>(kModel.clamp_max)).gain,
             information_gain(static_cast<float>(kModel.clamp_max), kModel, UpdateMode::unclamped));
}

TEST(OccupancyMath, CollisionTermsOfBothModels) {
   CollisionParameters parameters;
   parameters.p_free = 1e-6;
   parameters.p_unknown = 0.5;
   const CollisionTerms terms(parameters);
   EXPECT_DOUBLE_EQ(terms.log_free_free, std::log1p(-1e-6));
   // The literal term of a voxel is ln(1 − p) of its own p, digits kept for tiny p.
   for (double L : {-40.0, -2.0, -0.3, 0.0, 0.8, 3.511})
      EXPECT_NEAR(CollisionTerms::literal(L), std::log1p(-probability(L)), 1e-12) << L;
   for (double L : {-40.0, -2.0, 0.0, 3.511, 20.0, 300.0})  // ln(1 − σ(L)) = −ln(1 + e^L), exactly
      EXPECT_NEAR(CollisionTerms::literal(L), -std::log1p(std::exp(L)), 1e-15 * (1 + std::fabs(L))) << L;
   EXPECT_NEAR(CollisionTerms::literal(-40.0), -std::exp(-40.0), 1e-30);
   // Where 1 − p rounds to 0 in double, the log-odds form still gives ln(1 − p) = −L − ln(1 + e^−L).
   EXPECT_DOUBLE_EQ(CollisionTerms::literal(40.0), -40.0 - std::exp(-40.0));
   EXPECT_EQ(CollisionTerms::literal(kInf), -kInf);
   EXPECT_DOUBLE_EQ(CollisionTerms::literal(kNaN), std::log(0.5));

   // A mixed sweep: 1000 free at the clamp, 2 unknown, 1 occupied at the clamp.
   CollisionAccumulator sweep, part_a, part_b;
   auto add = [&](CollisionAccumulator &acc, double L) { acc.add(L, kModel, terms); };
   for (int i = 0; i < 1000; ++i) add(i % 2 ? part_a : part_b, static_cast<float>(kModel.clamp_min));
   add(part_a, kNaN);
   add(part_b, kNaN);
   add(part_b, static_cast<float>(kModel.clamp_max));
   sweep.merge(part_a);
   sweep.merge(part_b);
   EXPECT_EQ(sweep.swept_count, 1003u);
   EXPECT_EQ(sweep.free_count, 1000u);
   EXPECT_EQ(sweep.unknown_count, 2u);
   EXPECT_EQ(sweep.occupied_count, 1u);
   const double p_occ = probability(static_cast<float>(kModel.clamp_max));
   const double p_min = probability(static_cast<float>(kModel.clamp_min));
   const double literal = 1000 * std::log1p(-p_min) + 2 * std::log(0.5) + std::log1p(-p_occ);
   const double classified = 1000 * std::log1p(-1e-6) + 2 * std::log(0.5) + std::log1p(-p_occ);
   EXPECT_NEAR(sweep.kappa_literal, literal, 1e-9);
   EXPECT_NEAR(sweep.kappa_classified, classified, 1e-12);
   EXPECT_NEAR(sweep.p_collision_classified(), 1 - std::exp(classified), 1e-12);
   EXPECT_EQ(sweep.p_collision(CollisionModel::literal), sweep.p_collision_literal());
   EXPECT_EQ(sweep.kappa(CollisionModel::classified), sweep.kappa_classified);
   const gaze_collision_estimate_t e = sweep.estimate();
   EXPECT_EQ(e.swept_count, 1003u);
   EXPECT_EQ(e.kappa_classified, sweep.kappa_classified);
   EXPECT_EQ(e.p_collision_literal, sweep.p_collision_literal());
}

TEST(OccupancyMath, CollisionProbabilityKeepsDigitsNearZero) {
   EXPECT_EQ(collision_probability(0.0), 0.0);
   EXPECT_EQ(collision_probability(-kInf), 1.0);
   EXPECT_NEAR(collision_probability(-1e-12), 1e-12, 1e-24);  // 1 − exp(κ) would give ~1.00009e-12
   EXPECT_DOUBLE_EQ(collision_probability(std::log(0.5)), 0.5);
   CollisionAccumulator empty;
   EXPECT_EQ(empty.p_collision_literal(), 0.0);
}

// ---- Validation ----------------------------------------------------------------------------

TEST(OccupancyMath, SensorModelDefaultsAreOctoMaps) {
   const SensorModel m;
   EXPECT_EQ(m.prob_hit, 0.7);
   EXPECT_EQ(m.prob_miss, 0.4);
   EXPECT_EQ(m.clamping_min, 0.1192);
   EXPECT_EQ(m.clamping_max, 0.971);
   EXPECT_EQ(m.occupancy_threshold, 0.5);
   EXPECT_NO_THROW(check_sensor_model(m));
}

TEST(OccupancyMath, SensorModelRefusesBadFieldsNamingThem) {
   auto refused = [](void (*edit)(SensorModel &), std::initializer_list<const char *> fragments) {
      SensorModel m;
      edit(m);
      return test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, fragments, [&] { SensorLogOdds converted(m); });
   };
   EXPECT_TRUE(refused([](SensorModel &m) { m.prob_hit = 1.0; }, {"sensor_model.prob_hit", "between 0 and 1"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.prob_hit = 0.5; }, {"sensor_model.prob_hit", "exceed 0.5"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.prob_miss = 0.0; }, {"sensor_model.prob_miss", "between 0 and 1"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.prob_miss = 0.6; }, {"sensor_model.prob_miss", "below 0.5"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.clamping_min = kNaN; }, {"sensor_model.clamping_min"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.clamping_max = 1.2; }, {"sensor_model.clamping_max"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.occupancy_threshold = -0.5; }, {"sensor_model.occupancy_threshold"}));
   EXPECT_TRUE(refused([](SensorModel &m) { m.clamping_min = 0.98; },
                       {"sensor_model.clamping_min", "must be less than", "sensor_model.clamping_max"}));
   SensorModel m;
   m.prob_hit = 2;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"world.sensor.prob_hit"},
                                  [&] { check_sensor_model(m, "world.sensor"); }));
}

TEST(OccupancyMath, CollisionParametersRefuseBadFieldsNamingThem) {
   CollisionParameters p;
   EXPECT_NO_THROW(check_collision_parameters(p));
   EXPECT_STREQ(collision_model_name(p.model), "literal");
   EXPECT_STREQ(collision_model_name(CollisionModel::classified), "classified");
   p.p_free = -1e-3;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"collision_parameters.p_free", "[0, 1]"},
                                  [&] { CollisionTerms terms(p); }));
   p = {};
   p.p_unknown = kNaN;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"collision_parameters.p_unknown"},
                                  [&] { CollisionTerms terms(p); }));
   p = {};
   p.model = static_cast<CollisionModel>(7);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"collision_parameters.model", "literal or classified"},
                                  [&] { check_collision_parameters(p); }));
   // p = 1 is legal: that voxel makes the collision certain.
   p = {};
   p.p_unknown = 1.0;
   const CollisionTerms certain(p);
   CollisionAccumulator acc;
   acc.add(kNaN, kModel, certain);
   EXPECT_EQ(acc.p_collision_classified(), 1.0);
}

} // namespace
} // namespace gaze
