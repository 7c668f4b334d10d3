// The SDK's trampolines, seen from the host: every exception a component throws reaches the host
// as a status with its message, never as an exception.
#include "core/common/carmine.h"
#include "core/plugin/plugin_host.h"
#include "core/plugin/utility_call.h"
#include "core/test_support.h"

#include <gaze/ext/camera.h>

namespace gaze {
namespace {

class SdkBoundary : public ::testing::Test {
protected:
   void SetUp() override {
      logger_->set_destination(&SdkBoundary::collect, &log_, GAZE_LOG_DEBUG);
      host_.load(GAZE_TEST_SDK_PLUGIN);
      views_ = test::circle_views(5);
      query_.views = views_.data();
      query_.view_count = 5;
      query_.intrinsics = carmine_intrinsics();
   }
   std::vector<double> evaluate(const char *config) {
      auto utility = host_.create("gaze.test.sdk-utility", config);
      std::vector<double> scores(query_.view_count);
      evaluate_utility(*utility, query_, scores.data(), query_.view_count);
      return scores;
   }
   static void collect(void *user, gaze_log_severity_t, const char *source, const char *message) {
      *static_cast<std::string *>(user) += std::string(source) + ": " + message + "\n";
   }

   std::string log_;
   std::shared_ptr<Logger> logger_ = std::make_shared<Logger>();
   PluginHost host_{logger_};
   std::vector<gaze_view_t> views_;
   gaze_utility_query_t query_{};
};

TEST_F(SdkBoundary, ABehavingComponentScoresAndLogsThroughTheHost) {
   EXPECT_EQ(evaluate(R"({"scale": 2})"), (std::vector<double>{0, 2, 4, 6, 8}));
   EXPECT_NE(log_.find("gaze.test.sdk-utility: initialised in mode ok"), std::string::npos) << log_;
}

TEST_F(SdkBoundary, AConstructorErrorKeepsItsStatusAndMessage) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"gaze.test.sdk-utility", "constructor refuses"},
                                  [&] { host_.create("gaze.test.sdk-utility", R"({"fail_create": true})"); }));
}

TEST_F(SdkBoundary, AnInitExceptionBecomesAFailedStatus) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"init failed", "fail_init was set"},
                                  [&] { host_.create("gaze.test.sdk-utility", R"({"fail_init": true})"); }));
}

TEST_F(SdkBoundary, EvaluateExceptionsBecomeStatuses) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"evaluate failed", "std::runtime_error on purpose"},
                                  [&] { evaluate(R"({"mode": "throw-runtime"})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_NOT_AVAILABLE, {"needs a world"}, [&] { evaluate(R"({"mode": "throw-gaze-error"})"); }));
}

TEST_F(SdkBoundary, TheHostCatchesANanScoreNamingComponentViewAndValue) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_PLUGIN_FAULT, {"gaze.test.sdk-utility", "score nan for view 2"},
                                  [&] { evaluate(R"({"mode": "nan"})"); }));
}

TEST_F(SdkBoundary, CameraTrampolinesDeliverFramesToTheSink) {
   auto camera = host_.create("gaze.test.sdk-camera", nullptr);
   const auto *table = static_cast<const gaze_camera_t *>(camera->kind_interface());
   gaze_intrinsics_t k{};
   ASSERT_EQ(table->get_intrinsics(&camera->component(), &k, nullptr), GAZE_OK);
   EXPECT_EQ(k.width, 4u);
   struct Received {
      uint32_t width = 0;
      float first = 0;
   } received;
   gaze_frame_sink_t sink{&received,
                          [](const gaze_frame_sink_t *s, const gaze_depth_frame_t *f) {
                             auto *r = static_cast<Received *>(s->context);
                             r->width = f->intrinsics.width;
                             r->first = f->depth[0];
                             return gaze_status_t{GAZE_OK};
                          },
                          nullptr};
   const gaze_pose_t pose = {{0, 0, 1}, {0, 0, 0, 1}};
   ASSERT_EQ(table->capture(&camera->component(), &pose, 1, &sink, nullptr), GAZE_OK);
   EXPECT_EQ(received.width, 4u);
   EXPECT_EQ(received.first, 1.0f);
   char text[64];
   gaze_message_t message = {text, sizeof text};
   EXPECT_EQ(table->capture(&camera->component(), nullptr, 1, &sink, &message), GAZE_ERROR_INVALID_ARGUMENT);
   EXPECT_NE(std::string(text).find("pose or sink is NULL"), std::string::npos);
}

} // namespace
} // namespace gaze
