#include "mapping/forest.h"

#include <cmath>

#include "core/check.h"
#include "core/memory_budget.h"

namespace volohm::mapping {

void ForestOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      min.allFinite() && max.allFinite() && (max.array() > min.array()).all(),
      "forest floor [" << min.transpose() << "] to [" << max.transpose()
                       << "] is invalid; expected min < max");
  VOLOHM_THROW_UNLESS(
      std::isfinite(height) && height > 0,
      "forest height = " << height << " m is invalid; expected > 0");
  VOLOHM_THROW_UNLESS(density > 0 && density <= 1,
                      "forest density = " << density
                                          << " trunks/m^2 is invalid; "
                                             "expected (0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(max_radius) && min_radius > 0 && max_radius >= min_radius,
      "trunk radii [" << min_radius << ", " << max_radius
                      << "] m are invalid; expected 0 < min <= max");
  for (const Clearing& c : clearings) {
    VOLOHM_THROW_UNLESS(
        c.centre.allFinite() && std::isfinite(c.radius) && c.radius >= 0,
        "clearing at [" << c.centre.transpose() << "] with radius " << c.radius
                        << " m is invalid; expected a "
                           "finite centre and radius >= 0");
  }
}

std::vector<Cylinder> ForestTrunks(const ForestOptions& options,
                                   core::Rng& rng) {
  options.Validate();
  const Eigen::Vector2d extent = options.max - options.min;
  const long count = std::lround(options.density * extent.x() * extent.y());
  // Enough draws for clearings that cover most of the floor; beyond that the
  // request cannot be met.
  const long max_draws = 100 * count + 1000;
  core::RequireMemory(static_cast<double>(count) * sizeof(Cylinder),
                      "a forest of " + std::to_string(count) + " trunks");
  std::vector<Cylinder> trunks;
  trunks.reserve(count);
  for (long draws = 0; static_cast<long>(trunks.size()) < count; ++draws) {
    VOLOHM_THROW_UNLESS(draws < max_draws,
                        "the clearings leave no room for "
                            << count << " trunks (placed " << trunks.size()
                            << " in " << max_draws
                            << " draws); expected smaller clearings or a "
                               "lower density");
    Cylinder t;
    t.centre = {rng.Uniform(options.min.x(), options.max.x()),
                rng.Uniform(options.min.y(), options.max.y())};
    t.radius = rng.Uniform(options.min_radius, options.max_radius);
    t.z_min = 0;
    t.z_max = options.height;
    bool clear = true;
    for (const Clearing& c : options.clearings) {
      clear = clear && (t.centre - c.centre).norm() >= c.radius + t.radius;
    }
    if (clear) trunks.push_back(t);
  }
  return trunks;
}

}  // namespace volohm::mapping
