#include "planning/any_angle_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mapping/movingai.h"
#include "planning/grid_astar.h"

namespace volohm::planning {
namespace {

core::Grid<uint8_t> Grid(const std::vector<std::string>& rows) {
  core::Grid<uint8_t> g(static_cast<int>(rows.size()),
                        static_cast<int>(rows[0].size()), 0);
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) g.at({r, c}) = rows[r][c] == '#';
  }
  return g;
}

// Every leg of the path sees its next point.
void ExpectValid(const core::Grid<uint8_t>& g, const AnyAnglePathResult& r) {
  double length = 0;
  for (size_t i = 0; i + 1 < r.path.size(); ++i) {
    EXPECT_TRUE(LineOfSight(g, r.path[i], r.path[i + 1])) << "leg " << i;
    length += (r.path[i + 1] - r.path[i]).norm();
  }
  EXPECT_NEAR(length, r.length, 1e-9);
}

TEST(AnyAnglePath, GoesStraightAcrossOpenSpace) {
  const auto g = Grid({"......", "......", "......", "......"});
  const auto r = AnyAnglePath(g, {0.5, 0.5}, {5.5, 3.5});
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.length, std::hypot(5.0, 3.0));
  EXPECT_EQ(r.path.size(), 2u);
}

// Around the end of a wall: longer than the straight line, shorter than the
// octile path, and through the wall's corner cell's neighbour.
TEST(AnyAnglePath, BendsAroundAWall) {
  const auto g =
      Grid({"........", "...#....", "...#....", "...#....", "........"});
  const Eigen::Vector2d from(1.5, 2.5), to(6.5, 2.5);
  const auto r = AnyAnglePath(g, from, to);
  ASSERT_TRUE(r.found);
  ExpectValid(g, r);
  const auto octile = GridAStar(g, {2, 1}, {2, 6});
  EXPECT_GT(r.length, 5.0);
  EXPECT_LT(r.length, octile.length - 0.5);
  // Touching the wall's corner, through the centre of the cell beyond its
  // end: the best a path through cell centres can do.
  EXPECT_NEAR(r.length, std::hypot(2.0, 2.0) + std::hypot(3.0, 2.0), 1e-9);
}

TEST(AnyAnglePath, FindsNothingFromABlockedCellOrToAnEnclosedOne) {
  const auto g = Grid({".....", ".###.", ".#.#.", ".###.", "....."});
  EXPECT_FALSE(AnyAnglePath(g, {0.5, 0.5}, {2.5, 2.5}).found);
  EXPECT_FALSE(AnyAnglePath(g, {1.5, 1.5}, {4.5, 4.5}).found);
  EXPECT_FALSE(AnyAnglePath(g, {-0.5, 0.5}, {4.5, 4.5}).found);
}

// A segment exactly through a corner between two blocked cells would squeeze
// the robot through a gap of width zero; touching one blocked cell's corner
// is allowed.
TEST(LineOfSight, RefusesASqueezeThroughACorner) {
  const auto g = Grid({".#", "#."});
  EXPECT_FALSE(LineOfSight(g, {0.5, 0.5}, {1.5, 1.5}));
  const auto one = Grid({".#", ".."});
  EXPECT_TRUE(LineOfSight(one, {0.5, 0.5}, {1.5, 1.5}));
  const auto open = Grid({"..", ".."});
  EXPECT_TRUE(LineOfSight(open, {0.5, 0.5}, {1.5, 1.5}));
  EXPECT_TRUE(LineOfSight(open, {0.2, 1.7}, {1.9, 0.1}));
}

// On the shared Moving AI maps, for the first problems of each: never longer
// than the octile optimum (A* is one of the paths it could take) and never
// shorter than the straight line.
TEST(AnyAnglePath, LiesBetweenTheStraightLineAndTheOctileOptimum) {
  const std::string data = std::string(VOLOHM_SHARED_DATA) + "/movingai/";
  const std::pair<const char*, const char*> maps[] = {
      {"dao/arena.map", "dao/arena.map.scen"},
      {"mapf/random-32-32-20.map", "mapf/random-32-32-20-random-1.scen"},
      {"room/8room_000.map", "room/8room_000.map.scen"}};
  for (const auto& [map_file, scen_file] : maps) {
    const std::string name = map_file;
    const auto map = mapping::LoadMovingAiMap(data + map_file);
    const auto blocked = map.Blocked();
    const auto problems = mapping::LoadMovingAiScenario(data + scen_file);
    for (size_t i = 0; i < problems.size(); i += problems.size() / 10 + 1) {
      const auto& p = problems[i];
      const Eigen::Vector2d from(p.start_x + 0.5, p.start_y + 0.5),
          to(p.goal_x + 0.5, p.goal_y + 0.5);
      const auto r = AnyAnglePath(blocked, from, to);
      ASSERT_TRUE(r.found) << name << ":" << p.line;
      ExpectValid(blocked, r);
      EXPECT_LE(r.length, p.optimal_length + 1e-6) << name << ":" << p.line;
      EXPECT_GE(r.length, (to - from).norm() - 1e-9) << name << ":" << p.line;
    }
  }
}

}  // namespace
}  // namespace volohm::planning
