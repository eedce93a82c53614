// Cell risk (thesis ch. 5.1.3), the one formula every map uses (DenseRiskMap, maps::RiskOcTree,
// the flight logs' beliefs). For a planning cell c in layer z:
//
//   r(c) = own(c) + p_n * sum_{n in N(c)} term(n)                 (neighbourhood risk)
//
// own(c), the cell's single-cell risk:
//   - 1 when the layer's centre lies below ground_clearance_in_meters (the ground);
//   - for a never-observed cell: explore_penalty * prior(z);
//   - for an observed cell of occupancy p: v = p, or with prior_as_evidence the posterior
//     v = prior p / (prior p + (1 - prior)(1 - p) + 1e-4) of the map and the prior taken as
//     independent evidence; then v for an obstacle (p > 0.5, or, with hits_are_obstacles, a cell
//     a range return ever landed in) and explore_penalty * v for seen-free space.
// prior(z) is the height prior at the centre altitude of layer z + prior_layer_shift, and the
// ground layers are those whose centre altitude is below ground_clearance_in_meters (altitudes
// are the grid's z coordinates: missions put the grid's origin on the ground).
// term(n) is the neighbour's own(n) (NeighbourTerm::kSingleRisk), or its occupancy where observed
// and 0 where not (NeighbourTerm::kOccupancy: "the sum of the occupation probabilities of the
// adjacent voxels"). Beyond the grid: below the ground, 1 with ground_is_occupied; elsewhere an
// unobserved cell of that layer. N(c) is the 6- or 26-neighbourhood or a ball of the robot's
// radius, and contains c itself only with neighbourhood_includes_centre.
// The hard rule: with obstacle_floor, an obstacle cell (as above) has r(c) >= 1, above every risk
// ceiling, whatever the other terms say (so a low prior cannot make an observed wall legal).
// The clearance: with obstacle_clearance, a cell with an obstacle among its in-grid neighbours
// N(c) has r(c) >= 1 too, whatever p_n, the prior or the risk scale (so a small fitted p_n
// cannot open the cells beside a wall). The clearance decides legality only: calibration's hazard
// (calibration/risk_fit.h) reads the terms above, never the clearance.
//
// Two presets (RiskModelOptions::Thesis / ::Reference, docs/risk_model.md term by term):
//   thesis     own = occupancy or prior(z); term = known occupancy; p_n 0.1, 6 faces, centre not
//              counted; the ground counts as occupied below layer 0.
//   reference  PX4-Avoidance global_planner's per-cell risk: posterior of occupancy and prior,
//              explore penalty 0.005 on unknown and seen-free cells, cells ever hit are obstacles,
//              the centre plus 6 faces with p_n = 1, the ground (below 1 m) at risk 1, the prior
//              read one layer up (its rounding of the altitude index).
// Neither preset has the clearance; calibration flies it (docs/risk_model.md).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/types.h"

namespace riskplan {

// p_prior by altitude band: band i covers altitudes [min_altitude_in_meters[i],
// min_altitude_in_meters[i + 1]) above the grid origin; the last band extends upwards, and
// altitudes below the first band use the first band.
struct HeightPrior {
  std::vector<double> min_altitude_in_meters{0.0};
  std::vector<double> probability{0.0};

  // Free-space assumption: unknown space carries no risk.
  static HeightPrior Zero();
  // One probability at every altitude.
  static HeightPrior Uniform(double probability);
  // Thesis fig. 5.1: 0.5 below 10 m, 0.2 from 10 m upwards.
  static HeightPrior ThesisFigure51();
  // PX4-Avoidance global_planner's table, by metre: 1.0, 0.2, 0.1333, 0.1, 0.0833, 0.05, 0.033,
  // 0.025, 0.0166, 0.0125, then 0.001 (design.md section 3).
  static HeightPrior Reference();
  // Looks a preset up by name: "zero", "thesis", "reference".
  static bool FromPresetName(const std::string& name, HeightPrior* prior, std::string* error);

  double At(double altitude_in_meters) const;
  bool IsValid(std::string* error) const;
};

enum class Neighbourhood { k6, k26, kBall };
enum class NeighbourTerm { kOccupancy, kSingleRisk };
enum class RiskPreset { kThesis, kReference };
template <>
struct EnumNames<Neighbourhood> {
  static constexpr std::array<std::pair<Neighbourhood, std::string_view>, 3> kNames{
      {{Neighbourhood::k6, "6"}, {Neighbourhood::k26, "26"}, {Neighbourhood::kBall, "ball"}}};
};
template <>
struct EnumNames<NeighbourTerm> {
  static constexpr std::array<std::pair<NeighbourTerm, std::string_view>, 2> kNames{
      {{NeighbourTerm::kOccupancy, "occupancy"}, {NeighbourTerm::kSingleRisk, "single-risk"}}};
};
template <>
struct EnumNames<RiskPreset> {
  static constexpr std::array<std::pair<RiskPreset, std::string_view>, 2> kNames{
      {{RiskPreset::kThesis, "thesis"}, {RiskPreset::kReference, "reference"}}};
};

// The largest ball neighbourhood, m: a ball of radius r holds about 4.2 (r / cell)^3 cells, and
// every cell's risk sums over them, so the radius is bounded (a large drone's 1 m, with margin).
inline constexpr double kMaxRobotRadiusInMeters = 10.0;

struct RiskModelOptions {
  // p_n: probability mass of being in an adjacent cell (thesis ch. 5.1.3). Dimensionless, >= 0.
  double neighbour_risk = 0.0;
  Neighbourhood neighbourhood = Neighbourhood::k6;
  // Used by Neighbourhood::kBall: neighbours are cells whose centre is within this radius.
  double robot_radius_in_meters = 0.5;
  HeightPrior height_prior = HeightPrior::Zero();
  // Beyond the grid below layer 0: a neighbour term of 1.
  bool ground_is_occupied = false;
  // The reference's terms; these defaults give the thesis's formula (file comment).
  bool neighbourhood_includes_centre = false;
  NeighbourTerm neighbour_term = NeighbourTerm::kOccupancy;
  double explore_penalty = 1.0;  // in (0, 1]
  bool prior_as_evidence = false;
  bool hits_are_obstacles = false;
  double ground_clearance_in_meters = 0.0;
  int prior_layer_shift = 0;
  bool obstacle_floor = false;
  bool obstacle_clearance = false;
  // Crash probability per traversal per unit of r(c): a cell of risk r is crossed with crash
  // hazard risk_scale * r (per-traversal crash probability 1 - exp(-risk_scale * r)). It does not
  // change r(c), the ceiling or the obstacle floor; the strategy prices risk with
  // lambda = crash cost x risk_scale (sim/strategy.h), so the trade-off in metres per expected
  // crash stays the stated crash cost whatever the scale. 1: r read as the hazard itself.
  double risk_scale = 1.0;

  // The presets of the file comment.
  static RiskModelOptions Thesis();
  static RiskModelOptions Reference();
  static RiskModelOptions ForPreset(RiskPreset preset);

  bool IsValid(std::string* error) const;
};

// The neighbourhood as cell offsets; the centre (0, 0, 0) comes first when it is included.
std::vector<Cell> NeighbourhoodOffsets(const RiskModelOptions& options, double resolution);

// What a map knows of one planning cell.
struct CellEvidence {
  bool known = false;      // at least one of its voxels was observed
  float occupancy = 0.0f;  // occ(c), where known
  bool hit = false;        // a range return ever landed in it
};

// The formula of the file comment over one planning grid. Terms are float, as maps store them,
// and sums run in double in the order of offsets(), so every caller gets bit-identical risks.
class CellRiskFormula {
 public:
  CellRiskFormula() = default;
  // `options` must be valid.
  CellRiskFormula(const RiskModelOptions& options, const GridGeometry& grid);

  // own(c) of a cell in layer z (0 <= z < nz), in double so that the prior is not rounded.
  double OwnTerm(const CellEvidence& e, int z) const;
  // term(n) of a cell in layer z of the grid.
  float NeighbourTerm(const CellEvidence& e, int z) const;
  // term(n) of a position beyond the grid.
  float OutsideTerm(const Cell& n) const;
  // r(c) from own(c) and the neighbourhood sum, with the obstacle floor and, when an obstacle lies
  // in N(c), the clearance.
  float Combine(const CellEvidence& e, double own, double neighbour_sum,
                bool obstacle_in_neighbourhood = false) const;
  bool IsObstacle(const CellEvidence& e) const {
    return e.known && (e.occupancy > 0.5f || (options_.hits_are_obstacles && e.hit));
  }
  // r(c), reading the evidence of cells in the grid through evidence(CellId) -> CellEvidence.
  template <class EvidenceAt>
  float Risk(const Cell& c, EvidenceAt&& evidence) const;
  // The neighbourhood sum; with `obstacle` non-null, also whether an in-grid neighbour is an
  // obstacle.
  template <class EvidenceAt>
  double NeighbourSum(const Cell& c, EvidenceAt&& evidence, bool* obstacle = nullptr) const;
  // r(c) of a never-observed cell of layer z among never-observed cells: the risk per cell of
  // blind traversal at that altitude, which the risk heuristic (eq. 5.8) charges.
  double UnknownRisk(int z) const { return unknown_risk_[static_cast<std::size_t>(z)]; }
  // The height prior own() reads for layer z (after the shift).
  double PriorOfLayer(int z) const;

  const std::vector<Cell>& offsets() const { return offsets_; }
  // Whether r(c) reads the neighbourhood: p_n > 0, or the clearance.
  bool HasNeighbourhood() const {
    return !offsets_.empty() && (options_.neighbour_risk > 0.0 || options_.obstacle_clearance);
  }
  // True when r(c) is a function of c's own evidence alone, the same in every layer: no
  // neighbourhood term, one height prior for all layers and no ground layers.
  bool DependsOnOwnEvidenceOnly() const;
  const RiskModelOptions& options() const { return options_; }
  const GridGeometry& grid() const { return grid_; }

 private:
  double OwnTermWithPrior(const CellEvidence& e, double prior, bool ground) const;
  bool IsGroundLayer(int z) const;

  RiskModelOptions options_;
  GridGeometry grid_;
  std::vector<Cell> offsets_;
  std::vector<double> prior_by_layer_;  // already shifted
  std::vector<double> unknown_risk_;
};

template <class EvidenceAt>
double CellRiskFormula::NeighbourSum(const Cell& c, EvidenceAt&& evidence, bool* obstacle) const {
  double sum = 0.0;
  for (const Cell& d : offsets_) {
    const Cell n{c.x + d.x, c.y + d.y, c.z + d.z};
    if (grid_.Contains(n)) {
      const CellEvidence e = evidence(grid_.Id(n));
      sum += NeighbourTerm(e, n.z);
      if (obstacle != nullptr && IsObstacle(e)) *obstacle = true;
    } else {
      sum += OutsideTerm(n);
    }
  }
  return sum;
}

template <class EvidenceAt>
float CellRiskFormula::Risk(const Cell& c, EvidenceAt&& evidence) const {
  const CellEvidence e = evidence(grid_.Id(c));
  const double own = OwnTerm(e, c.z);
  bool obstacle = false;
  const double sum = HasNeighbourhood() ? NeighbourSum(c, evidence, &obstacle) : 0.0;
  return Combine(e, own, sum, obstacle);
}

}  // namespace riskplan
