#include "planning/dstar_lite.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace volohm::planning {
namespace {

using Cost = int64_t;
// Far above any path's cost and far below overflow when keys add to it.
constexpr Cost kInf = std::numeric_limits<Cost>::max() / 4;
constexpr Cost kStraight = Cost{1} << 30;
constexpr Cost kDiagonal = 1518500250;  // round(sqrt(2) * 2^30)
// GridAStar's move order: orthogonal moves first, then diagonals.
constexpr int kDr[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
constexpr int kDc[8] = {0, 0, -1, 1, -1, 1, -1, 1};

Cost Add(Cost a, Cost b) { return a >= kInf || b >= kInf ? kInf : a + b; }

}  // namespace

DStarLite::DStarLite(const core::Grid<uint8_t>& blocked, core::Cell goal,
                     Connectivity connectivity)
    : blocked_(blocked),
      goal_(goal),
      goal_index_(blocked.Contains(goal) ? blocked.Index(goal) : -1),
      moves_(connectivity == Connectivity::kEight ? 8 : 4),
      g_(blocked.size(), kInf),
      rhs_(blocked.size(), kInf),
      key_(blocked.size()),
      in_open_(blocked.size(), 0) {
  if (goal_index_ >= 0) rhs_[goal_index_] = 0;
}

bool DStarLite::Free(int row, int col) const {
  return row >= 0 && row < blocked_.rows() && col >= 0 &&
         col < blocked_.cols() && blocked_[row * blocked_.cols() + col] == 0;
}

Cost DStarLite::MoveCost(int index, int k, int* to) const {
  const int row = index / blocked_.cols(), col = index % blocked_.cols();
  const int r = row + kDr[k], c = col + kDc[k];
  if (r < 0 || r >= blocked_.rows() || c < 0 || c >= blocked_.cols()) {
    *to = -1;
    return kInf;
  }
  *to = r * blocked_.cols() + c;
  if (!Free(row, col) || !Free(r, c)) return kInf;
  if (k < 4) return kStraight;
  // No corner cutting: both orthogonal neighbours of a diagonal move free.
  return Free(r, col) && Free(row, c) ? kDiagonal : kInf;
}

Cost DStarLite::Heuristic(int from, int to) const {
  const int cols = blocked_.cols();
  const Cost dx = std::abs(from % cols - to % cols),
             dy = std::abs(from / cols - to / cols);
  if (moves_ == 4) return (dx + dy) * kStraight;
  return std::max(dx, dy) * kStraight +
         std::min(dx, dy) * (kDiagonal - kStraight);
}

DStarLite::Key DStarLite::CalculateKey(int index) const {
  const Cost m = std::min(g_[index], rhs_[index]);
  return {m + Heuristic(start_index_, index) + km_, m};
}

void DStarLite::UpdateQueue(int index) {
  if (g_[index] == rhs_[index]) {
    in_open_[index] = 0;  // its entries go stale
    return;
  }
  const Key key = CalculateKey(index);
  if (in_open_[index] && key_[index] == key) return;
  key_[index] = key;
  in_open_[index] = 1;
  open_.push_back({key, index});
  std::push_heap(open_.begin(), open_.end());
}

Cost DStarLite::BestRhs(int index) const {
  Cost best = kInf;
  for (int k = 0; k < moves_; ++k) {
    int to;
    const Cost cost = MoveCost(index, k, &to);
    if (cost < kInf) best = std::min(best, Add(cost, g_[to]));
  }
  return best;
}

DStarLite::Entry* DStarLite::Top() {
  while (!open_.empty()) {
    const Entry& top = open_.front();
    if (in_open_[top.index] && key_[top.index] == top.key) return &open_[0];
    std::pop_heap(open_.begin(), open_.end());
    open_.pop_back();
  }
  return nullptr;
}

void DStarLite::SetBlocked(core::Cell cell, bool blocked) {
  VOLOHM_THROW_UNLESS(blocked_.Contains(cell),
                      "D* Lite: cell " << core::CellText(cell) << " is off the "
                                       << blocked_.rows() << "x"
                                       << blocked_.cols() << " grid");
  uint8_t& value = blocked_.at(cell);
  if ((value != 0) == blocked) return;
  value = blocked ? 1 : 0;
  if (start_index_ < 0) return;  // nothing searched yet
  // Every move whose cost changed starts or ends within one cell of `cell`
  // (a diagonal move past its corner included).
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const core::Cell u{cell.row + dr, cell.col + dc};
      if (!blocked_.Contains(u)) continue;
      const int index = blocked_.Index(u);
      if (index != goal_index_) rhs_[index] = BestRhs(index);
      UpdateQueue(index);
    }
  }
}

void DStarLite::ComputeShortestPath(long* expansions) {
  const int start = start_index_;
  while (Entry* top = Top()) {
    // Until nothing cheaper than the start waits and the start is consistent
    // (the first version's test: the optimised one's, rhs > g, lets an
    // overconsistent start end the search with its g still infinite).
    if (!(top->key < CalculateKey(start)) && rhs_[start] == g_[start]) break;
    const int u = top->index;
    const Key old_key = top->key;
    std::pop_heap(open_.begin(), open_.end());
    open_.pop_back();
    in_open_[u] = 0;
    ++*expansions;
    if (old_key < CalculateKey(u)) {
      UpdateQueue(u);  // the start moved on: back with its key today
    } else if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      for (int k = 0; k < moves_; ++k) {
        int s;
        const Cost cost = MoveCost(u, k, &s);  // moves are symmetric
        if (cost >= kInf || s == goal_index_) continue;
        if (cost + g_[u] < rhs_[s]) {
          rhs_[s] = cost + g_[u];
          UpdateQueue(s);
        }
      }
    } else {
      const Cost old_g = g_[u];
      g_[u] = kInf;
      for (int k = 0; k < moves_; ++k) {
        int s;
        const Cost cost = MoveCost(u, k, &s);
        if (cost >= kInf || s == goal_index_) continue;
        if (rhs_[s] == Add(cost, old_g)) {
          rhs_[s] = BestRhs(s);
          UpdateQueue(s);
        }
      }
      if (u != goal_index_) rhs_[u] = BestRhs(u);
      UpdateQueue(u);
    }
  }
}

GridPathResult DStarLite::PlanFrom(core::Cell start) {
  GridPathResult result;
  if (goal_index_ < 0 || !blocked_.Contains(start) || blocked_.at(start) != 0 ||
      blocked_.at(goal_) != 0) {
    return result;
  }
  const int start_index = blocked_.Index(start);
  if (start_index_ < 0) {
    start_index_ = start_index;
    UpdateQueue(goal_index_);
  } else if (start_index != start_index_) {
    km_ += Heuristic(start_index_, start_index);
    start_index_ = start_index;
  }
  ComputeShortestPath(&result.expansions);
  if (g_[start_index] >= kInf) return result;
  result.found = true;
  // Down the values: each step to the neighbour that keeps the cost to go.
  int at = start_index, straight = 0, diagonal = 0;
  result.path.push_back(start);
  while (at != goal_index_) {
    int best = -1;
    for (int k = 0; k < moves_; ++k) {
      int to;
      const Cost cost = MoveCost(at, k, &to);
      if (cost < kInf && cost + g_[to] == g_[at]) {
        best = to;
        (k < 4 ? straight : diagonal)++;
        break;
      }
    }
    // With the search consistent at the start, its value leads on to the
    // goal through cells whose values are exact, one step per cell at most.
    VOLOHM_DEMAND(best >= 0 &&
                  result.path.size() <= static_cast<size_t>(blocked_.size()));
    at = best;
    result.path.push_back(blocked_.CellOf(at));
  }
  result.length = straight + diagonal * std::sqrt(2.0);
  return result;
}

}  // namespace volohm::planning
