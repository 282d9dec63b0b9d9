// D* Lite (Koenig and Likhachev 2002, the optimised version of their
// figure 4, with the first version's stopping test): the shortest path on a
// grid from a moving start to a fixed goal, repaired after cells change instead
// of searched again. It searches from the goal, so a robot that moves and sees
// a few cells change keeps almost all of its last search. Same graph as
// GridAStar (planning/grid_astar.h): octile costs, no corner cutting, or
// 4-connected; so the same path costs.
//
// Costs are integers inside (a move is 2^30 units, a diagonal the nearest
// integer to sqrt(2) times that): D* Lite compares keys that are equal in
// exact arithmetic all the time (along a shortest path the octile heuristic
// is exact), and with doubles rounding decided those ties, so that cells of
// the path were left with stale values. The rounded diagonal cannot change
// which path is shortest on any grid of fewer than about 10^5 moves a path;
// lengths are reported in cells, from the path's moves.
//
// What a repair costs depends on where the change is: near the robot, a few
// cells' values change; near the goal, most of the search behind it does, and
// A* from scratch can be faster (bench/grid_replanning_bench.cc measures
// both).
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.h"
#include "planning/grid_astar.h"

namespace volohm::planning {

class DStarLite {
 public:
  // Copies `blocked` (non-zero = blocked). `goal` may lie off the grid or in
  // a blocked cell: then no path is found until it is free.
  DStarLite(const core::Grid<uint8_t>& blocked, core::Cell goal,
            Connectivity connectivity = Connectivity::kEight);

  // Marks `cell` blocked or free; the next PlanFrom repairs the search. A
  // cell off the grid throws InputError.
  void SetBlocked(core::Cell cell, bool blocked);

  // The shortest path from `start` to the goal on the cells as they are now;
  // found = false when there is none, or when `start` is blocked or off the
  // grid. `expansions` counts this call's work only.
  GridPathResult PlanFrom(core::Cell start);

  const core::Grid<uint8_t>& blocked() const { return blocked_; }
  core::Cell goal() const { return goal_; }

 private:
  using Cost = int64_t;
  struct Key {
    Cost k1 = 0, k2 = 0;
    bool operator<(const Key& o) const {
      return k1 != o.k1 ? k1 < o.k1 : k2 < o.k2;
    }
    bool operator==(const Key& o) const { return k1 == o.k1 && k2 == o.k2; }
  };
  struct Entry {
    Key key;
    int index;
    // std::push_heap keeps the largest first: inverted, the smallest key.
    bool operator<(const Entry& o) const { return o.key < key; }
  };

  bool Free(int row, int col) const;
  // The cost of the move from `index` in direction `k` (infinite when the
  // move is blocked), and the cell it reaches (-1 off the grid).
  Cost MoveCost(int index, int k, int* to) const;
  Cost Heuristic(int from, int to) const;
  Key CalculateKey(int index) const;
  // Puts `index` on the open list when inconsistent, off it when not.
  void UpdateQueue(int index);
  // rhs of `index` from its neighbours' g.
  Cost BestRhs(int index) const;
  void ComputeShortestPath(long* expansions);
  Entry* Top();

  core::Grid<uint8_t> blocked_;
  core::Cell goal_;
  int goal_index_ = -1;  // -1 when the goal is off the grid
  int moves_ = 8;
  std::vector<Cost> g_, rhs_;
  std::vector<Key> key_;       // the key of a cell's live entry
  std::vector<char> in_open_;  // whether it has a live entry
  std::vector<Entry> open_;    // a binary heap, stale entries left in
  int start_index_ = -1;       // the last PlanFrom's start
  Cost km_ = 0;                // the key modifier: heuristic drift so far
};

}  // namespace volohm::planning
