#include "core/plugin/utility_call.h"

#include "core/common/carmine.h"
#include "core/plugin/plugin_host.h"
#include "core/test_support.h"

#include <cmath>
#include <limits>
#include <thread>

namespace gaze {
namespace {

class UtilityCall : public ::testing::Test {
protected:
   void SetUp() override {
      host_.load(GAZE_TEST_RANDOM_PLUGIN);
      utility_ = host_.create("gaze.utility.random", R"({"seed": 11})");
      views_ = test::circle_views(34);
      query_.views = views_.data();
      query_.view_count = static_cast<uint32_t>(views_.size());
      query_.intrinsics = carmine_intrinsics();
      query_.seed = 5;
   }
   std::vector<double> evaluate() {
      std::vector<double> scores(query_.view_count);
      evaluate_utility(*utility_, query_, scores.data(), static_cast<uint32_t>(scores.size()));
      return scores;
   }

   PluginHost host_;
   std::unique_ptr<ComponentInstance> utility_;
   std::vector<gaze_view_t> views_;
   gaze_utility_query_t query_{};
};

TEST_F(UtilityCall, RandomScoresAreUniformInTheUnitIntervalAndSeeded) {
   const std::vector<double> a = evaluate();
   for (double s : a) {
      EXPECT_GE(s, 0.0);
      EXPECT_LT(s, 1.0);
   }
   EXPECT_EQ(evaluate(), a);
   query_.seed = 6;
   EXPECT_NE(evaluate(), a);
}

TEST_F(UtilityCall, RandomScoresPassAChiSquareTestOfUniformity) {
   std::vector<gaze_view_t> many = test::circle_views(10000);
   query_.views = many.data();
   query_.view_count = 10000;
   const std::vector<double> scores = evaluate();
   int bins[10] = {};
   for (double s : scores) ++bins[static_cast<int>(s * 10)];
   double chi2 = 0;
   for (int b : bins) chi2 += (b - 1000.0) * (b - 1000.0) / 1000.0;
   EXPECT_LT(chi2, 27.9);  // p = 0.001 for 9 degrees of freedom; the seed is fixed, so this never flakes
}

TEST_F(UtilityCall, ConfigSeedChangesTheStream) {
   const std::vector<double> a = evaluate();
   utility_ = host_.create("gaze.utility.random", R"({"seed": 12})");
   EXPECT_NE(evaluate(), a);
}

TEST_F(UtilityCall, RefusesArgumentsNamingTheField) {
   views_[4].pose.orientation.w = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"views[4].pose", "not finite"}, [&] { evaluate(); }));
   views_ = test::circle_views(34);
   query_.views = views_.data();
   views_[7].index = 8;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"views[7].index is 8"}, [&] { evaluate(); }));
   views_[7].index = 7;
   const uint32_t visited[] = {3, 40};
   query_.visited = visited;
   query_.visited_count = 2;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"visited[1] = 40", "34 views"}, [&] { evaluate(); }));
   const uint32_t twice[] = {3, 3};
   query_.visited = twice;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"view 3 twice"}, [&] { evaluate(); }));
   query_.visited = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"visited is NULL"}, [&] { evaluate(); }));
   query_.visited_count = 0;
   query_.views = nullptr;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"views is NULL"}, [&] { evaluate(); }));
}

TEST_F(UtilityCall, RefusesTooSmallScoreBuffers) {
   std::vector<double> scores(10);
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"room for 10", "34 views"}, [&] {
      evaluate_utility(*utility_, query_, scores.data(), 10);
   }));
}

TEST_F(UtilityCall, AcceptsAnEmptyViewSet) {
   query_.view_count = 0;
   EXPECT_TRUE(evaluate().empty());
}

TEST_F(UtilityCall, ConcurrentCallsOfAReentrantUtilityAgreeWithSerialOnes) {
   const std::vector<double> expected = evaluate();
   std::vector<std::vector<double>> results(4);
   std::vector<std::thread> threads;
   for (auto &result : results)
      threads.emplace_back([&] {
         for (int i = 0; i < 50; ++i) {
            std::vector<double> scores(query_.view_count);
            evaluate_utility(*utility_, query_, scores.data(), query_.view_count);
            result = scores;
         }
      });
   for (auto &t : threads) t.join();
   for (const auto &result : results) EXPECT_EQ(result, expected);
}

} // namespace
} // namespace gaze
