// The 3-D peer program of scripts/performance.sh: HOG2's TemplateAStar over its VoxelGrid
// (26-connected, a move needs its bounding box free) on a MovingAI .3dscen file. It is built
// against a HOG2 checkout outside this repository and is not part of riskplan's build:
//
//   H=/path/to/hog2
//   g++ -O3 -DNDEBUG -std=c++17 -I$H/environments -I$H/generic -I$H/utils -I$H/search \
//     -I$H/graph -I$H/envutil -I$H/gui -I$H/simulation -I$H/abstraction -I$H/algorithms \
//     -I$H/graphalgorithms hog2_voxel_astar.cc $H/environments/VoxelGrid.cpp \
//     $H/envutil/VoxelTriangleExtraction.cpp $H/utils/GLUtil.cpp $H/utils/Graphics.cpp \
//     $H/utils/BitMap.cpp $H/utils/FPUtil.cpp $H/utils/Colors.cpp -lGL -lGLU -o hog2_voxel_astar
//
// Usage: hog2_voxel_astar MAP.3dmap SCEN.3dscen. Prints one line,
// `queries N expansions E seconds S bad B`: S is the time inside GetPath summed over the
// queries (loading excluded), B the queries whose path length differs from the published cost
// by more than a relative 1e-3.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "TemplateAStar.h"
#include "VoxelGrid.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MAP.3dmap SCEN.3dscen\n", argv[0]);
    return 2;
  }
  std::ifstream in(argv[2]);
  if (!in) {
    std::fprintf(stderr, "%s: cannot read\n", argv[2]);
    return 2;
  }
  VoxelGrid env(argv[1]);
  std::string line;
  std::getline(in, line);  // version 1
  std::getline(in, line);  // map name
  long long queries = 0, expansions = 0, bad = 0;
  double seconds = 0.0;
  TemplateAStar<voxelGridState, voxelGridAction, VoxelGrid> astar;
  std::vector<voxelGridState> path;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    int sx, sy, sz, gx, gy, gz;
    double cost, ratio;
    if (!(fields >> sx >> sy >> sz >> gx >> gy >> gz >> cost >> ratio)) continue;
    const voxelGridState start(sx, sy, sz), goal(gx, gy, gz);
    const auto t0 = std::chrono::steady_clock::now();
    astar.GetPath(&env, start, goal, path);
    const auto t1 = std::chrono::steady_clock::now();
    seconds += std::chrono::duration<double>(t1 - t0).count();
    expansions += static_cast<long long>(astar.GetNodesExpanded());
    ++queries;
    const double length = path.empty() ? -1.0 : env.GetPathLength(path);
    if (std::fabs(length - cost) > 1e-3 * std::max(1.0, cost)) ++bad;
  }
  std::printf("queries %lld expansions %lld seconds %.6f bad %lld\n", queries, expansions, seconds,
              bad);
  return 0;
}
