#include "riskplan/maps/internal/octree_blocks.h"

#include <algorithm>

namespace riskplan::maps::internal {
namespace {

void MaxInBox(const octomap::OcTree& tree, const octomap::OcTreeNode* node, int depth,
              const int base[3], const int lo[3], const int hi[3], float* max, bool* any) {
  const int size = 1 << (kTreeDepth - depth);
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside = inside && base[a] >= lo[a] && base[a] + size - 1 <= hi[a];
  if (inside || !tree.nodeHasChildren(node)) {
    *max = *any ? std::max(*max, node->getLogOdds()) : node->getLogOdds();
    *any = true;
    return;
  }
  const int half = size >> 1;
  for (unsigned i = 0; i < 8; ++i) {
    if (!tree.nodeChildExists(node, i)) continue;
    const int child[3] = {base[0] + ((i & 1) ? half : 0), base[1] + ((i & 2) ? half : 0),
                          base[2] + ((i & 4) ? half : 0)};
    bool overlaps = true;
    for (int a = 0; a < 3; ++a) {
      overlaps = overlaps && child[a] <= hi[a] && child[a] + half - 1 >= lo[a];
    }
    if (overlaps) MaxInBox(tree, tree.getNodeChild(node, i), depth + 1, child, lo, hi, max, any);
  }
}

}  // namespace

bool MaxLogOddsInKeyBox(const octomap::OcTree& tree, const int lo[3], const int hi[3],
                        float* max_log_odds) {
  const octomap::OcTreeNode* root = tree.getRoot();
  if (root == nullptr) return false;
  const int base[3] = {0, 0, 0};
  bool any = false;
  MaxInBox(tree, root, 0, base, lo, hi, max_log_odds, &any);
  return any;
}

}  // namespace riskplan::maps::internal
