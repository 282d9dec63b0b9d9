// Issue 20's forest: vertical trunks scattered over a rectangle of floor, as in
// the mav_voxblox_planning benchmark, seeded, with clearings (around a start
// and a goal, say) that no trunk touches.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/rng.h"
#include "mapping/ground_truth_world.h"

namespace volohm::mapping {

struct Clearing {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1.0;  // metres, >= 0
};

struct ForestOptions {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // the floor, metres
  Eigen::Vector2d max = Eigen::Vector2d::Constant(15);
  double height = 5.0;      // trunks stand from z = 0 to it, metres, > 0
  double density = 0.2;     // trunks per square metre, in (0, 1]
  double min_radius = 0.1;  // trunk radii, uniform in [min, max], metres
  double max_radius = 0.3;
  std::vector<Clearing> clearings;
  void Validate() const;
};

// round(density x area) trunks, each centre uniform over the floor, each
// radius uniform; a trunk that would touch a clearing is drawn again. Throws
// InputError when the clearings leave too little room to place them.
std::vector<Cylinder> ForestTrunks(const ForestOptions& options,
                                   core::Rng& rng);

}  // namespace volohm::mapping
