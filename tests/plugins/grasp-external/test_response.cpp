// read_response: each field checked with its path in the message, unknown keys refused, quaternions,
// normals and weights normalised, grasps ranked (stable) and cut to max_grasps.
#include "plugins/grasp-external/response.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace gaze::external {
namespace {

const HandShape kHand{"two-joint hand", 2, 5, nullptr};

std::string grasp(const std::string &ll, const std::string &joints = "[0.1, 0.2]", const std::string &extra = "") {
   return R"({"grasp_type": "pinch", "log_likelihood": )" + ll +
          R"(, "trajectory": [{"wrist": {"position": [0, 0, 0.3], "orientation": [0, 0, 0, 1.0005]}, "joints": )" + joints +
          R"(}], "contacts": [{"position": [0, 0, 0], "normal": [0, 0, 1.0005], "link": 4, "weight": 3},
                              {"position": [0, 0, 0.1], "normal": [0, 1, 0], "link": 1, "weight": 1}])" +
          extra + "}";
}

std::string answer(const std::string &grasps) { return R"({"protocol": "gaze.grasp-external/1", "grasps": [)" + grasps + "]}"; }

std::string problem(const std::string &text) {
   try {
      read_response(text, kHand, 0);
   } catch (const ProtocolError &e) {
      return e.what();
   }
   return "no error";
}

TEST(ExternalResponse, RanksStablyCutsToMaxGraspsAndNormalises) {
   const Response r = read_response(answer(grasp("-3") + "," + grasp("-1", "[0.5, 0.5]") + "," + grasp("-1", "[0.7, 0.7]")), kHand, 2);
   ASSERT_EQ(r.grasps.size(), 2u);
   EXPECT_EQ(r.dropped, 1u);
   EXPECT_DOUBLE_EQ(r.grasps[0].trajectory[0].joints[0], 0.5);  // equal scores keep the planner's order
   EXPECT_DOUBLE_EQ(r.grasps[1].trajectory[0].joints[0], 0.7);
   const PlannedGrasp &g = r.grasps[0];
   EXPECT_DOUBLE_EQ(g.trajectory[0].wrist.orientation.w, 1.0);
   EXPECT_DOUBLE_EQ(g.contacts[0].weight, 0.75);
   EXPECT_DOUBLE_EQ(g.contacts[1].weight, 0.25);
   EXPECT_DOUBLE_EQ(g.contacts[0].normal.z, 1.0);
   EXPECT_TRUE(std::isnan(g.quality));
   EXPECT_TRUE(std::isnan(g.clearance));
   const GraspView view(g);
   EXPECT_EQ(view.get().trajectory.waypoint_count, 1u);
   EXPECT_EQ(view.get().contact_count, 2u);
   EXPECT_STREQ(view.get().grasp_type, "pinch");
}

TEST(ExternalResponse, AnErrorAnswerIsReported) {
   const Response r = read_response(R"({"protocol": "gaze.grasp-external/1", "error": "no grasp today"})", kHand, 0);
   EXPECT_TRUE(r.is_error);
   EXPECT_EQ(r.error, "no grasp today");
}

TEST(ExternalResponse, EveryBadFieldIsNamedByItsPath) {
   EXPECT_EQ(problem(answer(grasp("-1", R"([0.1, "x"])"))), R"(response.grasps[0].trajectory[0].joints[1]: expected a number, got "x")");
   EXPECT_EQ(problem(answer(grasp("-1", "[0.1]"))),
             "response.grasps[0].trajectory[0].joints: expected 2 joint values (hand_info.joint_count), got 1");
   EXPECT_EQ(problem(answer(grasp("null"))), "response.grasps[0].log_likelihood: expected a number, got null");
   EXPECT_EQ(problem(answer(grasp("-1", "[0, 0]", R"(, "colour": "red")"))).substr(0, 45), R"(response.grasps[0]: unknown key "colour" (kno)");
   EXPECT_NE(problem(answer(grasp("1e999"))).find("response: not valid JSON: [json.exception.out_of_range.406] number overflow"), std::string::npos);
   EXPECT_NE(problem(R"({"protocol": "gaze.grasp-external/0", "grasps": []})").find("response.protocol: expected"), std::string::npos);
   EXPECT_NE(problem(R"({"protocol": "gaze.grasp-external/1"})").find("exactly one of"), std::string::npos);
   EXPECT_NE(problem("{\"protocol\": ").find("response: not valid JSON"), std::string::npos);
   std::string bad = answer(grasp("-1"));
   EXPECT_NE(problem(std::string(bad).replace(bad.find("1.0005"), 6, "1.1")).find("trajectory[0].wrist.orientation: has norm 1.1"),
             std::string::npos);
   EXPECT_NE(problem(std::string(bad).replace(bad.find("\"link\": 4"), 9, "\"link\": 5")).find("contacts[0].link: 5 is not a link"),
             std::string::npos);
   EXPECT_NE(problem(std::string(bad).replace(bad.find("\"weight\": 3"), 11, "\"weight\": -3")).find("contacts[0].weight: -3 is negative"),
             std::string::npos);
   EXPECT_NE(problem(std::string(bad).replace(bad.find("[0, 1, 0]"), 9, "[0, 0, 0]")).find("contacts[1].normal: has length 0"),
             std::string::npos);
   EXPECT_NE(problem(answer(grasp("-1", "[0, 0]", R"(, "trajectory": [])"))).find("grasps[0].trajectory: is empty"), std::string::npos);
}

} // namespace
} // namespace gaze::external
