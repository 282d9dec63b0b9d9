// A uniform grid over the plane, of the ids of the boxes each bucket overlaps:
// a ray tests the boxes of the buckets its projection crosses, nearest first,
// instead of every box of the world. The grid grows (is rebuilt, at least
// twice as wide) when a box lies outside it. Internal to mapping/.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <vector>

namespace volohm::mapping::internal {

class BoxGrid {
 public:
  // Files box `id` (ids count up from 0) over [lo, hi] in x, y.
  void Add(int id, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

  // Calls bucket(ids, t_exit) for each bucket the ray from `origin` along the
  // unit `direction` crosses within `max_range`, in order, with the ray
  // parameter at which it leaves the bucket (a little beyond it: box faces on
  // a bucket boundary are filed on both sides), until bucket returns true.
  // Every box the ray can enter within `max_range` is in one of them, and one
  // entered at t is in a bucket reported before or with a t_exit >= t.
  template <class Bucket>
  void Along(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
             double max_range, Bucket&& bucket) const;

  // Calls visit(id) for every box filed in a bucket that [lo, hi] overlaps
  // (a box may come more than once).
  template <class Visit>
  void Overlapping(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                   Visit&& visit) const;

 private:
  // The buckets covering [lo, hi], clipped to the grid.
  void Range(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int& c0,
             int& c1, int& r0, int& r1) const;
  void Rebuild(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
  void File(int id);

  std::vector<Eigen::Vector2d> lo_, hi_;  // by box id
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double bucket_ = 1.0;  // metres a side
  int cols_ = 0, rows_ = 0;
  std::vector<std::vector<int>> buckets_;  // row-major
};

template <class Visit>
void BoxGrid::Overlapping(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                          Visit&& visit) const {
  if (buckets_.empty()) return;
  int c0, c1, r0, r1;
  Range(lo, hi, c0, c1, r0, r1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      for (const int id : buckets_[r * cols_ + c]) visit(id);
    }
  }
}

template <class Bucket>
void BoxGrid::Along(const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& direction, double max_range,
                    Bucket&& bucket) const {
  if (buckets_.empty()) return;
  // The ray's interval inside the grid's rectangle.
  const Eigen::Vector2d o = origin.head<2>(), d = direction.head<2>();
  const Eigen::Vector2d grid_hi =
      origin_ + bucket_ * Eigen::Vector2d(cols_, rows_);
  double t0 = 0, t1 = max_range;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0) {
      if (o[axis] < origin_[axis] || o[axis] > grid_hi[axis]) return;
      continue;
    }
    double a = (origin_[axis] - o[axis]) / d[axis];
    double b = (grid_hi[axis] - o[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return;
  // Amanatides and Woo's walk from the entry point.
  const Eigen::Vector2d entry = o + t0 * d;
  int cell[2] = {static_cast<int>((entry.x() - origin_.x()) / bucket_),
                 static_cast<int>((entry.y() - origin_.y()) / bucket_)};
  cell[0] = std::min(std::max(cell[0], 0), cols_ - 1);
  cell[1] = std::min(std::max(cell[1], 0), rows_ - 1);
  int step[2];
  double t_next[2], t_delta[2];
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] > 0) {
      step[axis] = 1;
      t_next[axis] =
          (origin_[axis] + (cell[axis] + 1) * bucket_ - o[axis]) / d[axis];
      t_delta[axis] = bucket_ / d[axis];
    } else if (d[axis] < 0) {
      step[axis] = -1;
      t_next[axis] = (origin_[axis] + cell[axis] * bucket_ - o[axis]) / d[axis];
      t_delta[axis] = -bucket_ / d[axis];
    } else {
      step[axis] = 0;
      t_next[axis] = t_delta[axis] = std::numeric_limits<double>::infinity();
    }
  }
  const double slack = 1e-6 * bucket_;
  while (true) {
    const double t_exit = std::min(t_next[0], t_next[1]);
    if (bucket(buckets_[cell[1] * cols_ + cell[0]],
               std::min(t_exit, t1) + slack) ||
        t_exit >= t1) {
      return;
    }
    const int axis = t_next[0] < t_next[1] ? 0 : 1;
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= (axis == 0 ? cols_ : rows_)) return;
    t_next[axis] += t_delta[axis];
  }
}

}  // namespace volohm::mapping::internal
