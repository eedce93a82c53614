#include "riskplan/sim/internal/cell_probe.h"

#include <cmath>

namespace riskplan::sim::internal {
namespace {

// The height-prior band of an altitude (HeightPrior::At's semantics).
int BandOf(const HeightPrior& prior, double altitude) {
  int band = 0;
  for (std::size_t i = 0; i < prior.min_altitude_in_meters.size(); ++i) {
    if (altitude >= prior.min_altitude_in_meters[i]) band = static_cast<int>(i);
  }
  return band;
}

}  // namespace

CellProbe::Belief CellProbe::Believed(const Cell& c) const {
  const GridGeometry& g = map_.geometry();
  Belief b;
  if (!g.Contains(c)) return b;
  b.inside = true;
  const CellId id = g.Id(c);
  b.known = map_.IsKnown(id);
  b.occupancy = b.known ? map_.CellOccupancy(id) : 0.0;
  const maps::RiskOcTree::RiskTerms terms = map_.Terms(id);
  b.neighbourhood = terms.neighbourhood;
  b.risk = terms.risk;
  b.band = BandOf(strategy_.risk.height_prior, g.Center(c).z - g.origin().z);
  return b;
}

Cell CellProbe::CellOf(const Eigen::Vector3d& p) const {
  Cell c;
  if (!map_.geometry().CellAt({p.x(), p.y(), p.z()}, &c)) c = {-1, -1, -1};
  return c;
}

bool CellProbe::TrulyOccupied(const Cell& c) const {
  const GridGeometry& g = map_.geometry();
  const Point3 lo_corner{g.origin().x + c.x * g.resolution(), g.origin().y + c.y * g.resolution(),
                         g.origin().z + c.z * g.resolution()};
  const maps::Bounds block{
      lo_corner,
      {lo_corner.x + g.resolution(), lo_corner.y + g.resolution(), lo_corner.z + g.resolution()}};
  constexpr double kEpsilon = 1e-6;
  if (world_.ground.present && maps::TestBlock(world_.ground, block, kEpsilon).overlaps)
    return true;
  for (const maps::Box& b : world_.boxes) {
    if (maps::TestBlock(b, block, kEpsilon).overlaps) return true;
  }
  for (const maps::Cylinder& cyl : world_.cylinders) {
    if (maps::TestBlock(cyl, block, kEpsilon).overlaps) return true;
  }
  return false;
}

bool CellProbe::LegalWhenPlanned(const std::vector<Cell>& cells) const {
  const GridGeometry& g = map_.geometry();
  const CellRiskFormula& formula = map_.formula();
  for (std::size_t i = 1; i < cells.size(); ++i) {
    if (!g.Contains(cells[i])) return false;
    const CellId id = g.Id(cells[i]);
    if (!strategy_.cost.AllowsCellRisk(map_.Risk(id)) || formula.IsObstacle(map_.Evidence(id))) {
      return false;
    }
  }
  return true;
}

bool CellProbe::ObstacleObserved(const Eigen::Vector3d& p, const NearestObstacle& n) const {
  if (n.what == "ground") {
    return strategy_.risk.ground_is_occupied || strategy_.risk.ground_clearance_in_meters > 0.0;
  }
  const GridGeometry& g = map_.geometry();
  const CellRiskFormula& formula = map_.formula();
  const double reach = options_.vehicle.body_radius_in_meters +
                       options_.distance_sensor.crash_distance_in_meters + 0.05;
  Cell lo, hi;
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(reach);
  const Eigen::Vector3d a = p - r, b = p + r;
  lo = {static_cast<int>(std::floor((a.x() - g.origin().x) / g.resolution())),
        static_cast<int>(std::floor((a.y() - g.origin().y) / g.resolution())),
        static_cast<int>(std::floor((a.z() - g.origin().z) / g.resolution()))};
  hi = {static_cast<int>(std::floor((b.x() - g.origin().x) / g.resolution())),
        static_cast<int>(std::floor((b.y() - g.origin().y) / g.resolution())),
        static_cast<int>(std::floor((b.z() - g.origin().z) / g.resolution()))};
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x) {
        const Cell c{x, y, z};
        if (g.Contains(c) && TrulyOccupied(c) && formula.IsObstacle(map_.Evidence(g.Id(c))))
          return true;
      }
  return false;
}

}  // namespace riskplan::sim::internal
