#include "core/hand/swept_volume.h"

#include "core/common/error.h"
#include "core/common/grasp_check.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace gaze {

namespace {

constexpr long kMaxKey = 65535;  ///< OctoMap's key range at depth 16: [0, 2 · 32768)

std::string text(double v) {
   char buffer[64];
   std::snprintf(buffer, sizeof buffer, "%.17g", v);
   return buffer;
}

// ---- Sampling -----------------------------------------------------------------------------------

uint64_t step_count(double travel, double max_step) {
   // The tolerance keeps an exact multiple (10 voxels of travel → 10 steps) from rounding up.
   const double steps = std::ceil(travel / max_step - 1e-9);
   if (!(steps < static_cast<double>(kMaxSweepSamples)))
      fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: a trajectory segment needs " + text(steps) +
                                            " samples (more than " + std::to_string(kMaxSweepSamples) + ")");
   return std::max<uint64_t>(1, static_cast<uint64_t>(steps));
}

void fk_primitives(const HandModel &hand, const Eigen::Isometry3d &wrist, const double *joints,
                   std::vector<Eigen::Isometry3d> &poses, std::vector<PosedPrimitive> &out) {
   hand.link_poses(wrist, joints, poses.data());
   const auto &links = hand.links();
   for (size_t i = 0; i < links.size(); ++i)
      for (const LinkPrimitive &p : links[i].collision)
         out.push_back(PosedPrimitive::make(p.shape, static_cast<uint32_t>(i), HandModel::primitive_pose(poses[i], p), p.size));
}

void attached_primitives(const gaze_waypoint_t &w, std::vector<PosedPrimitive> &out) {
   for (uint32_t k = 0; k < w.primitive_count; ++k) {
      const gaze_primitive_t &p = w.primitives[k];
      out.push_back(PosedPrimitive::make(p.shape, p.link, to_isometry(p.pose), p.size));
   }
}

void waypoint_primitives(const HandModel &hand, const gaze_waypoint_t &w, std::vector<Eigen::Isometry3d> &poses,
                         std::vector<PosedPrimitive> &out) {
   if (w.primitive_count > 0) attached_primitives(w, out);
   else fk_primitives(hand, to_isometry(w.wrist), w.joints, poses, out);
}

Eigen::Quaterniond quaternion_of(const PosedPrimitive &p) {
   Eigen::Matrix3d r;
   for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = p.rotation[3 * i + j];
   return Eigen::Quaterniond(r);
}

// ---- Row scans ----------------------------------------------------------------------------------
// A row is the line of voxel centres (x, y, z) with y, z fixed. Per row and primitive: an analytic x
// interval of the primitive grown by eps, which holds every centre contains() accepts (eps dwarfs the
// rounding); then, from each end inwards, contains() on each voxel until one lies inside with a margin
// of eps. Two such voxels bound a run that is inside too, without testing: the primitive shrunk by eps
// is convex and contains both, so it contains every centre between them, and those pass contains()
// with room to spare. So the result is exactly {centres : contains()}, and costs an interval and a few
// tests per row.

struct Interval {
   double lo = std::numeric_limits<double>::infinity();
   double hi = -std::numeric_limits<double>::infinity();
   bool empty() const noexcept { return !(lo <= hi); }
   void hull(double a, double b) noexcept {
      lo = std::min(lo, a);
      hi = std::max(hi, b);
   }
};

/// Row ∩ ball of `radius`, given q = dy² + dz² of the row from the centre.
inline void ball_row(double cx, double q, double radius_squared, Interval &out) noexcept {
   const double s = radius_squared - q;
   if (s < 0.0) return;
   const double w = std::sqrt(s);
   out.hull(cx - w, cx + w);
}

/// The world axis along which a primitive's rows run: its long direction, so that it has the fewest
/// rows (a vertical capsule gets vertical rows).
inline int row_axis(const PosedPrimitive &p) noexcept {
   int local = 2;  // a capsule's axis
   if (p.shape == GAZE_PRIMITIVE_SPHERE) return 0;
   if (p.shape == GAZE_PRIMITIVE_BOX) local = p.size[0] >= p.size[1] ? (p.size[0] >= p.size[2] ? 0 : 2) : (p.size[1] >= p.size[2] ? 1 : 2);
   int best = 0;
   for (int c = 1; c < 3; ++c)
      if (std::fabs(p.rotation[3 * c + local]) > std::fabs(p.rotation[3 * best + local])) best = c;
   return best;
}

/// What a row scan needs of a primitive, taken once. Rows run along world axis `axis`; the
/// intervals are computed on `q`, the primitive with the world axes renamed (axis, axis + 1,
/// axis + 2 mod 3 → x, y, z), membership on the original `p`.
struct RowShape {
   const PosedPrimitive *p = nullptr;
   PosedPrimitive q;
   int axis = 0;
   double outer_squared = 0.0;  ///< (r + eps)²: sphere, capsule
   double inner_squared = -1.0; ///< (r − eps)², or −1 when r ≤ eps: the certain-inside threshold
   double eps = 0.0;
   // Capsule: the quadratic a s² + 2 b s + c of the squared offset from the axis along the row.
   double a = 0.0, inverse_a = 0.0, inverse_ax = 0.0;
   bool well_conditioned = false;  ///< a > 1e-6: s = (−b ± √disc) / a; else the near-parallel bound
   double parallel_squared = 0.0;  ///< (r + eps + h·√a)²: the near-parallel bound
   // Capsule slices: r + eps, 1 / az, √(ay² + az²) and the optimal offset d* of slice().
   double outer_radius = 0.0, inverse_az = 0.0, slice_norm = 0.0, d_star = 0.0;

   RowShape(const PosedPrimitive &primitive, int row_axis, double epsilon) noexcept
       : p(&primitive), q(primitive), axis(row_axis), eps(epsilon) {
      for (int i = 0; i < 3; ++i) {
         const int w = (axis + i) % 3;
         q.centre[i] = primitive.centre[w];
         for (int j = 0; j < 3; ++j) q.rotation[3 * i + j] = primitive.rotation[3 * w + j];
      }
      const double r = primitive.size[0];
      outer_squared = (r + eps) * (r + eps);
      inner_squared = r > eps ? (r - eps) * (r - eps) : -1.0;
      if (primitive.shape == GAZE_PRIMITIVE_CAPSULE) {
         const double ax = q.rotation[2], ay = q.rotation[5], az = q.rotation[8];
         a = ay * ay + az * az;
         well_conditioned = a > 1e-6;
         inverse_a = well_conditioned ? 1.0 / a : 0.0;
         inverse_ax = ax != 0.0 ? 1.0 / ax : 0.0;
         const double grown = r + eps + primitive.size[1] * std::sqrt(a);
         parallel_squared = grown * grown;
         outer_radius = r + eps;
         inverse_az = az != 0.0 ? 1.0 / az : 0.0;
         slice_norm = std::sqrt(a);  // √(ay² + az²)
         d_star = slice_norm > 0.0 ? outer_radius * ay * (az > 0 ? 1.0 : -1.0) / slice_norm : 0.0;
      }
   }

   /// The renamed-y range of the grown primitive's slice at renamed height z (false: empty).
   bool slice(double z, double &lo, double &hi) const noexcept {
      const double dz = z - q.centre[2];
      switch (q.shape) {
      case GAZE_PRIMITIVE_SPHERE: {
         const double s = outer_squared - dz * dz;
         if (s < 0.0) return false;
         const double w = std::sqrt(s);
         lo = q.centre[1] - w;
         hi = q.centre[1] + w;
         return true;
      }
      case GAZE_PRIMITIVE_CAPSULE: {
         // The slice is the union over axis points P(t), |t| ≤ h, within r of the plane, of discs
         // of radius √(r² − d(t)²) about them, d(t) = P_z(t) − z. Its largest y maximises the
         // concave g(t) = P_y(t) + √(r² − d(t)²): at d* = r·ay·sign(az) / √(ay² + az²), clamped to
         // the feasible t; the smallest likewise with −ay. With r grown by eps, rounding never cuts
         // a row that meets the capsule.
         const double ay = q.rotation[5], az = q.rotation[8], h = q.size[1];
         const double d0 = -dz;  // d(t) = d0 + t·az
         double t0 = -h, t1 = h;
         if (az != 0.0) {
            double a0 = (-outer_radius - d0) * inverse_az, a1 = (outer_radius - d0) * inverse_az;
            if (a0 > a1) std::swap(a0, a1);
            t0 = std::max(t0, a0);
            t1 = std::min(t1, a1);
            if (t0 > t1) return false;
         } else if (std::fabs(d0) > outer_radius) {
            return false;
         }
         const auto extreme = [&](double slope, double best_d) {  // max over t of slope·t + √(r² − d(t)²)
            double t;
            if (slice_norm == 0.0) t = 0.0;                      // the axis is along x: d constant
            else if (az == 0.0) t = slope > 0 ? t1 : t0;         // d constant: the linear part decides
            else t = (best_d - d0) * inverse_az;
            t = std::clamp(t, t0, t1);
            const double d = d0 + t * az;
            return slope * t + std::sqrt(std::max(outer_squared - d * d, 0.0));
         };
         hi = q.centre[1] + extreme(ay, d_star);
         lo = q.centre[1] - extreme(-ay, -d_star);
         return true;
      }
      default: {
         const double w = q.half_width(1) + eps;
         lo = q.centre[1] - w;
         hi = q.centre[1] + w;
         return true;
      }
      }
   }

   /// 2: inside with a margin of eps; 1: inside (contains()); 0: outside. World coordinates.
   int classify(double x, double y, double z) const noexcept {
      if (p->shape != GAZE_PRIMITIVE_BOX) {
         const double d = p->core_distance_squared(x, y, z);
         return d <= inner_squared ? 2 : (d <= p->radius_squared ? 1 : 0);
      }
      int result = 2;
      for (int i = 0; i < 3; ++i) {
         const double l = std::fabs(p->box_coordinate(i, x, y, z));
         if (l > p->size[i]) return 0;
         if (l > p->size[i] - eps) result = 1;
      }
      return result;
   }

   /// The grown sphere's or box's interval on the row (y, z) of the renamed frame, in renamed x
   /// (capsules go through rows()).
   Interval row(double y, double z) const noexcept {
      return q.shape == GAZE_PRIMITIVE_SPHERE ? sphere_row(y, z) : box_row(y, z);
   }

   /// The grown primitive's intervals on the rows y[0..count) at height z (renamed frame): lo > hi
   /// marks an empty row. Branch-free for spheres and capsules, so the square roots of consecutive
   /// rows overlap in the pipeline (and vectorise); per row for boxes.
   /// @note A capsule's rows run along its dominant axis (row_axis()), so |ax| ≥ 1/√3.
   void rows(const double *y, int count, double z, double *lo, double *hi) const noexcept {
      constexpr double inf = std::numeric_limits<double>::infinity();
      if (q.shape == GAZE_PRIMITIVE_SPHERE) {
         const double dz = z - q.centre[2], base = outer_squared - dz * dz, cx = q.centre[0];
         for (int i = 0; i < count; ++i) {
            const double dy = y[i] - q.centre[1], s = base - dy * dy;
            const double w = std::sqrt(std::max(s, 0.0));
            lo[i] = s >= 0.0 ? cx - w : inf;
            hi[i] = s >= 0.0 ? cx + w : -inf;
         }
         return;
      }
      if (q.shape == GAZE_PRIMITIVE_CAPSULE && well_conditioned) {
         // The infinite cylinder's interval clipped to the slab, hulled with both end balls (each
         // lies inside the capsule, so adding it never widens the interval beyond the capsule's).
         const double ax = q.rotation[2], ay = q.rotation[5], az = q.rotation[8], h = q.size[1], cx = q.centre[0];
         const double dz = z - q.centre[2];
         const double e0x = cx - h * ax, e1x = cx + h * ax;  // end points' x; their y, z offsets below
         for (int i = 0; i < count; ++i) {
            const double dy = y[i] - q.centre[1];
            const double t0 = dy * ay + dz * az;
            const double wx = -t0 * ax, wy = dy - t0 * ay, wz = dz - t0 * az;
            const double c = wx * wx + wy * wy + wz * wz - outer_squared;
            const double disc = wx * wx - a * c;
            const double root = std::sqrt(std::max(disc, 0.0));
            const double s0 = (-wx - root) * inverse_a, s1 = (-wx + root) * inverse_a;
            const double l0 = (-h - t0) * inverse_ax, l1 = (h - t0) * inverse_ax;
            const double cyl_lo = std::max(s0, std::min(l0, l1)), cyl_hi = std::min(s1, std::max(l0, l1));
            const bool cyl = disc >= 0.0 && cyl_lo <= cyl_hi;
            const double y0 = dy + h * ay, z0 = dz + h * az, y1 = dy - h * ay, z1 = dz - h * az;
            const double b0 = outer_squared - y0 * y0 - z0 * z0, b1 = outer_squared - y1 * y1 - z1 * z1;
            const double r0 = std::sqrt(std::max(b0, 0.0)), r1 = std::sqrt(std::max(b1, 0.0));
            double low = cyl ? cx + cyl_lo : inf, high = cyl ? cx + cyl_hi : -inf;
            low = std::min(low, b0 >= 0.0 ? e0x - r0 : inf);
            high = std::max(high, b0 >= 0.0 ? e0x + r0 : -inf);
            low = std::min(low, b1 >= 0.0 ? e1x - r1 : inf);
            high = std::max(high, b1 >= 0.0 ? e1x + r1 : -inf);
            lo[i] = low;
            hi[i] = high;
         }
         return;
      }
      if (q.shape == GAZE_PRIMITIVE_CAPSULE && !well_conditioned) {
         // Rows (nearly) parallel to the axis, a ≤ 1e-6: the capsule lies inside the capsule with
         // its axis exactly along renamed x and its radius grown by h·√a (how far the true axis
         // strays from that line over the segment); a row meets that one where it meets the ball of
         // the row's offset, stretched along the segment.
         const double cx = q.centre[0], h = q.size[1];
         const double dz = z - q.centre[2];
         for (int i = 0; i < count; ++i) {
            const double dy = y[i] - q.centre[1];
            const double s = parallel_squared - dy * dy - dz * dz;
            const double w = std::sqrt(std::max(s, 0.0));
            lo[i] = s >= 0.0 ? cx - h - w : inf;
            hi[i] = s >= 0.0 ? cx + h + w : -inf;
         }
         return;
      }
      for (int i = 0; i < count; ++i) {
         const Interval in = row(y[i], z);
         lo[i] = in.lo;
         hi[i] = in.hi;
      }
   }

private:
   Interval sphere_row(double y, double z) const noexcept {
      Interval out;
      const double dy = y - q.centre[1], dz = z - q.centre[2];
      ball_row(q.centre[0], dy * dy + dz * dz, outer_squared, out);
      return out;
   }

   Interval box_row(double y, double z) const noexcept {
      Interval out;
      const double dy = y - q.centre[1], dz = z - q.centre[2];
      const double reach = q.half_width(0) + eps;
      double s0 = -reach, s1 = reach;
      for (int i = 0; i < 3; ++i) {
         const double e = q.size[i] + eps;
         const double g = q.axis(i, 0);
         const double l0 = dy * q.axis(i, 1) + dz * q.axis(i, 2);
         if (std::fabs(g) > 1e-12) {
            double a0 = (-e - l0) / g, a1 = (e - l0) / g;
            if (a0 > a1) std::swap(a0, a1);
            s0 = std::max(s0, a0);
            s1 = std::min(s1, a1);
         } else if (std::fabs(l0) > e) {
            return out;
         }
      }
      if (s0 <= s1) {
         out.lo = q.centre[0] + s0;
         out.hi = q.centre[0] + s1;
      }
      return out;
   }
};

// ---- Bit rows -----------------------------------------------------------------------------------

inline void set_bit(uint64_t *row, long i) noexcept { row[i >> 6] |= uint64_t{1} << (i & 63); }

inline void set_run(uint64_t *row, long i0, long i1) noexcept {
   const long w0 = i0 >> 6, w1 = i1 >> 6;
   const uint64_t first = ~uint64_t{0} << (i0 & 63);
   const uint64_t last = ~uint64_t{0} >> (63 - (i1 & 63));
   if (w0 == w1) {
      row[w0] |= first & last;
      return;
   }
   row[w0] |= first;
   for (long w = w0 + 1; w < w1; ++w) row[w] = ~uint64_t{0};
   row[w1] |= last;
}

/// The first index in [i, j] whose bit is clear, or j + 1.
inline long next_clear(const uint64_t *row, long i, long j) noexcept {
   if (i > j) return j + 1;
   long w = i >> 6;
   uint64_t word = ~row[w] & (~uint64_t{0} << (i & 63));
   const long last = j >> 6;
   while (!word) {
      if (++w > last) return j + 1;
      word = ~row[w];
   }
   const long k = (w << 6) + __builtin_ctzll(word);
   return k <= j ? k : j + 1;
}

/// The last index in [j, i] (j ≤ i) whose bit is clear, or j − 1.
inline long previous_clear(const uint64_t *row, long i, long j) noexcept {
   if (i < j) return j - 1;
   long w = i >> 6;
   uint64_t word = ~row[w] & (~uint64_t{0} >> (63 - (i & 63)));
   const long first = j >> 6;
   while (!word) {
      if (--w < first) return j - 1;
      word = ~row[w];
   }
   const long k = (w << 6) + 63 - __builtin_clzll(word);
   return k >= j ? k : j - 1;
}

/// Clears bits i0..i1, returning how many were set.
inline uint64_t clear_run(uint64_t *row, long i0, long i1) noexcept {
   const long w0 = i0 >> 6, w1 = i1 >> 6;
   uint64_t cleared = 0;
   for (long w = w0; w <= w1; ++w) {
      uint64_t mask = ~uint64_t{0};
      if (w == w0) mask &= ~uint64_t{0} << (i0 & 63);
      if (w == w1) mask &= ~uint64_t{0} >> (63 - (i1 & 63));
      cleared += static_cast<uint64_t>(__builtin_popcountll(row[w] & mask));
      row[w] &= ~mask;
   }
   return cleared;
}

struct KeyBox {
   long lo[3], hi[3];
};

/// Rows whose intervals are computed together.
constexpr int kRowChunk = 32;

/// The keys of the voxels whose centres may lie in [centre − half, centre + half] (widened by eps).
KeyBox key_box(const DenseGrid &grid, const double centre[3], const double half[3], double eps) {
   KeyBox b;
   for (int c = 0; c < 3; ++c) {
      b.lo[c] = grid.key_of(centre[c] - half[c] - eps);
      b.hi[c] = grid.key_of(centre[c] + half[c] + eps);
      if (b.lo[c] < 0 || b.hi[c] > kMaxKey)
         fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: the swept volume leaves the map's key range (coordinate " +
                                               text(b.lo[c] < 0 ? centre[c] - half[c] : centre[c] + half[c]) + ")");
   }
   return b;
}

/// The Λ_c voxels of one z layer and their collision terms.
struct Layer {
   CollisionAccumulator collision;
   std::vector<VoxelKey> voxels;
   uint64_t outside = 0;
};

/// CollisionAccumulator::add() of one voxel, memoised by the stored float: a map holds few distinct
/// values (the clamps, unknown), and replaying add()'s result with merge() gives the same sums bit
/// for bit (each field adds the same term to the same running total).
class CollisionMemo {
public:
   CollisionMemo(const SensorLogOdds &sensor, const CollisionTerms &terms) noexcept : sensor_(sensor), terms_(terms) {}

   void add(float stored, CollisionAccumulator &to) noexcept {
      uint32_t bits;
      std::memcpy(&bits, &stored, sizeof bits);
      Slot &slot = slots_[(bits * 0x9E3779B1u) >> (32 - kSlotBits)];
      if (!slot.valid || slot.bits != bits) {
         slot.valid = true;
         slot.bits = bits;
         slot.one = CollisionAccumulator{};
         slot.one.add(stored, sensor_, terms_);
      }
      to.merge(slot.one);
   }

private:
   static constexpr int kSlotBits = 6;
   struct Slot {
      bool valid = false;
      uint32_t bits = 0;
      CollisionAccumulator one;
   };
   const SensorLogOdds &sensor_;
   const CollisionTerms &terms_;
   std::array<Slot, size_t{1} << kSlotBits> slots_{};
};

/// A bitset over the sweep's key box with rows along one world axis A: axes renamed (A, A + 1,
/// A + 2 mod 3) → (0, 1, 2); rows of whole words along renamed 0, then renamed 1, then renamed 2.
struct SweepBits {
   long lo[3] = {0, 0, 0};
   long n[3] = {0, 0, 0};
   long words = 0;  ///< per row
   uint64_t *data = nullptr;

   SweepBits() = default;
   /// The layout for rows along world axis `axis` over the world key box `box`.
   SweepBits(const KeyBox &box, int axis) noexcept {
      for (int i = 0; i < 3; ++i) {
         const int w = (axis + i) % 3;
         lo[i] = box.lo[w];
         n[i] = box.hi[w] - box.lo[w] + 1;
      }
      words = (n[0] + 63) / 64;
   }
   size_t word_count() const noexcept { return static_cast<size_t>(words * n[1] * n[2]); }
   uint64_t *row(long k1, long k2) const noexcept { return data + ((k2 - lo[2]) * n[1] + (k1 - lo[1])) * words; }
};
} // namespace

PosedPrimitive contact_ball(const gaze_contact_t &contact, double radius) noexcept {
   Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
   pose.translation() = Eigen::Vector3d(contact.position.x, contact.position.y, contact.position.z);
   const double size[3] = {radius, 0.0, 0.0};
   return PosedPrimitive::make(GAZE_PRIMITIVE_SPHERE, contact.link, pose, size);
}

void check_swept_volume_request(const HandModel &hand, const gaze_trajectory_t &trajectory, const SweptVolumeRequest &request) {
   if (request.contact_count > 0 && !request.contacts)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: contacts is NULL with a count");
   if (request.contact_count > UINT32_MAX) fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: too many contacts");
   gaze_grasp_t grasp{};
   grasp.trajectory = trajectory;
   grasp.contacts = request.contacts;
   grasp.contact_count = static_cast<uint32_t>(request.contact_count);
   check_grasp(grasp, "swept_volume");
   for (uint32_t i = 0; i < trajectory.waypoint_count; ++i) {
      const gaze_waypoint_t &w = trajectory.waypoints[i];
      if (w.primitive_count == 0) hand.check_joints(w.joints, w.joint_count, "swept_volume: waypoint " + std::to_string(i));
   }
   for (size_t i = 0; i < request.contact_count; ++i)
      if (request.contacts[i].link >= hand.link_count())
         fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: contact " + std::to_string(i) + ": link " +
                                               std::to_string(request.contacts[i].link) + " is not a link of the hand (" +
                                               std::to_string(hand.link_count()) + " links)");
   if (!std::isfinite(request.contact_radius) || request.contact_radius < 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: contact_radius " + text(request.contact_radius) + " must be finite and ≥ 0");
   if (!std::isfinite(request.max_step) || request.max_step < 0)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: max_step " + text(request.max_step) + " must be finite and ≥ 0");
   check_collision_parameters(request.collision, "swept_volume: collision");
}

SweepSamples sample_trajectory(const HandModel &hand, const gaze_trajectory_t &trajectory, double max_step) {
   if (!(max_step > 0.0)) fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: max_step must be > 0");
   SweepSamples out;
   out.offsets.push_back(0);
   std::vector<Eigen::Isometry3d> poses(hand.link_count());
   std::vector<double> joints(hand.joint_count());
   std::vector<PosedPrimitive> pa, pb;
   uint64_t total = 0;
   const auto close_sample = [&] { out.offsets.push_back(out.primitives.size()); };
   for (uint32_t i = 0; i + 1 < trajectory.waypoint_count; ++i) {
      const gaze_waypoint_t &a = trajectory.waypoints[i], &b = trajectory.waypoints[i + 1];
      const Eigen::Isometry3d wa = to_isometry(a.wrist), wb = to_isometry(b.wrist);
      if (a.primitive_count == 0 && b.primitive_count == 0) {
         // Joint space: wrist lerp + slerp, joints linear; FK at every sample.
         const uint64_t steps = step_count(hand.travel_bound(wa, a.joints, wb, b.joints), max_step);
         if ((total += steps) > kMaxSweepSamples) break;
         const Eigen::Quaterniond qa(wa.linear()), qb(wb.linear());
         for (uint64_t k = 0; k < steps; ++k) {
            const double t = static_cast<double>(k) / static_cast<double>(steps);
            Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
            w.translation() = k == 0 ? wa.translation() : Eigen::Vector3d((1 - t) * wa.translation() + t * wb.translation());
            w.linear() = k == 0 ? wa.linear() : qa.slerp(t, qb).toRotationMatrix();
            for (size_t j = 0; j < joints.size(); ++j) joints[j] = (1 - t) * a.joints[j] + t * b.joints[j];
            fk_primitives(hand, w, joints.data(), poses, out.primitives);
            close_sample();
         }
         continue;
      }
      // Primitive space: both ends' primitives (given or by FK), poses interpolated.
      pa.clear();
      pb.clear();
      waypoint_primitives(hand, a, poses, pa);
      waypoint_primitives(hand, b, poses, pb);
      const std::string at = "swept_volume: waypoints " + std::to_string(i) + " and " + std::to_string(i + 1);
      if (pa.size() != pb.size())
         fail(GAZE_ERROR_INVALID_ARGUMENT, at + " have " + std::to_string(pa.size()) + " and " + std::to_string(pb.size()) +
                                               " primitives: interpolation needs the same primitives at both ends");
      std::vector<Eigen::Quaterniond> qa(pa.size()), qb(pb.size());
      double travel = 0.0;
      for (size_t k = 0; k < pa.size(); ++k) {
         if (pa[k].shape != pb[k].shape || pa[k].link != pb[k].link || pa[k].size[0] != pb[k].size[0] ||
             pa[k].size[1] != pb[k].size[1] || pa[k].size[2] != pb[k].size[2])
            fail(GAZE_ERROR_INVALID_ARGUMENT, at + ": primitive " + std::to_string(k) +
                                                  " differs in shape, link or size: interpolation needs the same primitives");
         qa[k] = quaternion_of(pa[k]);
         qb[k] = quaternion_of(pb[k]);
         const Eigen::Quaterniond d = qa[k].conjugate() * qb[k];
         const double angle = 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
         const double shift = (Eigen::Vector3d(pa[k].centre) - Eigen::Vector3d(pb[k].centre)).norm();
         travel = std::max(travel, shift + angle * pa[k].extent());
      }
      const uint64_t steps = step_count(travel, max_step);
      if ((total += steps) > kMaxSweepSamples) break;
      for (uint64_t s = 0; s < steps; ++s) {
         const double t = static_cast<double>(s) / static_cast<double>(steps);
         for (size_t k = 0; k < pa.size(); ++k) {
            if (s == 0) {
               out.primitives.push_back(pa[k]);
               continue;
            }
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            for (int c = 0; c < 3; ++c) pose.translation()[c] = (1 - t) * pa[k].centre[c] + t * pb[k].centre[c];
            pose.linear() = qa[k].slerp(t, qb[k]).toRotationMatrix();
            out.primitives.push_back(PosedPrimitive::make(pa[k].shape, pa[k].link, pose, pa[k].size));
         }
         close_sample();
      }
   }
   if (total + 1 > kMaxSweepSamples)
      fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: the trajectory expands to more than " +
                                            std::to_string(kMaxSweepSamples) + " samples");
   waypoint_primitives(hand, trajectory.waypoints[trajectory.waypoint_count - 1], poses, out.primitives);
   close_sample();
   return out;
}

SweptVolume swept_volume(const HandModel &hand, const DenseGrid &grid, const gaze_trajectory_t &trajectory,
                         const SweptVolumeRequest &request) {
   check_swept_volume_request(hand, trajectory, request);
   if (!(grid.resolution() > 0.0)) fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: the dense grid is empty");
   const double step = request.max_step > 0.0 ? request.max_step : grid.resolution();
   return swept_volume(grid, sample_trajectory(hand, trajectory, step), request);
}

SweptVolume swept_volume(const DenseGrid &grid, const SweepSamples &samples, const SweptVolumeRequest &request) {
   const CollisionTerms terms(request.collision);
   const SensorLogOdds &sensor = request.sensor;
   const double eps = sweep_epsilon(grid.resolution());
   SweptVolume result;
   result.sample_count = samples.sample_count();
   const std::vector<PosedPrimitive> &prims = samples.primitives;
   if (prims.empty()) return result;

   // Key boxes of the primitives (renamed to each one's row frame) and of their union.
   std::vector<RowShape> shapes;
   std::vector<KeyBox> boxes;  // renamed: index i is world axis (axis + i) % 3
   shapes.reserve(prims.size());
   boxes.reserve(prims.size());
   KeyBox all{{kMaxKey, kMaxKey, kMaxKey}, {0, 0, 0}};
   for (const PosedPrimitive &p : prims) {
      const double half[3] = {p.half_width(0), p.half_width(1), p.half_width(2)};
      const KeyBox world = key_box(grid, p.centre, half, eps);
      shapes.emplace_back(p, row_axis(p), eps);
      KeyBox renamed;
      for (int i = 0; i < 3; ++i) {
         const int w = (shapes.back().axis + i) % 3;
         renamed.lo[i] = world.lo[w];
         renamed.hi[i] = world.hi[w];
         all.lo[i] = std::min(all.lo[i], world.lo[i]);
         all.hi[i] = std::max(all.hi[i], world.hi[i]);
      }
      boxes.push_back(renamed);
   }
   // floor(x / resolution) + offset as DenseGrid::key_of, without the libm call; and the first and
   // last keys whose voxel centres lie at or above / at or below x. Row candidates only: contains()
   // decides membership, and the boxes bound every key. (Growing a convex primitive by eps widens
   // each row's interval by at least eps at each end, so the centres it contains lie well inside
   // the grown interval and rounding here cannot drop one.)
   const double inverse = 1.0 / grid.resolution();
   const auto key = [inverse](double coordinate) noexcept {
      const double v = std::clamp(inverse * coordinate, -1e9, 1e9);
      long k = static_cast<long>(v);
      k -= v < static_cast<double>(k);
      return k + DenseGrid::kKeyOffset;
   };
   const auto first_centre = [inverse](double coordinate) noexcept {  // ceil(x / res − ½)
      const double v = std::clamp(inverse * coordinate - 0.5, -1e9, 1e9);
      long k = static_cast<long>(v);
      k += v > static_cast<double>(k);
      return k + DenseGrid::kKeyOffset;
   };
   const auto last_centre = [inverse](double coordinate) noexcept {  // floor(x / res − ½)
      const double v = std::clamp(inverse * coordinate - 0.5, -1e9, 1e9);
      long k = static_cast<long>(v);
      k -= v < static_cast<double>(k);
      return k + DenseGrid::kKeyOffset;
   };

   // Marks the voxels of one primitive in the bitset of its row axis. Per row: the interval, then
   // from each end inwards contains() on each unmarked candidate until one lies inside with a margin;
   // the run between two such voxels is inside (see "Row scans"). Voxels already marked by earlier
   // samples are skipped without a test.
   const auto rasterize = [&](const RowShape &shape, const KeyBox &box, const SweepBits &bits) {
      const int axis = shape.axis;
      const long x0 = bits.lo[0];
      double world[3];  // the candidate's centre in world order
      double ys[kRowChunk], los[kRowChunk], his[kRowChunk];
      long starts[kRowChunk], ends[kRowChunk];
      int which[kRowChunk];
      for (long kc = box.lo[2]; kc <= box.hi[2]; ++kc) {
         const double zc = grid.centre_of(kc);
         world[(axis + 2) % 3] = zc;
         double y_lo, y_hi;
         if (!shape.slice(zc, y_lo, y_hi)) continue;
         const long kb_first = std::max(box.lo[1], first_centre(y_lo)), kb_last = std::min(box.hi[1], last_centre(y_hi));
         for (long chunk = kb_first; chunk <= kb_last; chunk += kRowChunk) {
            const int count = static_cast<int>(std::min<long>(kRowChunk, kb_last - chunk + 1));
            for (int r = 0; r < count; ++r) ys[r] = grid.centre_of(chunk + r);
            shape.rows(ys, count, zc, los, his);
            // Branch-free pass: keys, and whether every candidate is already marked (rows within
            // two words); only the other rows go on to the scans.
            int pending = 0;
            for (int r = 0; r < count; ++r) {
               const long a = std::max(box.lo[0], first_centre(los[r])) - x0, e = std::min(box.hi[0], last_centre(his[r])) - x0;
               const bool valid = los[r] <= his[r] && a <= e;
               const long ac = valid ? a : 0, ec = valid ? e : 0;
               const long w0 = ac >> 6, w1 = ec >> 6;
               const uint64_t *row = bits.row(chunk + r, kc);
               const uint64_t head = ~uint64_t{0} << (ac & 63), tail = ~uint64_t{0} >> (63 - (ec & 63));
               const uint64_t m0 = w0 == w1 ? head & tail : head, m1 = w0 == w1 ? 0 : tail;
               const bool covered = w1 - w0 <= 1 && ((~row[w0] & m0) | (~row[w1] & m1)) == 0;
               starts[pending] = a;
               ends[pending] = e;
               which[pending] = r;
               pending += valid && !covered;
            }
            for (int t = 0; t < pending; ++t) {
               const int r = which[t];
               const long a = starts[t], e = ends[t];
               world[(axis + 1) % 3] = ys[r];
               const auto test = [&](long i) {
                  world[axis] = grid.centre_of(i + x0);
                  return shape.classify(world[0], world[1], world[2]);
               };
               uint64_t *row = bits.row(chunk + r, kc);
               long left = -1;
               for (long i = next_clear(row, a, e); i <= e; i = next_clear(row, i + 1, e)) {
                  const int m = test(i);
                  if (m == 2) {
                     left = i;
                     break;
                  }
                  if (m == 1) set_bit(row, i);
               }
               if (left < 0) continue;
               long right = left;
               for (long i = previous_clear(row, e, left + 1); i > left; i = previous_clear(row, i - 1, left + 1)) {
                  const int m = test(i);
                  if (m == 2) {
                     right = i;
                     break;
                  }
                  if (m == 1) set_bit(row, i);
               }
               set_run(row, left, right);
            }
         }
      }
   };

   // Mark: per thread one bitset per row axis, primitives in sample order (so most voxels a sample
   // touches are already marked by the one before); then OR the x bitsets together and fold the
   // y and z ones in bit by bit.
   const SweepBits layouts[3] = {SweepBits(all, 0), SweepBits(all, 1), SweepBits(all, 2)};
   for (const SweepBits &l : layouts)
      if (static_cast<double>(l.words) * l.n[1] * l.n[2] > static_cast<double>(kMaxSweepWords))
         fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: the trajectory sweeps a box of " +
                                               text(static_cast<double>(l.n[0]) * l.n[1] * l.n[2]) + " voxels (more than " +
                                               text(kMaxSweepWords * 64.0) + ")");
   struct Local {
      std::vector<uint64_t> bits[3];
   };
   tbb::enumerable_thread_specific<Local> local;
   tbb::parallel_for(tbb::blocked_range<size_t>(0, shapes.size(), 32), [&](const tbb::blocked_range<size_t> &range) {
      Local &mine = local.local();
      for (size_t i = range.begin(); i != range.end(); ++i) {
         const int axis = shapes[i].axis;
         std::vector<uint64_t> &v = mine.bits[axis];
         if (v.empty()) v.assign(layouts[axis].word_count(), 0);
         SweepBits bits = layouts[axis];
         bits.data = v.data();
         rasterize(shapes[i], boxes[i], bits);
      }
   });
   std::vector<uint64_t> merged(layouts[0].word_count(), 0);
   SweepBits bits = layouts[0];
   bits.data = merged.data();
   for (Local &mine : local) {
      if (!mine.bits[0].empty())
         for (size_t w = 0; w < merged.size(); ++w) merged[w] |= mine.bits[0][w];
      for (int axis = 1; axis < 3; ++axis) {
         if (mine.bits[axis].empty()) continue;
         const SweepBits &from = layouts[axis];
         long k[3];
         for (long k2 = from.lo[2]; k2 < from.lo[2] + from.n[2]; ++k2)
            for (long k1 = from.lo[1]; k1 < from.lo[1] + from.n[1]; ++k1) {
               const uint64_t *row = mine.bits[axis].data() + ((k2 - from.lo[2]) * from.n[1] + (k1 - from.lo[1])) * from.words;
               k[(axis + 1) % 3] = k1;
               k[(axis + 2) % 3] = k2;
               for (long w = 0; w < from.words; ++w)
                  for (uint64_t word = row[w]; word; word &= word - 1) {
                     k[axis] = from.lo[0] + w * 64 + __builtin_ctzll(word);
                     set_bit(bits.row(k[1], k[2]), k[0] - all.lo[0]);
                  }
            }
      }
   }

   // The contact neighbourhood leaves Λ_c: balls, x-rows, every candidate tested. Contacts whose
   // ball cannot reach the sweep's box are skipped (before any key arithmetic on their position).
   for (size_t i = 0; i < request.contact_count; ++i) {
      const PosedPrimitive ball = contact_ball(request.contacts[i], request.contact_radius);
      bool reaches = true;
      for (int c = 0; c < 3; ++c)
         reaches = reaches && ball.centre[c] + request.contact_radius >= grid.centre_of(all.lo[c]) - grid.resolution() &&
                   ball.centre[c] - request.contact_radius <= grid.centre_of(all.hi[c]) + grid.resolution();
      if (!reaches) continue;
      const RowShape shape(ball, 0, eps);
      const double half[3] = {request.contact_radius, request.contact_radius, request.contact_radius};
      const KeyBox box = key_box(grid, ball.centre, half, eps);
      for (long kz = std::max(box.lo[2], all.lo[2]); kz <= std::min(box.hi[2], all.hi[2]); ++kz)
         for (long ky = std::max(box.lo[1], all.lo[1]); ky <= std::min(box.hi[1], all.hi[1]); ++ky) {
            const double y = grid.centre_of(ky), z = grid.centre_of(kz);
            const Interval in = shape.row(y, z);
            if (in.empty()) continue;
            const long a = std::max({all.lo[0], box.lo[0], key(in.lo)}), e = std::min({all.hi[0], box.hi[0], key(in.hi)});
            uint64_t *row = bits.row(ky, kz);
            for (long kx = a; kx <= e; ++kx)
               if (shape.classify(grid.centre_of(kx), y, z) > 0)
                  result.excluded_count += clear_run(row, kx - all.lo[0], kx - all.lo[0]);
         }
   }

   // Collect Λ_c and its κ terms per z layer, in key order; merged in layer order, so the sums do
   // not depend on the thread count.
   std::vector<Layer> layers(static_cast<size_t>(bits.n[2]));
   tbb::parallel_for(tbb::blocked_range<long>(0, bits.n[2]), [&](const tbb::blocked_range<long> &range) {
      CollisionMemo memo(sensor, terms);
      for (long l = range.begin(); l != range.end(); ++l) {
         Layer &out = layers[static_cast<size_t>(l)];
         const long kz = all.lo[2] + l;
         for (long ky = all.lo[1]; ky <= all.hi[1]; ++ky) {
            const uint64_t *row = bits.row(ky, kz);
            for (long w = 0; w < bits.words; ++w) {
               uint64_t word = row[w];
               while (word) {
                  const long kx = all.lo[0] + w * 64 + __builtin_ctzll(word);
                  word &= word - 1;
                  float value = kUnknownLogOdds;
                  if (grid.contains(kx, ky, kz)) value = grid.at(grid.index(kx, ky, kz));
                  else ++out.outside;
                  memo.add(value, out.collision);
                  if (request.collect_voxels)
                     out.voxels.push_back({static_cast<uint16_t>(kx), static_cast<uint16_t>(ky), static_cast<uint16_t>(kz)});
               }
            }
         }
      }
   });
   size_t total = 0;
   for (const Layer &l : layers) total += l.voxels.size();
   if (request.collect_voxels) result.voxels.reserve(total);
   for (const Layer &l : layers) {
      result.collision.merge(l.collision);
      result.outside_grid_count += l.outside;
      result.voxels.insert(result.voxels.end(), l.voxels.begin(), l.voxels.end());
   }
   return result;
}

} // namespace gaze
