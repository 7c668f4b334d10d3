#include "core/common/pose_check.h"

#include "core/common/carmine.h"
#include "core/test_support.h"

#include <limits>

namespace gaze {
namespace {

const gaze_pose_t kIdentity = {{0, 0, 0}, {0, 0, 0, 1}};

TEST(PoseCheck, AcceptsUnitQuaternionsWithinTolerance) {
   EXPECT_NO_THROW(check_pose(kIdentity, "pose"));
   gaze_pose_t almost = kIdentity;
   almost.orientation.w = 1.0 + 0.5 * kQuaternionNormTolerance;
   EXPECT_NO_THROW(check_pose(almost, "pose"));
}

TEST(PoseCheck, RefusesNonFinitePositionNamingTheArgument) {
   gaze_pose_t pose = kIdentity;
   pose.position.y = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"views[3].pose", "position is not finite"},
                                  [&] { check_pose(pose, "views[3].pose"); }));
}

TEST(PoseCheck, RefusesNonUnitAndNonFiniteQuaternions) {
   gaze_pose_t pose = kIdentity;
   pose.orientation = {0, 0, 0, 2};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"norm 2", "unit length"}, [&] { check_pose(pose, "p"); }));
   pose.orientation = {0, 0, 0, 0};
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"norm 0"}, [&] { check_pose(pose, "p"); }));
   pose.orientation.x = std::numeric_limits<double>::infinity();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"not finite"}, [&] { check_pose(pose, "p"); }));
}

TEST(IntrinsicsCheck, AcceptsTheCarmineAndRefusesBadCameras) {
   EXPECT_NO_THROW(check_intrinsics(carmine_intrinsics(), "intrinsics"));
   gaze_intrinsics_t k = carmine_intrinsics();
   k.fx = 0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"intrinsics", "focal"}, [&] { check_intrinsics(k, "intrinsics"); }));
   k = carmine_intrinsics();
   k.width = 0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"image size"}, [&] { check_intrinsics(k, "k"); }));
   k = carmine_intrinsics();
   k.min_range = 2.0;
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"near range 2", "far range 1.4"}, [&] { check_intrinsics(k, "k"); }));
   k = carmine_intrinsics();
   k.cy = std::numeric_limits<double>::quiet_NaN();
   EXPECT_TRUE(test::throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"principal point"}, [&] { check_intrinsics(k, "k"); }));
}

} // namespace
} // namespace gaze
