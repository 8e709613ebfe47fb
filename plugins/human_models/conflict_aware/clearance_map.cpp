#include "clearance_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <numbers>
#include <vector>

#include "hanav/numeric.hpp"

namespace hanav::plugins::human_models {

namespace {

Costmap build(const Costmap& map, double radius, double clearance, int wall_cost) {
  Costmap out = map;
  const int nx = static_cast<int>(map.size_x());
  const int ny = static_cast<int>(map.size_y());
  const std::size_t n = map.cells().size();
  constexpr float kFar = 1e30F;
  std::vector<float> distance(n, kFar);  // cells to the nearest wall cell's centre
  const std::vector<std::uint8_t>& cells = map.cells();
  for (std::size_t i = 0; i < n; ++i)
    if (cells[i] >= wall_cost) distance[i] = 0.0F;
  const auto relax = [&](int x, int y, int dx, int dy, float step) {
    const int px = x + dx;
    const int py = y + dy;
    if (px < 0 || py < 0 || px >= nx || py >= ny) return;
    float& d = distance[static_cast<std::size_t>(y) * nx + x];
    d = std::min(d, distance[static_cast<std::size_t>(py) * nx + px] + step);
  };
  const auto diagonal = static_cast<float>(std::numbers::sqrt2);
  for (int y = 0; y < ny; ++y)  // forward pass: neighbours already visited (below, left)
    for (int x = 0; x < nx; ++x) {
      relax(x, y, -1, 0, 1.0F);
      relax(x, y, -1, -1, diagonal);
      relax(x, y, 0, -1, 1.0F);
      relax(x, y, 1, -1, diagonal);
    }
  for (int y = ny - 1; y >= 0; --y)  // backward pass: above, right
    for (int x = nx - 1; x >= 0; --x) {
      relax(x, y, 1, 0, 1.0F);
      relax(x, y, 1, 1, diagonal);
      relax(x, y, 0, 1, 1.0F);
      relax(x, y, -1, 1, diagonal);
    }
  const double resolution = map.resolution();
  std::vector<std::uint8_t>& cells_out = out.cells();
  for (std::size_t i = 0; i < n; ++i) {
    if (cells[i] >= wall_cost || distance[i] >= kFar) continue;
    // From this cell's centre to the wall cell's edge (half a cell nearer than its centre).
    const double gap = distance[i] * resolution - 0.5 * resolution;
    std::uint8_t c = 0;
    if (gap <= radius) {
      c = cost::kInscribed;
    } else if (clearance > 0.0 && gap < radius + clearance) {
      c = static_cast<std::uint8_t>(1.0 + (cost::kMaxNonObstacle - 1.0) * (1.0 - (gap - radius) / clearance));
    }
    cells_out[i] = std::max(cells_out[i], c);
  }
  return out;
}

// A fingerprint of the cells: a map freed and another allocated at its address with the same
// geometry (scenarios run one after another in one process) must not find the old one's entry.
std::uint64_t fingerprint(const std::vector<std::uint8_t>& cells) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ cells.size();
  std::size_t i = 0;
  for (; i + 8 <= cells.size(); i += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, cells.data() + i, 8);
    h = (h ^ word) * 0x100000001b3ULL;
    h ^= h >> 29;
  }
  for (; i < cells.size(); ++i) h = (h ^ cells[i]) * 0x100000001b3ULL;
  return h;
}

struct Entry {
  std::uint64_t fingerprint = 0;
  const std::uint8_t* source = nullptr;
  GridGeometry geometry;
  double radius = 0.0;
  double clearance = 0.0;
  int wall_cost = 0;
  std::weak_ptr<const Costmap> map;
};

std::mutex g_mutex;
std::vector<Entry> g_entries;  // few: one per map and body in use

}  // namespace

std::shared_ptr<const Costmap> shared_clearance(const Costmap& map, double radius, double clearance, int wall_cost) {
  const std::uint64_t print = fingerprint(map.cells());
  std::lock_guard<std::mutex> lock(g_mutex);
  std::erase_if(g_entries, [](const Entry& e) { return e.map.expired(); });
  for (const Entry& e : g_entries) {
    if (e.fingerprint == print && e.source == map.cells().data() && e.geometry == map.geometry() && e.radius == radius &&
        e.clearance == clearance && e.wall_cost == wall_cost) {
      if (std::shared_ptr<const Costmap> held = e.map.lock()) return held;
    }
  }
  auto built = std::make_shared<const Costmap>(build(map, radius, clearance, wall_cost));
  g_entries.push_back({print, map.cells().data(), map.geometry(), radius, clearance, wall_cost, built});
  return built;
}

void ClearanceMap::update(const Costmap& map, double radius, double clearance, int wall_cost) {
  if (!stamped_.empty()) restore();  // stamps a throwing planner left: plans start from the plain map
  // The same source is the same map: the simulator's static map is not changed in place.
  if (base_ != nullptr && source_ == map.cells().data() && source_geometry_ == map.geometry() && radius_ == radius &&
      clearance_ == clearance && wall_cost_ == wall_cost) {
    return;
  }
  base_ = shared_clearance(map, radius, clearance, wall_cost);
  source_ = map.cells().data();
  source_geometry_ = map.geometry();
  radius_ = radius;
  clearance_ = clearance;
  wall_cost_ = wall_cost;
}

namespace {

// The thread's scratch copy for stamps. `owner` is the ClearanceMap whose stamps are in it (null:
// it equals `from`); a map that left stamps behind (a planner that threw before restore) loses
// them to the next one, which copies afresh.
struct Scratch {
  std::shared_ptr<const Costmap> from;  // held, so that another map cannot take its address
  Costmap map;
  const ClearanceMap* owner = nullptr;
};

Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace

ClearanceMap::~ClearanceMap() { restore(); }

const Costmap& ClearanceMap::costmap() const {
  if (!stamped_.empty() && thread_scratch().owner == this) return thread_scratch().map;
  return *base_;
}

void ClearanceMap::stamp_disc(double x, double y, double radius) {
  restore();
  if (!built() || !(radius > 0.0) || !std::isfinite(x) || !std::isfinite(y)) return;
  Scratch& scratch = thread_scratch();
  if (scratch.from != base_ || (scratch.owner != nullptr && scratch.owner != this)) {
    scratch.map = *base_;
    scratch.from = base_;
  }
  scratch.owner = this;
  Costmap& own = scratch.map;
  const GridGeometry& g = own.geometry();
  const double r = std::min(radius, 100.0);
  const auto cell = [&](double v, double origin, unsigned size) {
    return floor_to_int((v - origin) / g.resolution, -1, static_cast<int>(size));
  };
  const int x0 = std::max(0, cell(x - r, g.origin_x, g.size_x));
  const int x1 = std::min(static_cast<int>(g.size_x) - 1, cell(x + r, g.origin_x, g.size_x));
  const int y0 = std::max(0, cell(y - r, g.origin_y, g.size_y));
  const int y1 = std::min(static_cast<int>(g.size_y) - 1, cell(y + r, g.origin_y, g.size_y));
  std::vector<std::uint8_t>& cells = own.cells();
  for (int my = y0; my <= y1; ++my) {
    for (int mx = x0; mx <= x1; ++mx) {
      const Point2D c = own.map_to_world(mx, my);
      if (planar_norm(c.x - x, c.y - y) > r) continue;
      const std::size_t i = static_cast<std::size_t>(my) * g.size_x + static_cast<std::size_t>(mx);
      stamped_.emplace_back(i, cells[i]);
      cells[i] = cost::kLethal;
    }
  }
}

void ClearanceMap::restore() {
  Scratch& scratch = thread_scratch();
  if (scratch.owner == this) {  // else another map has taken the scratch and copied afresh
    std::vector<std::uint8_t>& cells = scratch.map.cells();
    for (const auto& [i, value] : stamped_) cells[i] = value;
    scratch.owner = nullptr;
  }
  stamped_.clear();
}

}  // namespace hanav::plugins::human_models
