// voxel_box_pieces (core/objects/voxel_boxes.h): the boxes cover exactly the solid voxels, merged.
#include "core/objects/voxel_boxes.h"

#include <gtest/gtest.h>

namespace {

using gaze::VoxelGrid;
using Eigen::Vector3d;

VoxelGrid empty_grid(int nx, int ny, int nz, double cell) {
   VoxelGrid g;
   g.origin = Vector3d(-0.1, 0.2, 0.0);
   g.cell = Vector3d::Constant(cell);
   g.counts = {nx, ny, nz};
   g.solid.assign(static_cast<size_t>(nx) * ny * nz, 0);
   return g;
}

// Whether some box holds the centre of voxel (i, j, k).
bool covered(const std::vector<gaze::ConvexPiece> &pieces, const VoxelGrid &g, int i, int j, int k) {
   const Vector3d c = g.origin + Vector3d(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(g.cell);
   for (const gaze::ConvexPiece &p : pieces) {
      const Vector3d d = (c - p.pose.translation()).cwiseAbs();
      if ((d.array() < p.size.array()).all()) return true;
   }
   return false;
}

TEST(VoxelBoxes, AFullBlockIsOneBox) {
   VoxelGrid g = empty_grid(3, 4, 2, 0.01);
   std::fill(g.solid.begin(), g.solid.end(), 1);
   const auto pieces = gaze::voxel_box_pieces(g);
   ASSERT_EQ(pieces.size(), 1u);
   EXPECT_EQ(pieces[0].name, "voxel_00");
   EXPECT_EQ(pieces[0].shape, gaze::PieceShape::box);
   EXPECT_TRUE(pieces[0].size.isApprox(Vector3d(0.015, 0.02, 0.01)));
   EXPECT_TRUE(pieces[0].pose.translation().isApprox(Vector3d(-0.085, 0.22, 0.01)));
}

TEST(VoxelBoxes, AnLShapeIsCoveredExactlyByTwoBoxes) {
   VoxelGrid g = empty_grid(4, 4, 1, 0.01);
   for (int i = 0; i < 4; ++i) g.solid[g.index(i, 0, 0)] = 1;  // the foot along x
   for (int j = 0; j < 4; ++j) g.solid[g.index(0, j, 0)] = 1;  // the leg along y
   const auto pieces = gaze::voxel_box_pieces(g);
   EXPECT_EQ(pieces.size(), 2u);
   for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) EXPECT_EQ(covered(pieces, g, i, j, 0), g.solid[g.index(i, j, 0)] != 0) << i << " " << j;
   double volume = 0;
   for (const auto &p : pieces) volume += 8 * p.size.prod();
   EXPECT_NEAR(volume, 7 * 1e-6, 1e-12);  // no voxel twice
}

TEST(VoxelBoxes, NoSolidVoxelGivesNoBox) {
   EXPECT_TRUE(gaze::voxel_box_pieces(empty_grid(2, 2, 2, 0.01)).empty());
}

} // namespace
