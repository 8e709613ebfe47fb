// Points sorted into square buckets, to find the points near a query point without looking at all of
// them (the obstacle term's association, TEB AddEdgesObstacles, scans every obstacle for every knot).
//
// What it is for: `build(points, radius)` sorts the points into buckets of side radius / 2;
// `for_each_near(x, y, visit)` then calls `visit(index)` for every point of the buckets that come
// within `radius` of (x, y) — every point within `radius`, and some farther ones: the caller still
// tests the distance. Within a bucket, indices come in increasing order; across buckets they do not,
// so a caller that needs the result of a full scan breaks ties by index.
// `for_each_bucket_nearest_first` hands over whole buckets, nearest first, with a lower bound of
// their points' distances, so that a nearest-point search can stop early.
//
//   PointBuckets buckets;
//   buckets.build(points, reach);                    // cold: once per prepare, may allocate
//   buckets.for_each_near(knot.x, knot.y, [&](int j) { /* test points[j] */ });  // no allocation
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "hanav/types.hpp"

namespace hanav::plugins::terms {

class PointBuckets {
 public:
  // At most this many buckets along an axis: with a far-flung point set the buckets grow instead.
  static constexpr int kMaxBucketsPerAxis = 256;

  void build(std::span<const Point2D> points, double radius) {
    count_x_ = 0;
    count_y_ = 0;
    start_.clear();
    index_.clear();
    if (points.empty() || !std::isfinite(radius) || radius < 0.0) return;
    double min_x = points[0].x, max_x = points[0].x, min_y = points[0].y, max_y = points[0].y;
    for (const Point2D& p : points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;  // a bad point: report nothing near anything
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
    // A hair wider than `radius`, so that rounding cannot lose a point exactly `radius` away.
    radius_ = radius * (1.0 + 1e-9) + 1e-12;
    const double extent = std::max(max_x - min_x, max_y - min_y);
    side_ = std::max({0.5 * radius_, extent / kMaxBucketsPerAxis, 1e-9});
    origin_x_ = min_x;
    origin_y_ = min_y;
    count_x_ = std::min(kMaxBucketsPerAxis, static_cast<int>((max_x - min_x) / side_) + 1);
    count_y_ = std::min(kMaxBucketsPerAxis, static_cast<int>((max_y - min_y) / side_) + 1);
    // Counting sort by bucket, stable: indices stay increasing within a bucket.
    start_.assign(static_cast<std::size_t>(count_x_) * static_cast<std::size_t>(count_y_) + 1, 0);
    bucket_.resize(points.size());
    for (std::size_t j = 0; j < points.size(); ++j) {
      bucket_[j] = bucket_of(points[j]);
      ++start_[bucket_[j] + 1];
    }
    for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    index_.resize(points.size());
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t j = 0; j < points.size(); ++j)
      index_[static_cast<std::size_t>(fill_[bucket_[j]]++)] = static_cast<int>(j);
  }

  template <typename Visit>
  void for_each_near(double x, double y, Visit&& visit) const {
    if (count_x_ == 0 || !std::isfinite(x) || !std::isfinite(y)) return;
    const double r2 = radius_ * radius_;
    // Buckets in the corners of the square around (x, y) that lie outside the circle are skipped.
    for_each_bucket_in_range(x, y, [&](int bucket, double gap2) {
      if (gap2 > r2) return;
      const auto b = static_cast<std::size_t>(bucket);
      for (int p = start_[b]; p < start_[b + 1]; ++p) visit(index_[static_cast<std::size_t>(p)]);
    });
  }

  // The buckets that come within `radius` of (x, y), nearest first: `visit(gap, indices)` gets the
  // distance from (x, y) to the bucket (0 inside it; a lower bound of its points' distances) and
  // its point indices, and returns false to stop (every remaining bucket is at least as far).
  template <typename Visit>
  void for_each_bucket_nearest_first(double x, double y, Visit&& visit) const {
    if (count_x_ == 0 || !std::isfinite(x) || !std::isfinite(y)) return;
    struct Near {
      double gap2;
      int bucket;
    };
    Near near[kMaxNearBuckets];
    int count = 0;
    const double r2 = radius_ * radius_;
    for_each_bucket_in_range(x, y, [&](int bucket, double gap2) {
      if (gap2 > r2 || start_[static_cast<std::size_t>(bucket)] == start_[static_cast<std::size_t>(bucket) + 1]) return;
      if (count == kMaxNearBuckets) return;  // cannot happen (see kMaxNearBuckets)
      int at = count++;
      for (; at > 0 && near[at - 1].gap2 > gap2; --at) near[at] = near[at - 1];  // insertion sort
      near[at] = {gap2, bucket};
    });
    for (int k = 0; k < count; ++k) {
      const auto b = static_cast<std::size_t>(near[k].bucket);
      const std::span<const int> indices(index_.data() + start_[b],
                                         static_cast<std::size_t>(start_[b + 1] - start_[b]));
      if (!visit(std::sqrt(near[k].gap2), indices)) return;
    }
  }

 private:
  // side >= radius / 2, so a square of side 2 * radius meets at most 6 x 6 buckets (with rounding).
  static constexpr int kMaxNearBuckets = 64;

  // Calls f(bucket, squared distance from (x, y) to the bucket) for the buckets of the square of side
  // 2 * radius around (x, y); bucket coordinates clipped in double first (no int overflow far away).
  template <typename F>
  void for_each_bucket_in_range(double x, double y, F&& f) const {
    const auto clipped = [&](double v, double origin, int count) {
      return static_cast<int>(std::clamp(std::floor((v - origin) / side_), 0.0, static_cast<double>(count - 1)));
    };
    const int x0 = clipped(x - radius_, origin_x_, count_x_);
    const int x1 = clipped(x + radius_, origin_x_, count_x_);
    const int y0 = clipped(y - radius_, origin_y_, count_y_);
    const int y1 = clipped(y + radius_, origin_y_, count_y_);
    for (int by = y0; by <= y1; ++by) {
      const double low_y = origin_y_ + by * side_;
      const double gap_y = std::max({0.0, low_y - y, y - (low_y + side_)});
      for (int bx = x0; bx <= x1; ++bx) {
        const double low_x = origin_x_ + bx * side_;
        const double gap_x = std::max({0.0, low_x - x, x - (low_x + side_)});
        f(by * count_x_ + bx, gap_x * gap_x + gap_y * gap_y);
      }
    }
  }

  [[nodiscard]] std::size_t bucket_of(const Point2D& p) const {
    const int bx = std::min(count_x_ - 1, static_cast<int>((p.x - origin_x_) / side_));
    const int by = std::min(count_y_ - 1, static_cast<int>((p.y - origin_y_) / side_));
    return static_cast<std::size_t>(by) * static_cast<std::size_t>(count_x_) + static_cast<std::size_t>(bx);
  }

  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  double side_ = 1.0;
  double radius_ = 0.0;
  int count_x_ = 0;  // 0: no points
  int count_y_ = 0;
  std::vector<int> start_;           // per bucket, first position in index_ (one more entry at the end)
  std::vector<int> index_;           // point indices, bucket by bucket
  std::vector<int> fill_;            // scratch of build()
  std::vector<std::size_t> bucket_;  // scratch of build(): bucket of each point
};

}  // namespace hanav::plugins::terms
