// Block-wise access to an OcTree in voxel-key space (maps-internal).
//
// Keys: OctoMap's voxel key on one axis is floor(coordinate / resolution) + 2^15; a node at depth d
// (root 0, leaves 16) covers the 2^(16 - d) keys starting at its key with the low 16 - d bits
// cleared. Child i of a node has the upper half of x when bit 0 of i is set, of y for bit 1, of z
// for bit 2 (octomap::computeChildIdx).
#pragma once

#include <octomap/OcTree.h>

#include <cmath>
#include <type_traits>

#include "riskplan/core/check.h"
#include "riskplan/core/types.h"

namespace riskplan::maps::internal {

inline constexpr int kTreeDepth = 16;
inline constexpr int kKeyOffset = 1 << (kTreeDepth - 1);
inline constexpr int kNumKeys = 1 << kTreeDepth;

// The voxel key of a grid's lowest corner and its voxels per cell edge, for a grid whose
// resolution is a multiple of the tree's and whose origin is on the tree's voxel grid.
inline void GridKeyFrame(const GridGeometry& g, double tree_resolution, int origin_key[3],
                         int* ratio) {
  *ratio = static_cast<int>(std::lround(g.resolution() / tree_resolution));
  origin_key[0] = static_cast<int>(std::lround(g.origin().x / tree_resolution)) + kKeyOffset;
  origin_key[1] = static_cast<int>(std::lround(g.origin().y / tree_resolution)) + kKeyOffset;
  origin_key[2] = static_cast<int>(std::lround(g.origin().z / tree_resolution)) + kKeyOffset;
}

// Max log-odds over the observed voxels in the key box [lo, hi] (inclusive per axis); false when
// none is observed. An inner node wholly inside the box stands for its subtree: OcTree keeps inner
// nodes at the maximum of their children (after updateInnerOccupancy when updates were lazy).
bool MaxLogOddsInKeyBox(const octomap::OcTree& tree, const int lo[3], const int hi[3],
                        float* max_log_odds);

// What a block of voxels [lo, lo + size) holds, for BuildOcTree.
enum class BlockContent { kUnknown, kUniform, kMixed };
struct BlockClass {
  BlockContent content = BlockContent::kUnknown;
  float log_odds = 0.0f;  // for kUniform
};

// Fills the empty `tree` top-down: classify(const int lo[3], int size) -> BlockClass is asked
// about the root block, then about the children of every kMixed block; a kUniform block becomes
// one (pruned) leaf, a kUnknown one stays out of the tree. At size 1 kMixed is not allowed.
// Inner nodes get the maximum of their children and uniform siblings are pruned, so the result
// is what setNodeValue on every voxel followed by prune() would give, in time proportional to the
// number of nodes instead of voxels x depth.
template <class Classify>
void BuildOcTree(octomap::OcTree* tree, Classify&& classify);

// ---------------------------------------------------------------------------------------------

namespace detail {

template <class Classify>
class Builder : public octomap::OcTree {
 public:
  Builder(double resolution, Classify& classify)
      : octomap::OcTree(resolution), classify_(classify) {}

  void Build() {
    const int base[3] = {0, 0, 0};
    const BlockClass b = classify_(base, kNumKeys);
    if (b.content == BlockContent::kUnknown) return;
    root = new octomap::OcTreeNode();
    tree_size = 1;
    size_changed = true;
    if (!Fill(root, 0, base, b)) clear();
  }

 private:
  // Fills `node` (depth, block at base) of class b; false when nothing known ended up below it.
  bool Fill(octomap::OcTreeNode* node, int depth, const int base[3], const BlockClass& b) {
    if (b.content == BlockContent::kUniform) {
      node->setLogOdds(b.log_odds);
      return true;
    }
    RISKPLAN_CHECK(depth < kTreeDepth, "classify answered kMixed for a single voxel");
    const int half = 1 << (kTreeDepth - depth - 1);
    bool any = false;
    for (unsigned i = 0; i < 8; ++i) {
      const int child[3] = {base[0] + ((i & 1) ? half : 0), base[1] + ((i & 2) ? half : 0),
                            base[2] + ((i & 4) ? half : 0)};
      const BlockClass cb = classify_(child, half);
      if (cb.content == BlockContent::kUnknown) continue;
      octomap::OcTreeNode* c = createNodeChild(node, i);
      if (Fill(c, depth + 1, child, cb)) {
        any = true;
      } else {
        Drop(node, i);
      }
    }
    if (!any) return false;
    node->updateOccupancyChildren();
    pruneNode(node);
    return true;
  }

  // Removes child i, which has no children but may have an allocated child array (its children
  // were dropped). The node destructor asserts a null array and only pruneNode frees one: give
  // the child eight equal leaves, prune them, then delete it.
  void Drop(octomap::OcTreeNode* node, unsigned i) {
    octomap::OcTreeNode* c = getNodeChild(node, i);
    for (unsigned k = 0; k < 8; ++k) createNodeChild(c, k);
    pruneNode(c);
    deleteNodeChild(node, i);
  }

  Classify& classify_;
};

}  // namespace detail

template <class Classify>
void BuildOcTree(octomap::OcTree* tree, Classify&& classify) {
  RISKPLAN_CHECK(tree->size() == 0, "the tree to build into has " + std::to_string(tree->size()) +
                                        " nodes; it must be empty");
  detail::Builder<std::remove_reference_t<Classify>> builder(tree->getResolution(), classify);
  builder.Build();
  tree->swapContent(builder);
}

}  // namespace riskplan::maps::internal
