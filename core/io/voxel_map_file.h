// The riskplan voxel map text format (".voxmap"): a dense VoxelGrid with its geometry, per cell an
// occupancy probability and a known/unknown flag, written as a default plus the cells that
// differ from it, so a mostly free or mostly unknown map stays small.
//
//   riskplan-voxmap 1          magic and format version (first line, exactly)
//   size NX NY NZ              cells per axis, each > 0, NX * NY * NZ <= 2^31 - 1
//   resolution R               edge of a cell in metres, finite and > 0
//   origin X Y Z               world position in metres of the low corner of cell (0, 0, 0)
//   default D                  every cell not listed: D = "unknown" (never observed) or an
//                              occupancy probability in [0, 1] (known)
//   cells                      the cell list follows, one cell per line, each cell at most once:
//   x y z P                    a known cell, occupancy probability P in [0, 1]
//   x y z unknown              a cell never observed
//
// Cell (x, y, z) covers [origin + i * R, origin + (i + 1) * R) per axis, z is altitude
// (core/types.h). The header lines come in this order. Blank lines and lines whose first
// non-blank character is '#' are ignored anywhere. Numbers are plain decimals ("nan" and "inf"
// are errors); the writer prints the shortest text that reads back to the same float/double, so
// Save then Load reproduces the grid exactly (VoxelGrid's operator==).
//
// Errors name the file and line: "path:line: what is wrong".
#pragma once

#include <string>

#include "riskplan/core/voxel_grid.h"

namespace riskplan {

inline constexpr const char* kVoxelMapMagic = "riskplan-voxmap";
inline constexpr const char* kVoxelMapExtension = ".voxmap";

bool LoadVoxelMap(const std::string& path, VoxelGrid* out, std::string* error);

// Writes `grid` atomically (core/io/atomic_file.h): on failure no file, old or partial,
// is replaced. The default is the most frequent cell value, so only the other cells are listed.
bool SaveVoxelMap(const VoxelGrid& grid, const std::string& path, std::string* error);

}  // namespace riskplan
