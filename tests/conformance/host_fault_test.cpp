// Faults of loaded plugins: the host contains them as errors that name the component, the view and
// the value, and the run can go on (RELIABILITY.md, "Faults a run must survive").
#include "fixture_paths.h"

#include "core/common/carmine.h"
#include "core/common/error.h"
#include "core/plugin/plugin_host.h"
#include "core/plugin/utility_call.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace gaze::test {
namespace {

void drop(void *, gaze_log_severity_t, const char *, const char *) {}

/// Views spaced along x, all looking down the z axis of the world (identity orientation is fine:
/// the host checks only that poses are finite and unit).
struct Query {
   explicit Query(uint32_t count) {
      for (uint32_t i = 0; i < count; ++i) views.push_back({i, 0, {{0.1 * i, 0.0, 0.5}, {0.0, 0.0, 0.0, 1.0}}});
      query.views = views.data();
      query.view_count = count;
      query.intrinsics = carmine_intrinsics();
      query.seed = 7;
      scores.assign(count, 0.0);
   }
   std::vector<gaze_view_t> views;
   gaze_utility_query_t query{};
   std::vector<double> scores;
};

class HostFault : public ::testing::Test {
protected:
   void SetUp() override {
      auto logger = std::make_shared<Logger>();
      logger->set_destination(&drop, nullptr, GAZE_LOG_DEBUG);
      host_ = std::make_unique<PluginHost>(logger);
   }

   std::unique_ptr<ComponentInstance> create(const char *fixture_name, const char *id) {
      host_->load(fixture(fixture_name));
      return host_->create(id, nullptr);
   }

   /// Expects evaluate on `count` views to fail with `status` and every one of `words`.
   static void expect_evaluate_fails(const ComponentInstance &utility, uint32_t count, gaze_status_t status,
                                     std::initializer_list<const char *> words) {
      Query q(count);
      try {
         evaluate_utility(utility, q.query, q.scores.data(), count);
         ADD_FAILURE() << "evaluate succeeded";
      } catch (const Error &e) {
         const std::string what = e.what();
         EXPECT_EQ(e.status(), status) << status_name(e.status()) << ": " << what;
         for (const char *word : words) EXPECT_NE(what.find(word), std::string::npos) << "no \"" << word << "\" in: " << what;
      }
   }

   std::unique_ptr<PluginHost> host_;
};

TEST_F(HostFault, GoodCPluginScoresEveryViewFinitely) {
   auto utility = create("fixture_good", "gaze.fixture.good");
   Query q(34);
   evaluate_utility(*utility, q.query, q.scores.data(), 34);
   for (double s : q.scores) EXPECT_TRUE(std::isfinite(s));
}

TEST_F(HostFault, NanScoreNamesTheComponentTheViewAndTheValue) {
   auto utility = create("fixture_returns_nan", "gaze.fixture.returns-nan");
   expect_evaluate_fails(*utility, 3, GAZE_ERROR_PLUGIN_FAULT, {"gaze.fixture.returns-nan", "view 1", "nan"});
   // The fault is the call's, not the instance's: a set where the fixture keeps the rules still works.
   Query one(1);
   EXPECT_NO_THROW(evaluate_utility(*utility, one.query, one.scores.data(), 1));
}

TEST_F(HostFault, WrongCountNamesBothCounts) {
   auto utility = create("fixture_wrong_count", "gaze.fixture.wrong-count");
   expect_evaluate_fails(*utility, 3, GAZE_ERROR_PLUGIN_FAULT,
                         {"gaze.fixture.wrong-count", "reported 2 scores for 3 views"});
}

TEST_F(HostFault, EscapingExceptionBecomesAPluginFault) {
   auto utility = create("fixture_throws", "gaze.fixture.throws");
   expect_evaluate_fails(*utility, 2, GAZE_ERROR_PLUGIN_FAULT,
                         {"gaze.fixture.throws", "threw a C++ exception", "fixture_throws: evaluate always throws"});
   // And again: the host survived the first one intact.
   expect_evaluate_fails(*utility, 0, GAZE_ERROR_PLUGIN_FAULT, {"threw a C++ exception"});
}

TEST_F(HostFault, NullInterfaceFunctionIsRefusedAtCreation) {
   host_->load(fixture("fixture_null_interface_function"));
   try {
      host_->create("gaze.fixture.null-interface-function", nullptr);
      ADD_FAILURE() << "created a utility without evaluate";
   } catch (const Error &e) {
      EXPECT_EQ(e.status(), GAZE_ERROR_PLUGIN_FAULT);
      EXPECT_NE(std::string(e.what()).find("NULL function evaluate"), std::string::npos) << e.what();
   }
}

TEST_F(HostFault, MalformedConfigIsRefusedBeforeThePluginSeesIt) {
   // fixture_ignores_config would accept anything; the host's schema check stands in front of it.
   host_->load(fixture("fixture_ignores_config"));
   try {
      host_->create("gaze.fixture.ignores-config", R"({"no_such_key": 1})");
      ADD_FAILURE() << "accepted an unknown key";
   } catch (const Error &e) {
      EXPECT_EQ(e.status(), GAZE_ERROR_CONFIG);
      EXPECT_NE(std::string(e.what()).find("no_such_key"), std::string::npos) << e.what();
   }
}

TEST_F(HostFault, RealPluginStaysUsableNextToFaultyOnes) {
   host_->load(random_plugin());
   auto faulty = create("fixture_returns_nan", "gaze.fixture.returns-nan");
   auto random = host_->create("gaze.utility.random", nullptr);
   expect_evaluate_fails(*faulty, 5, GAZE_ERROR_PLUGIN_FAULT, {"nan"});
   Query q(5);
   EXPECT_NO_THROW(evaluate_utility(*random, q.query, q.scores.data(), 5));
}

} // namespace
} // namespace gaze::test
