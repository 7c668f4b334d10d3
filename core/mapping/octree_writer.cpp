#include "core/mapping/octree_writer.h"

#include "core/mapping/sensor_model.h"

namespace gaze::mapping {

namespace {

/// The recursion of write_marks over the octree, from the root (level 16) to the voxels (level 0).
class TreeWriter {
public:
   TreeWriter(octomap::OcTree &tree, const MarkVolume &volume, float hit, float miss, float clamp_min, float clamp_max)
       : tree_(tree), volume_(volume), hit_(hit), miss_(miss), clamp_min_(clamp_min), clamp_max_(clamp_max) {}

   void write() {
      const Key zero{0, 0, 0};
      const uint8_t all = summary(16, zero);
      if (all == kUntouched) return;
      octomap::OcTreeNode *root = tree_.getRoot();
      if (root == nullptr) {
         // OctoMap offers no public way to create the root: create it with the path to one voxel this
         // scan touches, at log-odds 0, which is exactly a new node's value, so the update of that voxel
         // below gives what it would give to an unknown voxel.
         tree_.updateNode(any_touched_key(), 0.0f, true);
         root = tree_.getRoot();
      }
      if (!tree_.nodeHasChildren(root)) {
         if (all != kMixed) {
            apply(root, all);
            return;
         }
         tree_.expandNode(root);
      }
      descend(root, 16, zero);
      root->updateOccupancyChildren();
      tree_.pruneNode(root);
   }

private:
   float update_for(uint8_t state) const { return state == kOccupied ? hit_ : miss_; }
   void apply(octomap::OcTreeNode *node, uint8_t state) const {
      node->setLogOdds(updated_log_odds(node->getLogOdds(), update_for(state), clamp_min_, clamp_max_));
   }

   /// The state of the aligned cube of 2^level voxels at `base`: untouched, all free, all occupied, mixed.
   uint8_t summary(int level, const Key &base) const {
      if (level <= kTopLevel) return volume_.cell(level, base);
      const KeyBox cube{base, {1 << level, 1 << level, 1 << level}};
      const KeyBox inside = intersect(cube, volume_.box);
      if (inside.empty()) return kUntouched;
      bool any = false, uniform = true;
      uint8_t first = kUntouched;
      bool have_first = false;
      Key k{};
      for (k[2] = inside.lo[2]; k[2] < inside.lo[2] + inside.n[2]; k[2] += kAlign)
         for (k[1] = inside.lo[1]; k[1] < inside.lo[1] + inside.n[1]; k[1] += kAlign)
            for (k[0] = inside.lo[0]; k[0] < inside.lo[0] + inside.n[0]; k[0] += kAlign) {
               const uint8_t c = volume_.cell(kTopLevel, k);
               any = any || c != kUntouched;
               if (!have_first) first = c, have_first = true;
               else if (c != first) uniform = false;
            }
      if (!any) return kUntouched;
      const bool whole = inside.n == cube.n;
      return whole && uniform ? first : kMixed;
   }

   /// Updates the children of `node` (which has children, or is new, or was just expanded): its missing
   /// children are unknown.
   void descend(octomap::OcTreeNode *node, int level, const Key &base) {
      const int child_level = level - 1;
      const int half = 1 << child_level;
      for (unsigned i = 0; i < 8; ++i) {
         const Key child_base{base[0] + ((i & 1) ? half : 0), base[1] + ((i & 2) ? half : 0), base[2] + ((i & 4) ? half : 0)};
         const uint8_t state = summary(child_level, child_base);
         if (state == kUntouched) continue;
         octomap::OcTreeNode *child;
         if (!tree_.nodeChildExists(node, i)) {
            child = tree_.createNodeChild(node, i);  // log-odds 0, as every new OctoMap node
            if (state != kMixed) {
               apply(child, state);
               continue;
            }
         } else {
            child = tree_.getNodeChild(node, i);
            if (!tree_.nodeHasChildren(child)) {
               if (state != kMixed) {
                  apply(child, state);
                  continue;
               }
               tree_.expandNode(child);
            }
         }
         descend(child, child_level, child_base);
         child->updateOccupancyChildren();
         tree_.pruneNode(child);
      }
   }

   octomap::OcTreeKey any_touched_key() const {
      Key k{0, 0, 0};
      for (int level = 16; level > 0; --level) {
         const int half = 1 << (level - 1);
         for (unsigned i = 0; i < 8; ++i) {
            const Key c{k[0] + ((i & 1) ? half : 0), k[1] + ((i & 2) ? half : 0), k[2] + ((i & 4) ? half : 0)};
            if (summary(level - 1, c) != kUntouched) {
               k = c;
               break;
            }
         }
      }
      return octomap::OcTreeKey(static_cast<octomap::key_type>(k[0]), static_cast<octomap::key_type>(k[1]),
                                static_cast<octomap::key_type>(k[2]));
   }

   octomap::OcTree &tree_;
   const MarkVolume &volume_;
   float hit_, miss_, clamp_min_, clamp_max_;
};

} // namespace

void write_marks(octomap::OcTree &tree, const MarkVolume &volume, float hit, float miss, float clamp_min,
                 float clamp_max) {
   TreeWriter(tree, volume, hit, miss, clamp_min, clamp_max).write();
}

} // namespace gaze::mapping
