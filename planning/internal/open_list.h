// The open list's entry of the grid searches (grid A*, Lazy Theta*). Internal
// to planning/: included by its .cc files only.
#pragma once

namespace volohm::planning::internal {

struct Open {
  double f;  // cost so far plus the heuristic
  double g;  // cost so far
  int index;
  // std::priority_queue pops the smallest f; among equal f, the largest g
  // (deeper first).
  bool operator<(const Open& o) const { return f != o.f ? f > o.f : g < o.g; }
};

}  // namespace volohm::planning::internal
