// Cell risk from occupancy (thesis ch. 5.1.3):
//
//   r(c) = occ(c)                       if c is known (observed)
//        = p_prior(z_c)                 if c was never observed (height prior, fig. 5.1)
//        + p_n * sum_{n in N(c), n known} occ(n)      (neighbourhood risk; the centre is NOT in N)
//
// N(c) is the 6- or 26-neighbourhood or every cell whose centre lies within a ball of the robot's
// radius (centre excluded). With `ground_is_occupied`, cells below the grid (z < 0) count as known
// occupied neighbours, so flying in the lowest layer carries the ground's neighbourhood risk.
// Unknown neighbours contribute nothing: the neighbourhood term is about observed obstacles, and
// the unknown cell's own prior already prices blind traversal.
//
// The reference implementation adds the centre cell a second time into the neighbourhood sum; we
// do not (design.md section 3).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "planners/enum_names.h"
#include "planners/types.h"

namespace riskplan {

// p_prior by altitude band: band i covers altitudes [min_altitude_in_meters[i],
// min_altitude_in_meters[i + 1]) above the grid origin; the last band extends upwards, and
// altitudes below the first band use the first band.
struct HeightPrior {
  std::vector<double> min_altitude_in_meters{0.0};
  std::vector<double> probability{0.0};

  // Free-space assumption: unknown space carries no risk.
  static HeightPrior Zero();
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
template <>
struct EnumNames<Neighbourhood> {
  static constexpr std::array<std::pair<Neighbourhood, std::string_view>, 3> kNames{
      {{Neighbourhood::k6, "6"}, {Neighbourhood::k26, "26"}, {Neighbourhood::kBall, "ball"}}};
};

struct RiskModelOptions {
  // p_n: probability mass of being in an adjacent cell (thesis ch. 5.1.3). Dimensionless, >= 0.
  double neighbour_risk = 0.0;
  Neighbourhood neighbourhood = Neighbourhood::k6;
  // Used by Neighbourhood::kBall: neighbours are cells whose centre is within this radius.
  double robot_radius_in_meters = 0.5;
  HeightPrior height_prior = HeightPrior::Zero();
  bool ground_is_occupied = false;

  bool IsValid(std::string* error) const;
};

// The neighbourhood as cell offsets, centre excluded.
std::vector<Cell> NeighbourhoodOffsets(const RiskModelOptions& options, double resolution);

}  // namespace riskplan
