#pragma once
/// @file swept_volume.h
/// @brief Λ_c of a reach-to-grasp trajectory (SPEC.md Alg. 4): the voxels touched by the hand's
/// collision primitives along τ, minus those within a radius of the final contacts; and its collision
/// estimate κ / p_collision (Eqs. 15–16) under both collision models (SPEC.md gap 8).
///
/// Rules (docs/hand-and-swept-volume.md):
/// - **Sampling.** Between consecutive waypoints the wrist position moves linearly, its orientation
///   by slerp (shorter arc) and the actuated joints linearly; each segment is cut into the fewest
///   equal sub-steps such that no primitive point travels more than `max_step` (default: one voxel
///   edge) per sub-step, by HandModel::travel_bound(). A waypoint that carries its own primitives is
///   used as given; a segment with such a waypoint at either end interpolates the primitives' poses
///   (centre linearly, orientation by slerp) and the two ends must list the same primitives.
/// - **Membership.** A voxel is touched when its centre lies inside a primitive at some sample
///   (PosedPrimitive::contains; boundary included, no inflation).
/// - **Contacts.** A touched voxel is removed when its centre lies within `contact_radius` of the
///   position of any contact (positions are those of the last waypoint, as gaze_contact_t gives
///   them).
/// - **Outside the dense grid.** Swept voxels outside the grid (the workspace mirror) are kept in
///   Λ_c and count as unknown (p = 0.5): nothing outside the mirror was integrated, so it is
///   unobserved. `outside_grid_count` reports how many.

#include "core/hand/hand_model.h"
#include "core/hand/posed_primitive.h"
#include "core/mapping/dense_grid.h"
#include "core/world/occupancy_math.h"

#include <gaze/types.h>

#include <cstdint>
#include <vector>

namespace gaze {

/// @brief Most samples one trajectory may expand to (a guard against absurd trajectories).
inline constexpr uint64_t kMaxSweepSamples = 1000000;

/// @brief Largest bitset (64-bit words) over the key box a sweep may need: 2³¹ voxels, a 3 m cube
/// at 2.5 mm (a guard against absurd trajectories; each thread holds one).
inline constexpr uint64_t kMaxSweepWords = uint64_t{1} << 25;

/// @brief How far bounding boxes and the analytic row intervals are widened (and the certain-inside
/// intervals narrowed) so that rounding never decides membership: contains() alone does.
inline double sweep_epsilon(double resolution) noexcept { return 1e-5 * resolution; }

/// @brief Options of a swept-volume query.
struct SweptVolumeRequest {
   const gaze_contact_t *contacts = nullptr;  ///< borrowed for the call; may be NULL with count 0
   size_t contact_count = 0;
   double contact_radius = kDefaultContactRadius;  ///< metres, ≥ 0
   double max_step = 0.0;            ///< largest travel of a primitive point per sample, metres; 0: the voxel edge
   CollisionParameters collision;    ///< p_free, p_unknown of the classified model; `model` picks kappa()
   SensorLogOdds sensor;             ///< its occupancy threshold classifies voxels
   bool collect_voxels = true;       ///< fill SweptVolume::voxels (κ alone needs no list)
};

/// @brief Λ_c and its collision estimate.
struct SweptVolume {
   std::vector<VoxelKey> voxels;     ///< Λ_c; swept_volume(): ordered by z key, then y, then x
   CollisionAccumulator collision;   ///< |Λ_c|, class counts, κ and p_collision of both models
   uint64_t outside_grid_count = 0;  ///< voxels of Λ_c outside the dense grid (counted unknown)
   uint64_t excluded_count = 0;      ///< swept voxels removed as contact neighbourhood
   uint64_t sample_count = 0;        ///< hand configurations the trajectory was expanded to

   /// @brief The ABI record (gaze_collision_estimate_t).
   gaze_collision_estimate_t estimate() const noexcept { return collision.estimate(); }
};

/// @brief The hand's primitives at every sample of a trajectory, sample after sample.
struct SweepSamples {
   std::vector<PosedPrimitive> primitives;
   std::vector<size_t> offsets;  ///< sample s holds primitives [offsets[s], offsets[s + 1])
   size_t sample_count() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
};

/// @brief The neighbourhood of a contact that leaves Λ_c: the ball of `radius` about its position.
/// A voxel is excluded when contains() accepts its centre.
PosedPrimitive contact_ball(const gaze_contact_t &contact, double radius) noexcept;

/// @brief Throws GAZE_ERROR_INVALID_ARGUMENT naming the argument for an invalid trajectory
/// (check_grasp's rules: empty, NULL with a count, non-finite, bad quaternion or primitive), a
/// waypoint without primitives whose joint vector does not fit the hand (count, limits), a contact
/// (weight, position, normal, link beyond the hand's links), or a negative or non-finite
/// contact_radius or max_step, or invalid collision parameters.
void check_swept_volume_request(const HandModel &hand, const gaze_trajectory_t &trajectory,
                                const SweptVolumeRequest &request);

/// @brief Expands a trajectory into samples by the sampling rule above. `max_step` > 0.
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT when two waypoints' primitives do not match or the
/// expansion exceeds kMaxSweepSamples. Assumes check_swept_volume_request() passed.
SweepSamples sample_trajectory(const HandModel &hand, const gaze_trajectory_t &trajectory, double max_step);

/// @brief Λ_c of `trajectory` over `grid` and its collision estimate: checks the request, samples,
/// rasterises each primitive row by row, removes the contact neighbourhood and sums κ.
/// Rasterising: each primitive's rows run along the world axis closest to its long direction; per
/// row an analytic interval of the primitive grown by a hair (sweep_epsilon()), then contains() only
/// on the unmarked voxels nearest its ends, until one lies inside with that margin: the run between
/// two such voxels is inside by convexity. Marks go to bitsets over the sweep's key box (one per row
/// axis and thread, merged), so each voxel counts once and voxels already marked by an earlier
/// sample cost nothing. κ uses CollisionAccumulator::add() (memoised per stored value, same sums).
/// Parallel over primitives, then over z layers (oneTBB); κ is summed in key order, so results do
/// not depend on the thread count. [thread-safe]
/// @throws Error GAZE_ERROR_INVALID_ARGUMENT as check_swept_volume_request() and
/// sample_trajectory(), when the sweep leaves OctoMap's key range, or when its key box exceeds
/// kMaxSweepWords.
SweptVolume swept_volume(const HandModel &hand, const DenseGrid &grid, const gaze_trajectory_t &trajectory,
                         const SweptVolumeRequest &request);

/// @brief The same from already computed samples (no trajectory checks).
SweptVolume swept_volume(const DenseGrid &grid, const SweepSamples &samples, const SweptVolumeRequest &request);

} // namespace gaze
