#include "astar_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace hanav::plugins {

namespace {

// Step lengths in fixed-point units of 1/kStraight cell.
constexpr double kStraight = 65536.0;
constexpr double kDiagonal = std::numbers::sqrt2 * kStraight;

std::uint64_t fixed(double cells) { return static_cast<std::uint64_t>(std::llround(cells)); }

// Octile distance in fixed-point units: the cost of the cheapest 8-connected path over free cells,
// rounded as the free cells' own step costs are, so it never exceeds a path's cost.
std::uint64_t octile(int dx, int dy, std::uint64_t straight, std::uint64_t diagonal_step) {
  const auto ax = static_cast<std::uint64_t>(std::abs(dx));
  const auto ay = static_cast<std::uint64_t>(std::abs(dy));
  const std::uint64_t diagonal = std::min(ax, ay);
  return diagonal_step * diagonal + straight * (std::max(ax, ay) - diagonal);
}

Status outside_message(const char* which, const Pose2D& pose, const Costmap& costmap) {
  const GridGeometry& g = costmap.geometry();
  char text[256];
  std::snprintf(text, sizeof text, "%s (%.3f, %.3f) is outside the map [%.3f, %.3f] x [%.3f, %.3f]", which, pose.x,
                pose.y, g.origin_x, g.origin_x + g.size_x * g.resolution, g.origin_y,
                g.origin_y + g.size_y * g.resolution);
  return Status::invalid(text);
}

}  // namespace

bool AStarPlanner::worse(const OpenEntry& a, const OpenEntry& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.off_line != b.off_line) return a.off_line > b.off_line;
  if (a.g != b.g) return a.g < b.g;
  return a.index > b.index;
}

ParamSchema AStarPlanner::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("cost_factor", 3.0)
                 .range(0.0, 1000.0)
                 .doc("step cost multiplier 1 + cost_factor * cost / 252; 0 gives the shortest path"));
  schema.add(ParamSpec::integer("lethal_cost", 253)
                 .range(1, 255)
                 .doc("cells with this cost or more are obstacles (253: inscribed and lethal)"));
  schema.add(ParamSpec::boolean("allow_unknown", false)
                 .doc("plan through unknown cells (255), costed like 252; otherwise they are obstacles"));
  return schema;
}

Status AStarPlanner::configure(const Params& params, PluginHost& /*host*/) {
  const double cost_factor = params.real("cost_factor");
  const std::int64_t lethal_cost = params.integer("lethal_cost");
  const bool allow_unknown = params.boolean("allow_unknown");
  if (!(cost_factor >= 0.0) || !std::isfinite(cost_factor))
    return Status::invalid("astar: cost_factor must be a finite number >= 0");
  if (lethal_cost < 1 || lethal_cost > 255) return Status::invalid("astar: lethal_cost must be in 1..255");
  for (int c = 0; c < 256; ++c) {
    const bool obstacle = c == cost::kUnknown ? !allow_unknown : c >= lethal_cost;
    const int costed = c == cost::kUnknown ? cost::kMaxNonObstacle : c;
    const double factor = obstacle ? 0.0 : 1.0 + cost_factor * costed / static_cast<double>(cost::kMaxNonObstacle);
    step_factor_[static_cast<std::size_t>(c)] = factor;
    straight_step_[static_cast<std::size_t>(c)] = fixed(kStraight * factor);
    diagonal_step_[static_cast<std::size_t>(c)] = fixed(kDiagonal * factor);
  }
  configured_ = true;
  return Status::ok();
}

void AStarPlanner::prepare_buffers(std::size_t cells) {
  if (g_.size() < cells) {
    g_.resize(cells);
    parent_.resize(cells);
    seen_.assign(cells, 0);
    closed_.assign(cells, 0);
    generation_ = 0;
    open_.reserve(cells);
    cell_path_.reserve(std::min<std::size_t>(cells, 1 << 16));
  }
  if (++generation_ == 0) {  // wrapped: old marks could collide with the new generation
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  open_.clear();
  cell_path_.clear();
}

Status AStarPlanner::plan(const Costmap& costmap, const Pose2D& start, const Pose2D& goal, Path& path,
                          PlanStatistics* statistics) {
  path.clear();
  if (statistics != nullptr) *statistics = PlanStatistics{};
  if (!configured_) return {StatusCode::kFailedPrecondition, "astar: plan called before configure"};
  int sx = 0;
  int sy = 0;
  int gx = 0;
  int gy = 0;
  if (!costmap.world_to_map(start.x, start.y, sx, sy)) return outside_message("start", start, costmap);
  if (!costmap.world_to_map(goal.x, goal.y, gx, gy)) return outside_message("goal", goal, costmap);
  const std::uint8_t start_cost = costmap.at(static_cast<unsigned>(sx), static_cast<unsigned>(sy));
  const std::uint8_t goal_cost = costmap.at(static_cast<unsigned>(gx), static_cast<unsigned>(gy));
  if (!traversable(start_cost) || !traversable(goal_cost)) {
    const bool start_blocked = !traversable(start_cost);
    const Pose2D& p = start_blocked ? start : goal;
    char text[160];
    std::snprintf(text, sizeof text, "%s (%.3f, %.3f) is in an obstacle (cell cost %d)%s",
                  start_blocked ? "start" : "goal", p.x, p.y, start_blocked ? start_cost : goal_cost,
                  start_blocked && !traversable(goal_cost) ? "; so is the goal" : "");
    return Status::no_solution(text);
  }

  const int size_x = static_cast<int>(costmap.size_x());
  const int size_y = static_cast<int>(costmap.size_y());
  prepare_buffers(static_cast<std::size_t>(size_x) * static_cast<std::size_t>(size_y));
  const std::uint8_t* cells = costmap.cells().data();
  const auto index_of = [size_x](int x, int y) {
    return static_cast<std::uint32_t>(y) * static_cast<std::uint32_t>(size_x) + static_cast<std::uint32_t>(x);
  };
  const std::uint32_t start_index = index_of(sx, sy);
  const std::uint32_t goal_index = index_of(gx, gy);
  // How far a cell is off the straight start-goal line (twice the triangle's area, in cells²;
  // below 2^28 within the map-cell limit, saturated beyond: it only orders ties).
  const auto off_line = [&](int x, int y) {
    const std::int64_t cross = static_cast<std::int64_t>(x - sx) * (gy - sy) - static_cast<std::int64_t>(y - sy) * (gx - sx);
    const auto magnitude = static_cast<std::uint64_t>(cross < 0 ? -cross : cross);
    return static_cast<std::uint32_t>(std::min<std::uint64_t>(magnitude, UINT32_MAX));
  };
  const auto heap_order = [](const OpenEntry& a, const OpenEntry& b) { return worse(a, b); };
  const auto push = [&](std::uint64_t f, std::uint64_t g, std::uint32_t index, int x, int y) {
    open_.push_back({f, g, off_line(x, y), index});
    std::push_heap(open_.begin(), open_.end(), heap_order);
  };
  const std::uint64_t free_straight = fixed(kStraight);  // the heuristic's steps (a free cell's)
  const std::uint64_t free_diagonal = fixed(kDiagonal);

  g_[start_index] = 0;
  parent_[start_index] = start_index;
  seen_[start_index] = generation_;
  push(octile(gx - sx, gy - sy, free_straight, free_diagonal), 0, start_index, sx, sy);

  // Neighbour offsets: 4 orthogonal, then 4 diagonal (fixed order for determinism).
  static constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  static constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  long expanded = 0;
  bool found = false;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), heap_order);
    const OpenEntry current = open_.back();
    open_.pop_back();
    if (closed_[current.index] == generation_ || current.g > g_[current.index]) continue;  // stale entry
    closed_[current.index] = generation_;
    ++expanded;
    if (current.index == goal_index) {
      found = true;
      break;
    }
    const int cx = static_cast<int>(current.index % static_cast<std::uint32_t>(size_x));
    const int cy = static_cast<int>(current.index / static_cast<std::uint32_t>(size_x));
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k];
      const int ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= size_x || ny >= size_y) continue;
      const std::uint32_t next = index_of(nx, ny);
      const std::uint8_t c = cells[next];
      if (!traversable(c) || closed_[next] == generation_) continue;
      const bool diagonal = k >= 4;
      if (diagonal && !traversable(cells[index_of(nx, cy)]) && !traversable(cells[index_of(cx, ny)])) continue;
      const std::uint64_t g = current.g + (diagonal ? diagonal_step_[c] : straight_step_[c]);
      if (seen_[next] == generation_ && g >= g_[next]) continue;
      seen_[next] = generation_;
      g_[next] = g;
      parent_[next] = current.index;
      push(g + octile(gx - nx, gy - ny, free_straight, free_diagonal), g, next, nx, ny);
    }
  }
  if (statistics != nullptr) statistics->expanded_cells = expanded;
  if (!found) return Status::no_solution("no path from start to goal");

  for (std::uint32_t i = goal_index;; i = parent_[i]) {
    cell_path_.push_back(i);
    if (i == start_index) break;
  }
  std::reverse(cell_path_.begin(), cell_path_.end());

  // Poses: exact start, cell centres in between, exact goal.
  const std::size_t n = std::max<std::size_t>(cell_path_.size(), 2);
  path.resize(n);
  path.front() = start;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const std::uint32_t c = cell_path_[i];
    const Point2D p = costmap.map_to_world(static_cast<int>(c % static_cast<std::uint32_t>(size_x)),
                                           static_cast<int>(c / static_cast<std::uint32_t>(size_x)));
    path[i] = {p.x, p.y, 0.0};
  }
  path.back() = goal;
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double dx = path[i + 1].x - path[i].x;
    const double dy = path[i + 1].y - path[i].y;
    if (i > 0) path[i].theta = std::atan2(dy, dx);
    length += std::hypot(dx, dy);
  }
  if (statistics != nullptr) {
    double cost_cells = 0.0;  // the step costs in cells, exact (the search compared them rounded)
    const auto width = static_cast<std::uint32_t>(size_x);
    for (std::size_t i = 1; i < cell_path_.size(); ++i) {
      const std::uint32_t a = cell_path_[i - 1];
      const std::uint32_t b = cell_path_[i];
      const bool diagonal = a % width != b % width && a / width != b / width;
      cost_cells += (diagonal ? std::numbers::sqrt2 : 1.0) * step_factor_[cells[b]];
    }
    statistics->cost = cost_cells * costmap.resolution();
    statistics->length_m = length;
  }
  return Status::ok();
}

}  // namespace hanav::plugins
