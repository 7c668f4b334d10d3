#include "core/hand/naive_swept_volume.h"

#include "core/common/error.h"

#include <cmath>
#include <limits>

namespace gaze {

SweptVolume naive_swept_volume(const HandModel &hand, const octomap::OcTree &tree, const DenseGrid &grid,
                               const gaze_trajectory_t &trajectory, const SweptVolumeRequest &request) {
   check_swept_volume_request(hand, trajectory, request);
   if (tree.getResolution() != grid.resolution())
      fail(GAZE_ERROR_INVALID_ARGUMENT, "naive_swept_volume: the tree's resolution differs from the grid's");
   const double eps = sweep_epsilon(grid.resolution());
   const double step = request.max_step > 0.0 ? request.max_step : grid.resolution();
   const SweepSamples samples = sample_trajectory(hand, trajectory, step);
   const CollisionTerms terms(request.collision);

   octomap::KeySet keys;
   for (const PosedPrimitive &p : samples.primitives) {
      octomap::OcTreeKey lo, hi;
      for (int c = 0; c < 3; ++c) {
         const double half = p.half_width(c);
         if (!tree.coordToKeyChecked(p.centre[c] - half - eps, lo[c]) || !tree.coordToKeyChecked(p.centre[c] + half + eps, hi[c]))
            fail(GAZE_ERROR_INVALID_ARGUMENT, "swept_volume: the swept volume leaves the map's key range");
      }
      for (unsigned kz = lo[2]; kz <= hi[2]; ++kz)
         for (unsigned ky = lo[1]; ky <= hi[1]; ++ky)
            for (unsigned kx = lo[0]; kx <= hi[0]; ++kx) {
               const octomap::OcTreeKey key(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                            static_cast<octomap::key_type>(kz));
               if (p.contains(tree.keyToCoord(key[0]), tree.keyToCoord(key[1]), tree.keyToCoord(key[2]))) keys.insert(key);
            }
   }

   SweptVolume result;
   result.sample_count = samples.sample_count();
   std::vector<PosedPrimitive> contacts;
   for (size_t i = 0; i < request.contact_count; ++i) contacts.push_back(contact_ball(request.contacts[i], request.contact_radius));
   for (const octomap::OcTreeKey &key : keys) {
      const double x = tree.keyToCoord(key[0]), y = tree.keyToCoord(key[1]), z = tree.keyToCoord(key[2]);
      bool excluded = false;
      for (size_t i = 0; i < contacts.size() && !excluded; ++i) excluded = contacts[i].contains(x, y, z);
      if (excluded) {
         ++result.excluded_count;
         continue;
      }
      float value = kUnknownLogOdds;
      if (grid.contains(key[0], key[1], key[2])) {
         if (const octomap::OcTreeNode *node = tree.search(key)) value = node->getLogOdds();
      } else {
         ++result.outside_grid_count;
      }
      result.collision.add(value, request.sensor, terms);
      if (request.collect_voxels) result.voxels.push_back({key[0], key[1], key[2]});
   }
   return result;
}

} // namespace gaze
