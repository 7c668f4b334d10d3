// Surface frames: orthonormal, right-handed, z the normal, x the k1 direction projected on the
// tangent plane, the fallback when the direction is missing or along the normal.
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
   EXPECT_LT((f.rotation.col(0) - d.normalized()).norm(), 1e-12);
   EXPECT_LT((f.rotation.col(1) - n.cross(d.normalized())).norm(), 1e-12);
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
