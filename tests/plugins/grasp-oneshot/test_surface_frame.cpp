// Surface frames: orthonormal, right-handed, z the normal, x the k1 direction projected on the
// tangent plane with its sign set by gravity, the fallback when the direction is missing or along
// the normal.
#include "plugins/grasp-oneshot/surface_frame.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gaze::oneshot {
namespace {

void expect_orthonormal(const Eigen::Matrix3d &r) {
   EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
   EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(OneShotSurfaceFrame, ZIsTheNormalAndXTheK1Direction) {
   const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2).normalized();
   const Eigen::Vector3d d(0, 1, -1);  // already tangent: n · d = 0
   const SurfaceFrame f = surface_frame(n, d);
   EXPECT_TRUE(f.from_curvature);
   expect_orthonormal(f.rotation);
   EXPECT_LT((f.rotation.col(2) - n).norm(), 1e-12);
   EXPECT_NEAR(std::fabs(f.rotation.col(0).dot(d.normalized())), 1.0, 1e-12);  // ±d: the sign is gravity's
   EXPECT_LT((f.rotation.col(1) - n.cross(f.rotation.col(0))).norm(), 1e-12);
}

// The k1 direction's sign is noise; the world's up decides it: the tangent axis nearer the vertical
// points up, so d and −d give one frame wherever the tangent plane is not (nearly) horizontal.
TEST(OneShotSurfaceFrame, GravitySignsTheK1Direction) {
   const Eigen::Vector3d side(1, 0, 0);  // a vertical can's side, its k1 direction around the can
   for (double s : {1.0, -1.0}) {
      const SurfaceFrame f = surface_frame(side, Eigen::Vector3d(0, s, 0));
      EXPECT_LT((f.rotation.col(0) - Eigen::Vector3d::UnitY()).norm(), 1e-12) << s;
      EXPECT_GT(f.rotation.col(1).z(), 0.99) << s;  // y = z × x points up
      EXPECT_TRUE(gravity_signed(f.rotation));
   }
   // A lying can: k1 vertical on its side; x itself points up.
   for (double s : {1.0, -1.0}) {
      const SurfaceFrame f = surface_frame(side, Eigen::Vector3d(0, 0.2, s));
      EXPECT_GT(f.rotation.col(0).z(), 0.9) << s;
      EXPECT_TRUE(gravity_signed(f.rotation));
   }
   // A lid: the tangent plane is horizontal, gravity says nothing and the sign stays the direction's.
   const SurfaceFrame a = surface_frame(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
   const SurfaceFrame b = surface_frame(Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX());
   EXPECT_FALSE(gravity_signed(a.rotation));
   EXPECT_LT((a.rotation.col(0) + b.rotation.col(0)).norm(), 1e-12);
}

TEST(OneShotSurfaceFrame, ADirectionOffTheTangentPlaneIsProjected) {
   const SurfaceFrame f = surface_frame(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(3, 0, 4));
   EXPECT_TRUE(f.from_curvature);
   EXPECT_LT((f.rotation.col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
}

TEST(OneShotSurfaceFrame, MissingOrParallelDirectionsFallBack) {
   const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0.2, 1).normalized();
   for (const Eigen::Vector3d &d : {Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(n)}) {
      const SurfaceFrame f = surface_frame(n, d);
      EXPECT_FALSE(f.from_curvature);
      expect_orthonormal(f.rotation);
      EXPECT_LT((f.rotation.col(2) - n).norm(), 1e-12);
      EXPECT_NEAR(f.rotation.col(0).dot(n), 0.0, 1e-12);
   }
}

} // namespace
} // namespace gaze::oneshot
