// Λ_c and κ of a trajectory (core/hand/swept_volume.h) against analytic sets and the naive reference.
#include "core/hand/swept_volume.h"

#include "core/hand/naive_swept_volume.h"
#include "tests/core/hand/hand_test_support.h"
#include "tests/core/test_support.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace {

using gaze::DenseGrid;
using gaze::HandModel;
using gaze::SweptVolume;
using gaze::SweptVolumeRequest;
using gaze::VoxelKey;
using gaze::test::pose_at;
using gaze::test::throws_error;
using gaze::test::TrajectoryBuffer;

const HandModel &dlr_hand() {
   static const HandModel hand = HandModel::load(GAZE_TEST_HAND_FILE);
   return hand;
}

std::vector<VoxelKey> sorted(std::vector<VoxelKey> v) {
   std::sort(v.begin(), v.end(), [](const VoxelKey &a, const VoxelKey &b) {
      return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
   });
   return v;
}

double relative(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-300}); }

void expect_same(const SweptVolume &ours, const SweptVolume &naive) {
   EXPECT_EQ(ours.voxels, sorted(naive.voxels));  // ours comes in key order already
   EXPECT_EQ(ours.collision.swept_count, naive.collision.swept_count);
   EXPECT_EQ(ours.collision.unknown_count, naive.collision.unknown_count);
   EXPECT_EQ(ours.collision.free_count, naive.collision.free_count);
   EXPECT_EQ(ours.collision.occupied_count, naive.collision.occupied_count);
   EXPECT_EQ(ours.outside_grid_count, naive.outside_grid_count);
   EXPECT_EQ(ours.excluded_count, naive.excluded_count);
   EXPECT_EQ(ours.sample_count, naive.sample_count);
   EXPECT_LE(relative(ours.collision.kappa_literal, naive.collision.kappa_literal), 1e-9);
   EXPECT_LE(relative(ours.collision.kappa_classified, naive.collision.kappa_classified), 1e-9);
}

/// The centre of voxel key k along an axis of `grid`.
double centre(const DenseGrid &grid, long k) { return grid.centre_of(k); }

TEST(SweptVolume, OneSphereAtOneWaypointIsTheAnalyticSet) {
   const double res = 0.0025;
   const DenseGrid grid(res, {-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05});
   const long k = grid.key_of(0.01);
   const double c = centre(grid, k);
   // Radius 2.01 voxels about a voxel centre: the lattice points with n_x² + n_y² + n_z² ≤ 4, 33 of them.
   const HandModel hand = gaze::test::sphere_hand(2.01 * res);
   TrajectoryBuffer buffer;
   buffer.add(pose_at(c, c, c));
   const gaze_trajectory_t t = buffer.trajectory();
   const SweptVolume v = gaze::swept_volume(hand, grid, t, SweptVolumeRequest{});
   std::vector<VoxelKey> expected;
   for (int z = -2; z <= 2; ++z)
      for (int y = -2; y <= 2; ++y)
         for (int x = -2; x <= 2; ++x)
            if (x * x + y * y + z * z <= 4)
               expected.push_back({static_cast<uint16_t>(k + x), static_cast<uint16_t>(k + y), static_cast<uint16_t>(k + z)});
   EXPECT_EQ(expected.size(), 33u);
   EXPECT_EQ(v.voxels, sorted(expected));
   EXPECT_EQ(v.sample_count, 1u);
   // All unknown: κ = 33 ln 0.5 under both models; p = 1 − 0.5³³.
   EXPECT_EQ(v.collision.unknown_count, 33u);
   EXPECT_NEAR(v.collision.kappa_literal, 33 * std::log(0.5), 1e-12);
   EXPECT_NEAR(v.collision.kappa_classified, 33 * std::log(0.5), 1e-12);
   EXPECT_NEAR(v.estimate().p_collision_literal, 1 - std::pow(0.5, 33), 1e-15);

   // Off the lattice: brute force over the voxel centres.
   const HandModel ball = gaze::test::sphere_hand(0.0113);
   TrajectoryBuffer b2;
   b2.add(pose_at(0.00123, -0.0071, 0.0042));
   const gaze_trajectory_t t2 = b2.trajectory();
   const SweptVolume w = gaze::swept_volume(ball, grid, t2, SweptVolumeRequest{});
   std::vector<VoxelKey> brute;
   for (long z = grid.key_of(-0.03); z <= grid.key_of(0.03); ++z)
      for (long y = grid.key_of(-0.03); y <= grid.key_of(0.03); ++y)
         for (long x = grid.key_of(-0.03); x <= grid.key_of(0.03); ++x) {
            const double dx = centre(grid, x) - 0.00123, dy = centre(grid, y) + 0.0071, dz = centre(grid, z) - 0.0042;
            if (dx * dx + dy * dy + dz * dz <= 0.0113 * 0.0113)
               brute.push_back({static_cast<uint16_t>(x), static_cast<uint16_t>(y), static_cast<uint16_t>(z)});
         }
   EXPECT_EQ(w.voxels, sorted(brute));
}

/// A DLR-hand trajectory: the wrist advances along world x and turns, the fingers close.
TrajectoryBuffer dlr_trajectory(size_t waypoints, double advance, unsigned seed) {
   const HandModel &hand = dlr_hand();
   std::mt19937 rng(seed);
   std::uniform_real_distribution<double> u(0.0, 1.0);
   std::vector<double> open(hand.joint_count()), grasp(hand.joint_count());
   for (size_t j = 0; j < open.size(); ++j) {
      open[j] = hand.lower(j) > 0 || hand.upper(j) < 0 ? hand.lower(j) : 0.0;
      grasp[j] = hand.lower(j) + (0.2 + 0.6 * u(rng)) * (hand.upper(j) - hand.lower(j));
   }
   // Palm axes in the world: fingers (z) along +x, palm normal (x) along +y.
   Eigen::Matrix3d r;
   r.col(0) = Eigen::Vector3d(0, 1, 0);
   r.col(1) = Eigen::Vector3d(0, 0, 1);
   r.col(2) = Eigen::Vector3d(1, 0, 0);
   const Eigen::Quaterniond q0(r);
   TrajectoryBuffer b;
   for (size_t i = 0; i < waypoints; ++i) {
      const double t = waypoints > 1 ? static_cast<double>(i) / (waypoints - 1) : 1.0;
      std::vector<double> q(open.size());
      for (size_t j = 0; j < q.size(); ++j) q[j] = (1 - t) * open[j] + t * grasp[j];
      const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitZ()));
      b.add(pose_at(-0.14 - advance * (1 - t), -0.045, 0.06, turn * q0), q);
   }
   return b;
}

TEST(SweptVolume, OursEqualsNaiveOnARandomMap) {
   const double res = 0.005;
   gaze::test::RandomMap map(res, {-0.30, -0.12, -0.02}, {0.0, 0.10, 0.12}, 11);
   TrajectoryBuffer buffer = dlr_trajectory(6, 0.06, 3);
   const gaze_trajectory_t t = buffer.trajectory();
   // Fingertip contacts at the grasp.
   const HandModel &hand = dlr_hand();
   const std::vector<gaze_primitive_t> last = hand.primitives(buffer.wrists.back(), buffer.joints.back());
   std::vector<gaze_contact_t> contacts;
   for (const gaze_primitive_t &p : last)
      if (p.shape == GAZE_PRIMITIVE_SPHERE) contacts.push_back({0.2, p.pose.position, {1, 0, 0}, p.link, 0});
   SweptVolumeRequest request;
   request.contacts = contacts.data();
   request.contact_count = contacts.size();
   request.contact_radius = 0.008;
   const SweptVolume ours = gaze::swept_volume(hand, map.grid, t, request);
   const SweptVolume naive = gaze::naive_swept_volume(hand, map.tree, map.grid, t, request);
   expect_same(ours, naive);
   EXPECT_GT(ours.collision.swept_count, 1000u);
   EXPECT_GT(ours.collision.free_count, 0u);
   EXPECT_GT(ours.collision.occupied_count, 0u);
   EXPECT_GT(ours.collision.unknown_count, ours.outside_grid_count);
   EXPECT_GT(ours.outside_grid_count, 0u);  // the fingertips reach beyond the grid's +x face
   EXPECT_GT(ours.excluded_count, 0u);
   EXPECT_GT(ours.sample_count, t.waypoint_count);
}

TEST(SweptVolume, OursEqualsNaiveForRandomPrimitivesOfEveryShape) {
   const double res = 0.0025;
   gaze::test::RandomMap map(res, {-0.04, -0.04, -0.04}, {0.04, 0.04, 0.04}, 5);
   const HandModel hand = HandModel::from_json(gaze::test::test_hand_json());
   std::mt19937 rng(17);
   std::uniform_real_distribution<double> u(-1.0, 1.0);
   std::vector<gaze_primitive_t> prims;
   const Eigen::Quaterniond axis_aligned[] = {Eigen::Quaterniond::Identity(),
                                              Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY())),
                                              Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))};
   for (int i = 0; i < 60; ++i) {
      gaze_primitive_t p{};
      p.shape = i % 3;
      // Every fourth primitive sits on the voxel lattice with lattice-multiple sizes and an
      // axis-aligned orientation (faces through voxel centres; capsules parallel to the rows).
      const bool lattice = i % 4 == 0;
      const Eigen::Quaterniond q = lattice ? axis_aligned[(i / 4) % 3] : Eigen::Quaterniond::UnitRandom();
      const double cx = lattice ? (std::round(u(rng) * 8) + 0.5) * res : 0.025 * u(rng);
      p.pose = pose_at(cx, lattice ? 0.5 * res : 0.025 * u(rng), lattice ? 0.5 * res : 0.025 * u(rng), q);
      for (double &s : p.size) s = lattice ? res * (2 + std::round(3 * (1 + u(rng)))) : 0.002 + 0.008 * (1 + u(rng));
      p.link = 0;
      prims.push_back(p);
   }
   TrajectoryBuffer buffer;
   buffer.add(pose_at(0, 0, 0), {}, prims);
   const gaze_trajectory_t t = buffer.trajectory();
   const SweptVolume ours = gaze::swept_volume(hand, map.grid, t, SweptVolumeRequest{});
   const SweptVolume naive = gaze::naive_swept_volume(hand, map.tree, map.grid, t, SweptVolumeRequest{});
   expect_same(ours, naive);
   EXPECT_GT(ours.collision.swept_count, 5000u);

   // The test hand moving (box, capsules, sphere, a coupled joint), mixed with given primitives.
   TrajectoryBuffer moving;
   moving.add(pose_at(-0.02, 0.0, -0.01), {-0.5, 0.0});
   moving.add(pose_at(-0.01, 0.01, 0.0, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))), {0.2, 0.9});
   moving.add(pose_at(0.0, 0.005, 0.01), {0.0, 0.0}, hand.primitives(pose_at(0.0, 0.005, 0.01), {0.5, 1.4}));
   moving.add(pose_at(0.0, 0.0, 0.01), {0.9, 1.2});
   const gaze_trajectory_t tm = moving.trajectory();
   expect_same(gaze::swept_volume(hand, map.grid, tm, SweptVolumeRequest{}),
               gaze::naive_swept_volume(hand, map.tree, map.grid, tm, SweptVolumeRequest{}));
}

TEST(SweptVolume, ContactExclusionRemovesExactlyTheVoxelsWithinTheRadius) {
   const double res = 0.0025;
   const DenseGrid grid(res, {-0.3, -0.15, -0.05}, {0.1, 0.1, 0.15});
   TrajectoryBuffer buffer = dlr_trajectory(4, 0.03, 9);
   const gaze_trajectory_t t = buffer.trajectory();
   const HandModel &hand = dlr_hand();
   const SweptVolume all = gaze::swept_volume(hand, grid, t, SweptVolumeRequest{});
   const std::vector<gaze_primitive_t> last = hand.primitives(buffer.wrists.back(), buffer.joints.back());
   std::vector<gaze_contact_t> contacts;
   for (const gaze_primitive_t &p : last)
      if (p.shape == GAZE_PRIMITIVE_SPHERE && contacts.size() < 3) contacts.push_back({1.0 / 3, p.pose.position, {0, 0, 1}, p.link, 0});
   SweptVolumeRequest request;
   request.contacts = contacts.data();
   request.contact_count = contacts.size();
   request.contact_radius = 0.0123;
   const SweptVolume cut = gaze::swept_volume(hand, grid, t, request);
   std::vector<VoxelKey> expected;
   for (const VoxelKey &k : all.voxels) {
      bool near = false;
      for (const gaze_contact_t &c : contacts) {
         const double dx = centre(grid, k[0]) - c.position.x, dy = centre(grid, k[1]) - c.position.y,
                      dz = centre(grid, k[2]) - c.position.z;
         near = near || dx * dx + dy * dy + dz * dz <= request.contact_radius * request.contact_radius;
      }
      if (!near) expected.push_back(k);
   }
   EXPECT_EQ(cut.voxels, expected);
   EXPECT_EQ(cut.excluded_count, all.voxels.size() - expected.size());
   EXPECT_GT(cut.excluded_count, 100u);
   EXPECT_EQ(cut.collision.swept_count, expected.size());

   // A contact far from the sweep removes nothing (and is no error).
   const gaze_contact_t far{1.0, {100.0, -50.0, 300.0}, {0, 0, 1}, 0, 0};
   SweptVolumeRequest distant;
   distant.contacts = &far;
   distant.contact_count = 1;
   const SweptVolume same = gaze::swept_volume(hand, grid, t, distant);
   EXPECT_EQ(same.voxels, all.voxels);
   EXPECT_EQ(same.excluded_count, 0u);
}

TEST(SweptVolume, ATrajectoryMovingTenVoxelsPerStepIsSubSampled) {
   const double res = 0.0025;
   const DenseGrid grid(res, {-0.05, -0.05, -0.05}, {0.1, 0.05, 0.05});
   const HandModel hand = gaze::test::sphere_hand(2.3 * res);
   const double c = centre(grid, grid.key_of(0.0));
   TrajectoryBuffer coarse, fine;
   coarse.add(pose_at(c, c, c));
   coarse.add(pose_at(c + 10 * res, c, c));
   for (int i = 0; i <= 10; ++i) fine.add(pose_at(c + i * res, c, c));
   const gaze_trajectory_t tc = coarse.trajectory(), tf = fine.trajectory();
   const SweptVolume a = gaze::swept_volume(hand, grid, tc, SweptVolumeRequest{});
   const SweptVolume b = gaze::swept_volume(hand, grid, tf, SweptVolumeRequest{});
   EXPECT_EQ(a.sample_count, 11u);
   EXPECT_EQ(b.sample_count, 11u);
   EXPECT_EQ(a.voxels, b.voxels);
   // Without sub-sampling (a step of 20 voxels) the two spheres leave a gap.
   SweptVolumeRequest loose;
   loose.max_step = 20 * res;
   const SweptVolume gap = gaze::swept_volume(hand, grid, tc, loose);
   EXPECT_EQ(gap.sample_count, 2u);
   EXPECT_LT(static_cast<double>(gap.voxels.size()), 0.6 * a.voxels.size());
   const long k = grid.key_of(c);
   const VoxelKey middle{static_cast<uint16_t>(k + 5), static_cast<uint16_t>(k), static_cast<uint16_t>(k)};
   EXPECT_TRUE(std::binary_search(a.voxels.begin(), a.voxels.end(), middle, [](const VoxelKey &x, const VoxelKey &y) {
      return std::tie(x[2], x[1], x[0]) < std::tie(y[2], y[1], y[0]);
   }));
   EXPECT_EQ(std::count(gap.voxels.begin(), gap.voxels.end(), middle), 0);

   // The same for finger motion: one segment from open to closed, sub-sampled, against 40
   // waypoints, sampled again: the fine trajectory's samples include the coarse one's.
   const HandModel &dlr = dlr_hand();
   TrajectoryBuffer one = dlr_trajectory(2, 0.0, 4), many = dlr_trajectory(41, 0.0, 4);
   const gaze_trajectory_t t1 = one.trajectory(), t40 = many.trajectory();
   const SweptVolume s1 = gaze::swept_volume(dlr, grid, t1, SweptVolumeRequest{});
   EXPECT_GT(s1.sample_count, 10u);
   SweptVolumeRequest finer;
   finer.max_step = res / 4;
   const SweptVolume s40 = gaze::swept_volume(dlr, grid, t40, finer);
   // Every coarse voxel is swept by the fine trajectory too; the fine one adds only voxels at the
   // boundary between coarse samples, a few per cent.
   std::set<VoxelKey> fine_set(s40.voxels.begin(), s40.voxels.end());
   size_t missing = 0;
   for (const VoxelKey &k : s1.voxels) missing += fine_set.count(k) == 0;
   EXPECT_LT(static_cast<double>(missing), 0.01 * s1.voxels.size());
   EXPECT_LT(static_cast<double>(s40.voxels.size()), 1.05 * s1.voxels.size());
}

TEST(SweptVolume, VoxelsOutsideTheGridCountAsUnknown) {
   const double res = 0.0025;
   DenseGrid grid(res, {0.0, -0.02, -0.02}, {0.02, 0.02, 0.02});
   for (size_t i = 0; i < grid.voxel_count(); ++i) grid.at(i) = -2.0f;  // free
   const HandModel hand = gaze::test::sphere_hand(0.008);
   TrajectoryBuffer buffer;
   buffer.add(pose_at(0.0, 0.0, 0.0));  // half the ball lies at x < 0, outside the grid
   const gaze_trajectory_t t = buffer.trajectory();
   const SweptVolume v = gaze::swept_volume(hand, grid, t, SweptVolumeRequest{});
   EXPECT_GT(v.outside_grid_count, 0u);
   EXPECT_EQ(v.collision.unknown_count, v.outside_grid_count);
   EXPECT_EQ(v.collision.free_count + v.outside_grid_count, v.collision.swept_count);
   const double p_free = 1.0 / (1.0 + std::exp(2.0));
   const double kappa = v.collision.free_count * std::log1p(-p_free) + v.outside_grid_count * std::log(0.5);
   EXPECT_LE(relative(v.collision.kappa_literal, kappa), 1e-12);
   const double classified = v.collision.free_count * std::log1p(-1e-6) + v.outside_grid_count * std::log(0.5);
   EXPECT_LE(relative(v.collision.kappa_classified, classified), 1e-12);
}

TEST(SweptVolume, ResultsDoNotDependOnTheThreadCount) {
   gaze::test::RandomMap map(0.005, {-0.3, -0.12, -0.02}, {0.05, 0.1, 0.12}, 2);
   TrajectoryBuffer buffer = dlr_trajectory(5, 0.05, 8);
   const gaze_trajectory_t t = buffer.trajectory();
   const SweptVolume many = gaze::swept_volume(dlr_hand(), map.grid, t, SweptVolumeRequest{});
   tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
   const SweptVolume single = gaze::swept_volume(dlr_hand(), map.grid, t, SweptVolumeRequest{});
   EXPECT_EQ(many.voxels, single.voxels);
   EXPECT_EQ(many.collision.kappa_literal, single.collision.kappa_literal);
   EXPECT_EQ(many.collision.kappa_classified, single.collision.kappa_classified);
}

TEST(SweptVolume, InvalidQueriesAreRefusedNamingTheArgument) {
   const DenseGrid grid(0.005, {-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1});
   const HandModel &hand = dlr_hand();
   gaze_trajectory_t empty{};
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"trajectory is empty"},
                            [&] { gaze::swept_volume(hand, grid, empty, SweptVolumeRequest{}); }));
   TrajectoryBuffer short_joints;
   short_joints.add(pose_at(0, 0, 0), std::vector<double>(14, 0.0));
   const gaze_trajectory_t ts = short_joints.trajectory();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"waypoint 0", "14 joint values"},
                            [&] { gaze::swept_volume(hand, grid, ts, SweptVolumeRequest{}); }));
   TrajectoryBuffer beyond;
   beyond.add(pose_at(0, 0, 0), std::vector<double>(15, 0.0));
   std::vector<double> q(15, 0.0);
   q[5] = 2.0;  // index_middle: 0 … 70°
   beyond.add(pose_at(0, 0, 0), q);
   const gaze_trajectory_t tb = beyond.trajectory();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"waypoint 1", "index_middle", "outside its limits"},
                            [&] { gaze::swept_volume(hand, grid, tb, SweptVolumeRequest{}); }));
   TrajectoryBuffer ok;
   ok.add(pose_at(0, 0, 0), std::vector<double>(15, 0.0));
   const gaze_trajectory_t to = ok.trajectory();
   gaze_contact_t contact{1.0, {0, 0, 0}, {0, 0, 1}, 99, 0};
   SweptVolumeRequest bad_link;
   bad_link.contacts = &contact;
   bad_link.contact_count = 1;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contact 0", "link 99"},
                            [&] { gaze::swept_volume(hand, grid, to, bad_link); }));
   SweptVolumeRequest radius;
   radius.contact_radius = -1;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"contact_radius"}, [&] { gaze::swept_volume(hand, grid, to, radius); }));
   SweptVolumeRequest step;
   step.max_step = std::nan("");
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"max_step"}, [&] { gaze::swept_volume(hand, grid, to, step); }));
   SweptVolumeRequest p_free;
   p_free.collision.p_free = 2.0;
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"p_free"}, [&] { gaze::swept_volume(hand, grid, to, p_free); }));
   // Given primitives that do not match the next waypoint's.
   TrajectoryBuffer mismatch;
   mismatch.add(pose_at(0, 0, 0), {}, {gaze_primitive_t{GAZE_PRIMITIVE_SPHERE, 0, pose_at(0, 0, 0), {0.01, 0, 0}}});
   mismatch.add(pose_at(0, 0, 0), std::vector<double>(15, 0.0));
   const gaze_trajectory_t tm = mismatch.trajectory();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"waypoints 0 and 1", "primitives"},
                            [&] { gaze::swept_volume(hand, grid, tm, SweptVolumeRequest{}); }));
   // Far outside OctoMap's key range (±81.92 m at 2.5 mm... here ±163.84 m at 5 mm).
   TrajectoryBuffer far;
   far.add(pose_at(500, 0, 0), std::vector<double>(15, 0.0));
   const gaze_trajectory_t tf = far.trajectory();
   EXPECT_TRUE(throws_error(GAZE_ERROR_INVALID_ARGUMENT, {"key range"}, [&] { gaze::swept_volume(hand, grid, tf, SweptVolumeRequest{}); }));
}

} // namespace
