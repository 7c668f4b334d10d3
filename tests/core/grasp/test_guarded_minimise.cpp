// The guarded NLopt minimiser (core/grasp/guarded_minimise.h): a known minimum, NaN and exceptions
// reported instead of success, the evaluation budget, wall-time limit, seeds, and argument checks.
#include "core/grasp/guarded_minimise.h"

#include "tests/core/test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace {

using gaze::minimise;
using gaze::MinimiseOptions;
using gaze::MinimiseStatus;
using gaze::test::throws_error;

const std::vector<double> kCentre = {0.3, -0.7, 1.2};

double bowl(const std::vector<double> &x) {
   double f = 0;
   for (size_t i = 0; i < x.size(); ++i) f += (i + 1.0) * (x[i] - kCentre[i]) * (x[i] - kCentre[i]);
   return f + 2.5;
}

/// Many local minima, global minimum 0 at the origin (Rastrigin).
double rastrigin(const std::vector<double> &x) {
   double f = 10.0 * x.size();
   for (double v : x) f += v * v - 10 * std::cos(2 * M_PI * v);
   return f;
}

const std::vector<double> kLower(3, -2.0), kUpper(3, 2.0), kStart = {1.5, 1.5, -1.5};

TEST(GuardedMinimise, FindsTheMinimumOfAQuadratic) {
   for (const char *algorithm : {"LN_BOBYQA", "LN_NELDERMEAD", "LN_SBPLX", "LN_COBYLA"}) {
      MinimiseOptions o;
      o.algorithm = algorithm;
      o.ftol_rel = 1e-12;
      o.maxeval = 5000;
      const auto r = minimise(bowl, kStart, kLower, kUpper, o);
      ASSERT_TRUE(r.usable()) << algorithm << ": " << r.reason;
      EXPECT_TRUE(r.status == MinimiseStatus::converged || r.status == MinimiseStatus::roundoff_limited)
          << algorithm << ": " << r.reason;
      for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(r.x[i], kCentre[i], 1e-4) << algorithm << " x[" << i << "]";
      EXPECT_NEAR(r.f, 2.5, 1e-8) << algorithm;
      EXPECT_DOUBLE_EQ(bowl(r.x), r.f);
      EXPECT_EQ(r.non_finite_evaluations, 0);
   }
}

TEST(GuardedMinimise, NanAfterSomeEvaluationsIsReportedNotSuccess) {
   // RELIABILITY.md: Nelder–Mead and Subplex return a success code with f = NaN.
   for (const char *algorithm : {"LN_NELDERMEAD", "LN_SBPLX", "LN_BOBYQA", "GN_CRS2_LM"}) {
      int calls = 0;
      double best = std::numeric_limits<double>::infinity();
      const int k = 12;
      MinimiseOptions o;
      o.algorithm = algorithm;
      const auto r = minimise(
          [&](const std::vector<double> &x) {
             if (++calls > k) return std::numeric_limits<double>::quiet_NaN();
             const double f = bowl(x);
             best = std::min(best, f);
             return f;
          },
          kStart, kLower, kUpper, o);
      EXPECT_EQ(r.status, MinimiseStatus::non_finite_objective) << algorithm << ": " << r.reason;
      EXPECT_FALSE(r.usable());
      EXPECT_EQ(r.evaluations, k + 1) << algorithm;
      EXPECT_EQ(calls, k + 1) << algorithm << ": the objective was called again after the NaN";
      EXPECT_EQ(r.non_finite_evaluations, 1);
      EXPECT_EQ(r.f, best) << algorithm << ": f is the best finite value seen";
      EXPECT_EQ(bowl(r.x), r.f);
      EXPECT_NE(r.reason.find("nan"), std::string::npos) << r.reason;
      EXPECT_NE(r.reason.find("evaluation 13"), std::string::npos) << r.reason;
   }
}

TEST(GuardedMinimise, InfinityIsNonFiniteToo) {
   const auto r = minimise([](const std::vector<double> &) { return -std::numeric_limits<double>::infinity(); }, kStart,
                           kLower, kUpper);
   EXPECT_EQ(r.status, MinimiseStatus::non_finite_objective);
   EXPECT_EQ(r.evaluations, 1);
   EXPECT_TRUE(std::isnan(r.f));  // no finite evaluation
   EXPECT_EQ(r.x, kStart);
}

TEST(GuardedMinimise, OnlyPenalisedValuesGiveNoResult) {
   MinimiseOptions o;
   o.non_finite = gaze::NonFinitePolicy::penalise;
   o.maxeval = 50;
   const auto r = minimise([](const std::vector<double> &) { return std::numeric_limits<double>::quiet_NaN(); }, kStart,
                           kLower, kUpper, o);
   EXPECT_EQ(r.status, MinimiseStatus::non_finite_objective) << r.reason;
   EXPECT_FALSE(r.usable());
   EXPECT_EQ(r.non_finite_evaluations, r.evaluations);
   EXPECT_NE(r.reason.find("no evaluation was finite"), std::string::npos) << r.reason;
}

TEST(GuardedMinimise, PenalisedNonFiniteValuesAreCountedAndAvoided) {
   // NaN wherever x[0] > 1: the minimiser must find the bowl's minimum (x[0] = 0.3) from x[0] = 1.5.
   MinimiseOptions o;
   o.algorithm = "LN_NELDERMEAD";
   o.non_finite = gaze::NonFinitePolicy::penalise;
   o.ftol_rel = 1e-14;
   o.maxeval = 5000;
   std::vector<double> start = {0.9, 1.5, -1.5};
   const auto r = minimise(
       [](const std::vector<double> &x) { return x[0] > 1 ? std::numeric_limits<double>::quiet_NaN() : bowl(x); }, start,
       kLower, kUpper, o);
   ASSERT_TRUE(r.usable()) << r.reason;
   EXPECT_GT(r.non_finite_evaluations, 0);
   EXPECT_NE(r.reason.find("penalised"), std::string::npos) << r.reason;
   EXPECT_NEAR(r.x[0], kCentre[0], 1e-4);
   EXPECT_NEAR(r.f, 2.5, 1e-8);
}

TEST(GuardedMinimise, AnExceptionOfTheObjectiveIsCaughtAndReported) {
   int calls = 0;
   const auto r = minimise(
       [&](const std::vector<double> &x) {
          if (++calls == 7) throw std::runtime_error("mesh query failed at call 7");
          return bowl(x);
       },
       kStart, kLower, kUpper);
   EXPECT_EQ(r.status, MinimiseStatus::objective_threw);
   EXPECT_FALSE(r.usable());
   EXPECT_EQ(r.evaluations, 7);
   EXPECT_EQ(calls, 7);
   EXPECT_NE(r.reason.find("mesh query failed at call 7"), std::string::npos) << r.reason;
   EXPECT_TRUE(std::isfinite(r.f));

   const auto odd = minimise([](const std::vector<double> &) -> double { throw 42; }, kStart, kLower, kUpper);
   EXPECT_EQ(odd.status, MinimiseStatus::objective_threw);
   EXPECT_NE(odd.reason.find("not derived from std::exception"), std::string::npos) << odd.reason;
}

TEST(GuardedMinimise, MaxevalIsNeverExceeded) {
   struct Case {
      const char *algorithm, *local;
      int maxeval;
   };
   for (const Case c : {Case{"LN_NELDERMEAD", "", 25}, Case{"LN_BOBYQA", "", 9}, Case{"GN_CRS2_LM", "", 60},
                        Case{"GN_ISRES", "", 77}, Case{"GN_DIRECT_L", "", 50}, Case{"G_MLSL_LDS", "LN_BOBYQA", 120}}) {
      int calls = 0;
      MinimiseOptions o;
      o.algorithm = c.algorithm;
      o.local_algorithm = c.local;
      o.maxeval = c.maxeval;
      o.ftol_rel = 0;
      const auto r = minimise(
          [&](const std::vector<double> &x) {
             ++calls;
             return rastrigin(x);
          },
          kStart, kLower, kUpper, o);
      EXPECT_EQ(r.status, MinimiseStatus::max_evaluations) << c.algorithm << ": " << r.reason;
      EXPECT_TRUE(r.usable()) << c.algorithm;
      EXPECT_LE(calls, c.maxeval) << c.algorithm;
      EXPECT_EQ(r.evaluations, calls);
      EXPECT_GE(calls, c.maxeval - 1) << c.algorithm;
   }
}

TEST(GuardedMinimise, MaxtimeStopsASlowObjective) {
   MinimiseOptions o;
   o.algorithm = "GN_CRS2_LM";
   o.maxtime = 0.05;
   o.maxeval = 1000000;
   o.ftol_rel = 0;
   const auto start = std::chrono::steady_clock::now();
   const auto r = minimise(
       [](const std::vector<double> &x) {
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
          return rastrigin(x);
       },
       kStart, kLower, kUpper, o);
   const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
   EXPECT_EQ(r.status, MinimiseStatus::max_time) << r.reason;
   EXPECT_TRUE(r.usable());
   EXPECT_LT(elapsed, 1.0);
   EXPECT_LT(r.evaluations, 100);
}

TEST(GuardedMinimise, TheSameSeedGivesTheSameResultInAnyThread) {
   MinimiseOptions o;
   o.algorithm = "GN_CRS2_LM";
   o.maxeval = 400;
   o.ftol_rel = 0;
   o.seed = 42;
   const auto first = minimise(rastrigin, kStart, kLower, kUpper, o);
   const auto again = minimise(rastrigin, kStart, kLower, kUpper, o);
   EXPECT_EQ(first.x, again.x);
   EXPECT_EQ(first.f, again.f);
   EXPECT_EQ(first.evaluations, again.evaluations);

   // Concurrent runs with seed 42 and 43: each thread's generator is its own.
   gaze::MinimiseResult in_thread[4];
   std::vector<std::thread> threads;
   for (int t = 0; t < 4; ++t)
      threads.emplace_back([&, t] {
         MinimiseOptions mine = o;
         mine.seed = 42 + t % 2;
         in_thread[t] = minimise(rastrigin, kStart, kLower, kUpper, mine);
      });
   for (auto &t : threads) t.join();
   EXPECT_EQ(in_thread[0].x, first.x);
   EXPECT_EQ(in_thread[2].x, first.x);
   EXPECT_EQ(in_thread[1].x, in_thread[3].x);
   EXPECT_NE(in_thread[1].x, first.x) << "seed 43 took the same path as seed 42";
}

TEST(GuardedMinimise, BadArgumentsAreRefusedNamingThem) {
   const double nan = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"sizes differ", "lower 2"},
                            [&] { minimise(bowl, kStart, {0, 0}, kUpper); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"x0 is empty"}, [&] { minimise(bowl, {}, {}, {}); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"x0[1]", "not finite"},
                            [&] { minimise(bowl, {0, nan, 0}, kLower, kUpper); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"upper[2]", "not finite"},
                            [&] { minimise(bowl, kStart, kLower, {2, 2, std::numeric_limits<double>::infinity()}); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"lower[0]", "exceeds upper[0]"},
                            [&] { minimise(bowl, {1, 0, 0}, {3, -2, -2}, kUpper); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"x0[2] = 2.5", "outside"},
                            [&] { minimise(bowl, {0, 0, 2.5}, kLower, kUpper); }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"objective is empty"},
                            [&] { minimise(gaze::Objective{}, kStart, kLower, kUpper); }));
   const auto with = [](auto change) {
      MinimiseOptions o;
      change(o);
      return o;
   };
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"algorithm", "unknown", "LN_BOBYQUA"}, [&] {
      minimise(bowl, kStart, kLower, kUpper, with([](MinimiseOptions &o) { o.algorithm = "LN_BOBYQUA"; }));
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"algorithm", "needs gradients"}, [&] {
      minimise(bowl, kStart, kLower, kUpper, with([](MinimiseOptions &o) { o.algorithm = "LD_LBFGS"; }));
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"local_algorithm"}, [&] {
      minimise(bowl, kStart, kLower, kUpper, with([](MinimiseOptions &o) {
                  o.algorithm = "G_MLSL_LDS";
                  o.local_algorithm = "LD_MMA";
               }));
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"maxeval"}, [&] {
      minimise(bowl, kStart, kLower, kUpper, with([](MinimiseOptions &o) { o.maxeval = 0; }));
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"maxtime"}, [&] {
      minimise(bowl, kStart, kLower, kUpper, with([](MinimiseOptions &o) { o.maxtime = 0; }));
   }));
   EXPECT_TRUE(throws_error(GAZE_ERROR_CONFIG, {"penalty"}, [&] {
      minimise(bowl, kStart, kLower, kUpper, with([&](MinimiseOptions &o) { o.penalty = nan; }));
   }));
}

TEST(GuardedMinimise, StatusNamesAreTheEnumerators) {
   EXPECT_STREQ(gaze::minimise_status_name(MinimiseStatus::non_finite_objective), "non_finite_objective");
   EXPECT_STREQ(gaze::minimise_status_name(MinimiseStatus::converged), "converged");
}

} // namespace
