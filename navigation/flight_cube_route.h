// The flight planner's grid baseline (`planner:astar` in flight): A* over
// the belief's cubes from where the drone hovers to the goal cube, as the
// ground's A* replans over the belief's cells. A cube the abstraction knows
// blocked is closed, an unknown one open (the optimism of a planner that has
// not looked yet); a move between two cubes is open when its straight
// flight between their centres is clear on the belief. Costs are metres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "navigation/flight_world.h"

namespace volohm::navigation {

// The waypoints: `from`, the centre of the first cube (the nearest open one
// of the cube holding `from` and its neighbours that a straight flight from
// `from` reaches; left out when `from` is that centre), ..., the goal cube's
// centre. Empty when no route leads there on the belief, or `from` lies
// outside the cubes.
std::vector<Eigen::Vector3d> CubeRouteOnBelief(const FlightWorld& world,
                                               const Eigen::Vector3d& from);

}  // namespace volohm::navigation
