// Basic value types shared by every module: cell coordinates, packed cell and vertex ids, and the
// geometry of a planning grid (origin, resolution, size).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace riskplan {

// Index of a planning cell in a grid: x + nx * (y + ny * z). Packed ints, never float coordinates.
using CellId = std::int64_t;
// Index of a search vertex. Its meaning is the graph's (a cell, a 2-D cell, a cell x heading).
using VertexId = std::int32_t;

inline constexpr CellId kInvalidCell = -1;
inline constexpr VertexId kInvalidVertex = -1;

struct Cell {
  int x = 0;
  int y = 0;
  int z = 0;
  friend bool operator==(const Cell& a, const Cell& b) = default;
};

std::string ToString(const Cell& c);

// World position in metres.
struct Point3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Point3& a, const Point3& b) = default;
};

// The planning grid: cell (x, y, z) covers [origin + i * resolution, origin + (i + 1) * resolution)
// on each axis. Altitude is z; z = 0 is the lowest layer.
class GridGeometry {
 public:
  GridGeometry() = default;
  GridGeometry(int nx, int ny, int nz, double resolution_in_meters, Point3 origin = {});

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  double resolution() const { return resolution_; }
  const Point3& origin() const { return origin_; }
  CellId NumCells() const { return static_cast<CellId>(nx_) * ny_ * nz_; }

  bool Contains(const Cell& c) const {
    return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < nx_ && c.y < ny_ && c.z < nz_;
  }
  CellId Id(const Cell& c) const {
    return c.x + static_cast<CellId>(nx_) * (c.y + static_cast<CellId>(ny_) * c.z);
  }
  CellId Id(int x, int y, int z) const { return Id(Cell{x, y, z}); }
  Cell CellOf(CellId id) const {
    Cell c;
    c.x = static_cast<int>(id % nx_);
    id /= nx_;
    c.y = static_cast<int>(id % ny_);
    c.z = static_cast<int>(id / ny_);
    return c;
  }
  // Centre of a cell in metres.
  Point3 Center(const Cell& c) const {
    return {origin_.x + (c.x + 0.5) * resolution_, origin_.y + (c.y + 0.5) * resolution_,
            origin_.z + (c.z + 0.5) * resolution_};
  }
  // The cell containing a world point; false if outside the grid.
  bool CellAt(const Point3& p, Cell* c) const;

  friend bool operator==(const GridGeometry& a, const GridGeometry& b) = default;

 private:
  int nx_ = 0;
  int ny_ = 0;
  int nz_ = 0;
  double resolution_ = 1.0;
  Point3 origin_;
};

}  // namespace riskplan
