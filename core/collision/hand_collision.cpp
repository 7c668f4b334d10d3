#include "core/collision/hand_collision.h"

#include "core/common/error.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace gaze {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry geometry_of(gaze_primitive_shape_t shape, const double size[3]) {
   switch (shape) {
   case GAZE_PRIMITIVE_SPHERE: return std::make_shared<fcl::Sphered>(size[0]);
   case GAZE_PRIMITIVE_CAPSULE: return std::make_shared<fcl::Capsuled>(size[0], 2.0 * size[1]);  // FCL: full length
   case GAZE_PRIMITIVE_BOX: return std::make_shared<fcl::Boxd>(2.0 * size[0], 2.0 * size[1], 2.0 * size[2]);
   default: fail(GAZE_ERROR_INVALID_ARGUMENT, "collision: unknown primitive shape " + std::to_string(shape));
   }
}

/// The deepest overlap of two posed objects, or a negative value when they do not touch.
double penetration(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b) {
   fcl::CollisionRequestd request(4, true);
   fcl::CollisionResultd result;
   if (fcl::collide(&a, &b, request, result) == 0) return -1.0;
   double deepest = 0.0;
   for (size_t i = 0; i < result.numContacts(); ++i) deepest = std::max(deepest, result.getContact(i).penetration_depth);
   return deepest;
}

struct BroadPhaseHits {
   const fcl::CollisionObjectd *primitive = nullptr;
   double deepest = -1.0;
};

bool collect_hit(fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data) {
   auto *hits = static_cast<BroadPhaseHits *>(data);
   const fcl::CollisionObjectd *other = a == hits->primitive ? b : a;
   hits->deepest = std::max(hits->deepest, penetration(*hits->primitive, *other));
   return false;  // keep going: the deepest overlap is wanted, not the first
}

void add_hit(CollisionReport &report, int link, double depth) {
   report.colliding = true;
   ++report.colliding_primitives;
   report.max_penetration = std::max(report.max_penetration, depth);
   report.total_penetration += depth;
   const auto at = std::lower_bound(report.links.begin(), report.links.end(), static_cast<uint32_t>(link));
   if (at == report.links.end() || *at != static_cast<uint32_t>(link)) report.links.insert(at, static_cast<uint32_t>(link));
}

} // namespace

struct ObstacleSet::Impl {
   Geometry shape;
   std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
   fcl::DynamicAABBTreeCollisionManagerd manager;

   void build(const std::vector<Eigen::Vector3d> &centres) {
      objects.reserve(centres.size());
      std::vector<fcl::CollisionObjectd *> raw;
      raw.reserve(centres.size());
      for (const Eigen::Vector3d &c : centres) {
         fcl::Transform3d pose = fcl::Transform3d::Identity();
         pose.translation() = c;
         objects.push_back(std::make_unique<fcl::CollisionObjectd>(shape, pose));
         raw.push_back(objects.back().get());
      }
      manager.registerObjects(raw);
      manager.setup();
   }
};

ObstacleSet::ObstacleSet() : impl_(std::make_unique<Impl>()) {}
ObstacleSet::~ObstacleSet() = default;
ObstacleSet::ObstacleSet(ObstacleSet &&) noexcept = default;
ObstacleSet &ObstacleSet::operator=(ObstacleSet &&) noexcept = default;

size_t ObstacleSet::size() const noexcept { return impl_->objects.size(); }

ObstacleSet ObstacleSet::from_points(const float *xyz, size_t count, double radius) {
   if (!(std::isfinite(radius) && radius > 0.0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "obstacle points: radius " + std::to_string(radius) + " must be finite and > 0");
   if (count > 0 && !xyz) fail(GAZE_ERROR_INVALID_ARGUMENT, "obstacle points: NULL with a count");
   std::vector<Eigen::Vector3d> centres;
   centres.reserve(count);
   for (size_t i = 0; i < count; ++i) {
      const float *p = xyz + 3 * i;
      if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) centres.emplace_back(p[0], p[1], p[2]);
   }
   ObstacleSet set;
   set.impl_->shape = std::make_shared<fcl::Sphered>(radius);
   set.impl_->build(centres);
   return set;
}

ObstacleSet ObstacleSet::from_voxels(const double *centres, size_t count, double size) {
   if (!(std::isfinite(size) && size > 0.0))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "obstacle voxels: size " + std::to_string(size) + " must be finite and > 0");
   if (count > 0 && !centres) fail(GAZE_ERROR_INVALID_ARGUMENT, "obstacle voxels: NULL with a count");
   std::vector<Eigen::Vector3d> points;
   points.reserve(count);
   for (size_t i = 0; i < count; ++i) {
      const Eigen::Vector3d c(centres[3 * i], centres[3 * i + 1], centres[3 * i + 2]);
      if (c.allFinite()) points.push_back(c);
   }
   ObstacleSet set;
   set.impl_->shape = std::make_shared<fcl::Boxd>(size, size, size);
   set.impl_->build(points);
   return set;
}

struct HandCollision::Shapes {
   struct Entry {
      int link;
      const LinkPrimitive *primitive;
      Geometry geometry;
   };
   std::vector<Entry> entries;

   /// One FCL object per primitive, posed for the link poses.
   std::vector<fcl::CollisionObjectd> posed(const std::vector<Eigen::Isometry3d> &link_poses) const {
      std::vector<fcl::CollisionObjectd> out;
      out.reserve(entries.size());
      for (const Entry &e : entries) {
         const Eigen::Isometry3d pose = HandModel::primitive_pose(link_poses[e.link], *e.primitive);
         out.emplace_back(e.geometry, fcl::Transform3d(pose.matrix()));
      }
      return out;
   }
};

HandCollision::HandCollision(const HandModel &hand) : hand_(hand), shapes_(std::make_unique<Shapes>()) {
   const auto &links = hand.links();
   for (size_t l = 0; l < links.size(); ++l)
      for (const LinkPrimitive &p : links[l].collision)
         shapes_->entries.push_back({static_cast<int>(l), &p, geometry_of(p.shape, p.size)});
   skip_.assign(links.size(), std::vector<bool>(links.size(), false));
   auto skip = [&](int a, int b) {
      if (a == b || skip_[a][b]) return;
      skip_[a][b] = skip_[b][a] = true;
      skipped_.emplace_back(std::min(a, b), std::max(a, b));
   };
   for (size_t l = 0; l < links.size(); ++l)
      if (links[l].parent >= 0) skip(static_cast<int>(l), links[l].parent);
   // Pairs touching at the zero configuration touch by design.
   const std::vector<double> zero(hand.joint_count(), 0.0);
   std::vector<Eigen::Isometry3d> poses(links.size());
   hand.link_poses(Eigen::Isometry3d::Identity(), zero.data(), poses.data());
   const std::vector<fcl::CollisionObjectd> objects = shapes_->posed(poses);
   for (size_t i = 0; i < objects.size(); ++i)
      for (size_t j = i + 1; j < objects.size(); ++j) {
         const int a = shapes_->entries[i].link, b = shapes_->entries[j].link;
         if (a != b && !skip_[a][b] && penetration(objects[i], objects[j]) >= 0.0) skip(a, b);
      }
   std::sort(skipped_.begin(), skipped_.end());
}

HandCollision::~HandCollision() = default;

CollisionReport HandCollision::self_collision(const Eigen::Isometry3d &wrist, const double *joints) const {
   std::vector<Eigen::Isometry3d> poses(hand_.link_count());
   hand_.link_poses(wrist, joints, poses.data());
   const std::vector<fcl::CollisionObjectd> objects = shapes_->posed(poses);
   std::vector<double> deepest(objects.size(), -1.0);
   for (size_t i = 0; i < objects.size(); ++i)
      for (size_t j = i + 1; j < objects.size(); ++j) {
         const int a = shapes_->entries[i].link, b = shapes_->entries[j].link;
         if (a == b || skip_[a][b]) continue;
         const double d = penetration(objects[i], objects[j]);
         deepest[i] = std::max(deepest[i], d);
         deepest[j] = std::max(deepest[j], d);
      }
   CollisionReport report;
   for (size_t i = 0; i < objects.size(); ++i)
      if (deepest[i] >= 0.0) add_hit(report, shapes_->entries[i].link, deepest[i]);
   return report;
}

CollisionReport HandCollision::against(const ObstacleSet &obstacles, const Eigen::Isometry3d &wrist, const double *joints) const {
   CollisionReport report;
   if (obstacles.empty()) return report;
   std::vector<Eigen::Isometry3d> poses(hand_.link_count());
   hand_.link_poses(wrist, joints, poses.data());
   std::vector<fcl::CollisionObjectd> objects = shapes_->posed(poses);
   for (size_t i = 0; i < objects.size(); ++i) {
      objects[i].computeAABB();
      BroadPhaseHits hits{&objects[i], -1.0};
      obstacles.impl().manager.collide(&objects[i], &hits, &collect_hit);
      if (hits.deepest >= 0.0) add_hit(report, shapes_->entries[i].link, hits.deepest);
   }
   return report;
}

CollisionReport HandCollision::along(const ObstacleSet &obstacles, const std::vector<Eigen::Isometry3d> &wrists,
                                     const std::vector<std::vector<double>> &joints, double step, int *first_hit) const {
   if (first_hit) *first_hit = -1;
   if (wrists.size() != joints.size()) fail(GAZE_ERROR_INVALID_ARGUMENT, "collision along a trajectory: wrists and joints differ in count");
   if (!(std::isfinite(step) && step > 0.0)) fail(GAZE_ERROR_INVALID_ARGUMENT, "collision along a trajectory: step must be > 0");
   for (const std::vector<double> &q : joints)
      if (q.size() != hand_.joint_count())
         fail(GAZE_ERROR_INVALID_ARGUMENT, "collision along a trajectory: a waypoint has " + std::to_string(q.size()) +
                                               " joints, the hand " + std::to_string(hand_.joint_count()));
   CollisionReport worst;
   auto take = [&](const CollisionReport &r, int segment) {
      if (!r.colliding) return;
      if (first_hit && *first_hit < 0) *first_hit = segment;
      worst.colliding = true;
      worst.colliding_primitives = std::max(worst.colliding_primitives, r.colliding_primitives);
      worst.max_penetration = std::max(worst.max_penetration, r.max_penetration);
      worst.total_penetration = std::max(worst.total_penetration, r.total_penetration);
      for (uint32_t link : r.links) {
         const auto at = std::lower_bound(worst.links.begin(), worst.links.end(), link);
         if (at == worst.links.end() || *at != link) worst.links.insert(at, link);
      }
   };
   if (wrists.empty()) return worst;
   take(against(obstacles, wrists[0], joints[0].data()), 0);
   std::vector<double> q(hand_.joint_count());
   for (size_t s = 0; s + 1 < wrists.size(); ++s) {
      const double bound = hand_.travel_bound(wrists[s], joints[s].data(), wrists[s + 1], joints[s + 1].data());
      const int steps = std::max(1, static_cast<int>(std::ceil(std::min(bound / step, 1e4))));
      const Eigen::Quaterniond qa(wrists[s].rotation()), qb(wrists[s + 1].rotation());
      for (int i = 1; i <= steps; ++i) {
         const double t = static_cast<double>(i) / steps;
         Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
         wrist.linear() = qa.slerp(t, qb).toRotationMatrix();
         wrist.translation() = (1.0 - t) * wrists[s].translation() + t * wrists[s + 1].translation();
         for (size_t j = 0; j < q.size(); ++j) q[j] = (1.0 - t) * joints[s][j] + t * joints[s + 1][j];
         take(against(obstacles, wrist, q.data()), static_cast<int>(s));
      }
   }
   return worst;
}

} // namespace gaze
