// gaze.grasp.external, the real plugin file loaded through the host: the example planner of
// docs/examples/external-planner plans grasps on a synthetic can that pass the host's checks, the
// same for the same seed; every way a planner can fail is an error naming what went wrong.
#include "core/hand/hand_model.h"
#include "core/plugin/grasp_call.h"
#include "core/plugin/plugin_host.h"
#include "core/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace gaze {
namespace {

/// A tiny planner answering one grasp, valid for the shipped hand unless argv[1] names a fault.
constexpr const char *kBadPlanner = R"PY(
import json, sys, time
mode = sys.argv[1]
request = json.load(sys.stdin)
n = request["hand_info"]["joint_count"]
waypoint = {"wrist": {"position": [0, 0, 0.3], "orientation": [0, 0, 0, 1]}, "joints": [0.0] * n}
grasp = {"grasp_type": "test", "trajectory": [waypoint], "log_likelihood": -1.0,
         "contacts": [{"position": [0, 0, 0.1], "normal": [0, 0, 1], "link": 4, "weight": 1.0}]}
answer = {"protocol": request["protocol"], "grasps": [grasp]}
if mode == "exit":
    sys.stderr.write("planner trouble: the gripper is on strike\n")
    sys.exit(1)
if mode == "sleep":
    time.sleep(120)
if mode == "malformed":
    sys.stdout.write('{"protocol": "gaze.grasp-external/1", "grasps": [')
    sys.exit(0)
if mode == "joints":
    waypoint["joints"] = [0.0] * (n - 1)
if mode == "null":
    waypoint["joints"][2] = None
if mode == "unknown-key":
    grasp["colour"] = "red"
if mode == "error":
    answer = {"protocol": request["protocol"], "error": "no grasp on this object"}
if mode == "huge":
    sys.stdout.write(" " * (4 << 20))
json.dump(answer, sys.stdout)
)PY";

std::string bad_planner_path() {
   static const std::string path = [] {
      const std::string p = ::testing::TempDir() + "gaze_bad_planner_" + std::to_string(::getpid()) + ".py";
      std::ofstream(p) << kBadPlanner;
      return p;
   }();
   return path;
}

/// Both sides of a vertical can (radius 3.3 cm, 12 cm high), outward normals.
struct Can {
   std::vector<float> points, normals;
   gaze_cloud_t cloud{};
   Can() {
      for (int k = 0; k < 72; ++k) {
         const double t = 2 * M_PI * k / 72;
         for (int j = 1; j < 20; ++j) {
            points.insert(points.end(), {float(0.033 * std::cos(t)), float(0.033 * std::sin(t)), float(0.12 * j / 20)});
            normals.insert(normals.end(), {float(std::cos(t)), float(std::sin(t)), 0.0f});
         }
      }
      cloud.count = points.size() / 3;
      cloud.positions = points.data();
      cloud.normals = normals.data();
      cloud.sensor_origin = {0.4, 0.0, 0.3};
   }
};

class GraspExternalPlugin : public ::testing::Test {
protected:
   void SetUp() override { host_.load(GAZE_TEST_GRASP_EXTERNAL_PLUGIN); }
   std::unique_ptr<ComponentInstance> create(const std::vector<std::string> &command, const std::string &more = "") {
      nlohmann::json config = {{"command", command}};
      if (!more.empty()) config.update(nlohmann::json::parse(more));
      return host_.create("gaze.grasp.external", config.dump().c_str());
   }
   std::vector<OwnedGrasp> plan(const ComponentInstance &synthesizer, uint64_t seed = 1, uint32_t max_grasps = 4,
                                double time_limit = 0.0) {
      gaze_grasp_query_t query{};
      query.cloud = &can_.cloud;
      query.seed = seed;
      query.max_grasps = max_grasps;
      query.time_limit = time_limit;
      return plan_grasps(synthesizer, query);
   }
   std::unique_ptr<ComponentInstance> bad(const char *mode, const std::string &more = "") {
      return create({GAZE_TEST_PYTHON, bad_planner_path(), mode}, more);
   }
   PluginHost host_{std::make_shared<Logger>()};
   Can can_;
   HandModel hand_ = HandModel::load(GAZE_TEST_HAND_FILE);
};

TEST_F(GraspExternalPlugin, TheExamplePlannerPlansGraspsTheHostAcceptsTheSameForTheSameSeed) {
   const auto synthesizer = create({GAZE_TEST_PYTHON, GAZE_TEST_EXTERNAL_PLANNER});
   const std::vector<OwnedGrasp> grasps = plan(*synthesizer, 7, 4);  // plan_grasps checks every push
   ASSERT_FALSE(grasps.empty());
   EXPECT_LE(grasps.size(), 4u);
   for (size_t i = 0; i < grasps.size(); ++i) {
      const gaze_grasp_t &g = grasps[i].view();
      ASSERT_EQ(g.trajectory.waypoint_count, 2u);
      for (uint32_t w = 0; w < 2; ++w)
         EXPECT_NO_THROW(hand_.check_joints(g.trajectory.waypoints[w].joints, g.trajectory.waypoints[w].joint_count, "joints"));
      // The pre-grasp is 10 cm back from the grasp.
      const gaze_vec3_t a = g.trajectory.waypoints[0].wrist.position, b = g.trajectory.waypoints[1].wrist.position;
      EXPECT_NEAR(std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)), 0.10, 1e-9);
      ASSERT_EQ(g.contact_count, 2u);
      EXPECT_EQ(g.contacts[0].link, 4u);  // thumb_distal
      EXPECT_EQ(g.contacts[1].link, 8u);  // index_distal
      // Antipodal on the can: the contacts are across it, normals opposed.
      const double dx = g.contacts[0].position.x - g.contacts[1].position.x, dy = g.contacts[0].position.y - g.contacts[1].position.y;
      EXPECT_GT(std::hypot(dx, dy), 0.04);
      EXPECT_LT(g.contacts[0].normal.x * g.contacts[1].normal.x + g.contacts[0].normal.y * g.contacts[1].normal.y, -0.5);
   }
   const std::vector<OwnedGrasp> again = plan(*synthesizer, 7, 4);
   ASSERT_EQ(again.size(), grasps.size());
   for (size_t i = 0; i < grasps.size(); ++i) {
      EXPECT_EQ(again[i].view().log_likelihood, grasps[i].view().log_likelihood);
      EXPECT_EQ(again[i].view().trajectory.waypoints[1].wrist.position.z, grasps[i].view().trajectory.waypoints[1].wrist.position.z);
   }
}

TEST_F(GraspExternalPlugin, TheDefaultCommandIsTheShippedExamplePlanner) {
   const auto synthesizer = host_.create("gaze.grasp.external", "{}");
   EXPECT_FALSE(plan(*synthesizer, 3, 2).empty());
}

TEST_F(GraspExternalPlugin, APlannerThatExitsWithAnErrorIsReportedWithItsStderr) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"exited with status 1", "the gripper is on strike"}, [&] { plan(*bad("exit")); }));
}

TEST_F(GraspExternalPlugin, APlannerPastTheTimeLimitIsKilledQuickly) {
   const auto synthesizer = bad("sleep", R"({"time_limit": 100})");
   const auto start = std::chrono::steady_clock::now();
   // The query's limit, smaller than the config's, applies.
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"timed out after 1 s"}, [&] { plan(*synthesizer, 1, 4, 1.0); }));
   EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
}

TEST_F(GraspExternalPlugin, MalformedOrWrongAnswersNameTheField) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"malformed response", "response: not valid JSON"}, [&] { plan(*bad("malformed")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"response.grasps[0].trajectory[0].joints: expected 15 joint values"},
                                  [&] { plan(*bad("joints")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"response.grasps[0].trajectory[0].joints[2]: expected a number, got null"},
                                  [&] { plan(*bad("null")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"response.grasps[0]: unknown key \"colour\""}, [&] { plan(*bad("unknown-key")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"answered an error: no grasp on this object"}, [&] { plan(*bad("error")); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_FAILED, {"more than max_output_bytes (1048576)"},
                                  [&] { plan(*bad("huge", R"({"max_output_bytes": 1048576})")); }));
   EXPECT_EQ(plan(*bad("ok")).size(), 1u);  // the same script without a fault is fine
}

TEST_F(GraspExternalPlugin, ACommandThatCannotRunIsRefusedNamingIt) {
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"command", "`gaze-no-such-planner x`", "on PATH"},
                                  [&] { create({"gaze-no-such-planner", "x"}); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"command", "expected a string"},
                                  [&] { host_.create("gaze.grasp.external", R"({"command": ["python3", 3]})"); }));
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_CONFIG, {"time_limit"},
                                  [&] { host_.create("gaze.grasp.external", R"({"time_limit": "soon"})"); }));
}

TEST_F(GraspExternalPlugin, AnEmptyCloudGivesNoGraspWithoutRunningThePlanner) {
   const auto synthesizer = bad("exit");
   gaze_cloud_t empty{};
   gaze_grasp_query_t query{};
   query.cloud = &empty;
   EXPECT_TRUE(plan_grasps(*synthesizer, query).empty());
}

} // namespace
} // namespace gaze
