// maps::World (the YAML worlds, maps/world.h) -> the simulator's ground-truth geometry
// (sim/obstacles.h). Only the solids carry over: boxes (centre, size, yaw), cylinders (maps gives
// the middle of the axis, sim the centre of the bottom disc), the ground plane and the bounds;
// surfaces (street markings) do not collide and are kept only for the flight log's header.
#pragma once

#include "riskplan/maps/world.h"
#include "riskplan/sim/obstacles.h"

namespace riskplan::sim {

Obstacles ObstaclesFromWorld(const maps::World& world);

}  // namespace riskplan::sim
