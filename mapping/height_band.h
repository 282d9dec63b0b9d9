// The height band a robot's body occupies, by default, in every command and
// scenario: plan's robot, a scenario's robot.z_min and z_max, and the slice
// of an octree that map info, render and convert count as obstacles. What
// lies below (the floor) or above (a ceiling, an overhang) does not collide.
#pragma once

namespace volohm::mapping {

inline constexpr double kDefaultBandZMin = 0.05;  // metres above the floor
inline constexpr double kDefaultBandZMax = 0.9;

}  // namespace volohm::mapping
