#include "mapping/internal/box_grid.h"

#include <algorithm>
#include <cmath>

namespace volohm::mapping::internal {
namespace {

// The most buckets a grid has: the bucket grows beyond a metre to keep to it.
constexpr double kMaxBuckets = 1 << 16;

}  // namespace

void BoxGrid::Range(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                    int& c0, int& c1, int& r0, int& r1) const {
  // A face on a bucket boundary is filed on both sides (see Along).
  const double slack = 1e-5 * bucket_;
  const auto index = [&](double v, double o, int n) {
    const double i = std::floor((v - o) / bucket_);
    return static_cast<int>(std::min(std::max(i, 0.0), n - 1.0));
  };
  c0 = index(lo.x() - slack, origin_.x(), cols_);
  c1 = index(hi.x() + slack, origin_.x(), cols_);
  r0 = index(lo.y() - slack, origin_.y(), rows_);
  r1 = index(hi.y() + slack, origin_.y(), rows_);
}

void BoxGrid::File(int id) {
  int c0, c1, r0, r1;
  Range(lo_[id], hi_[id], c0, c1, r0, r1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) buckets_[r * cols_ + c].push_back(id);
  }
}

void BoxGrid::Rebuild(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  // Twice the extent needed, at least: a world that grows box by box is
  // rebuilt a logarithmic number of times.
  const Eigen::Vector2d old_extent = bucket_ * Eigen::Vector2d(cols_, rows_);
  const Eigen::Vector2d extent =
      (hi - lo).cwiseMax(2 * old_extent).cwiseMax(Eigen::Vector2d::Ones());
  const Eigen::Vector2d margin =
      (extent - (hi - lo)) / 2 + Eigen::Vector2d::Constant(0.5);
  origin_ = lo - margin;
  const Eigen::Vector2d span = hi + margin - origin_;
  // At least a metre, and few enough buckets in all and on either axis (the
  // square roots keep a vast world's area from overflowing).
  bucket_ = std::max(
      {1.0, std::sqrt(span.x()) * std::sqrt(span.y()) / std::sqrt(kMaxBuckets),
       span.x() / kMaxBuckets, span.y() / kMaxBuckets});
  cols_ = static_cast<int>(std::ceil(span.x() / bucket_));
  rows_ = static_cast<int>(std::ceil(span.y() / bucket_));
  buckets_.assign(static_cast<size_t>(cols_) * rows_, {});
  for (int id = 0; id < static_cast<int>(lo_.size()); ++id) File(id);
}

void BoxGrid::Add(int id, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi) {
  lo_.resize(id + 1);
  hi_.resize(id + 1);
  lo_[id] = lo;
  hi_[id] = hi;
  const Eigen::Vector2d grid_hi =
      origin_ + bucket_ * Eigen::Vector2d(cols_, rows_);
  if (buckets_.empty() || (lo.array() < origin_.array()).any() ||
      (hi.array() > grid_hi.array()).any()) {
    Eigen::Vector2d all_lo = lo, all_hi = hi;
    for (size_t i = 0; i < lo_.size(); ++i) {
      all_lo = all_lo.cwiseMin(lo_[i]);
      all_hi = all_hi.cwiseMax(hi_[i]);
    }
    Rebuild(all_lo, all_hi);  // files every box, this one included
    return;
  }
  File(id);
}

}  // namespace volohm::mapping::internal
