#include "onboard/planning/astar.hpp"

#include <algorithm>
#include <cmath>
#include <vector>


namespace dvlc::onboard {
namespace {

constexpr uint8_t kFree = kInflatedFree, kUnknown = kInflatedUnknown, kBlocked = kInflatedBlocked;
constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kSnapRadius = 1.0;  // m

struct Node {
  double f;
  double h;
  uint32_t idx;
  // Min-heap on f, ties broken towards the goal (smaller h), then by index.
  bool operator<(const Node& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return idx > o.idx;
  }
};

// The open list: a 4-ary min-heap with one entry per open node (pos: a
// node's slot in the heap, -1 when it is not in it), so an improved node
// moves up in place (decrease-key) instead of being pushed again. Node's
// order is total (f, then h, then index; equal keys are the same node), so
// the nodes come off in the same sequence as from std::priority_queue<Node>
// with a push per improvement and the stale entries skipped: the same
// search, on a smaller heap.
class OpenHeap {
 public:
  explicit OpenHeap(std::vector<int32_t>& pos) : pos_(pos) {}
  bool empty() const { return v_.empty(); }
  // Inserts n, or lowers the key of n.idx when it is open (a key never rises).
  void push_or_decrease(const Node& n) {
    const int32_t p = pos_[n.idx];
    size_t i = p >= 0 ? static_cast<size_t>(p) : v_.size();
    if (p < 0) v_.push_back(n);
    while (i > 0) {
      const size_t up = (i - 1) / 4;
      if (!(v_[up] < n)) break;
      place(i, v_[up]);
      i = up;
    }
    place(i, n);
  }
  Node pop() {
    const Node top = v_.front();
    pos_[top.idx] = -1;
    const Node last = v_.back();
    v_.pop_back();
    const size_t n = v_.size();
    if (n == 0) return top;
    size_t i = 0;
    for (;;) {
      const size_t c = 4 * i + 1;
      if (c >= n) break;
      size_t best = c;
      const size_t end = std::min(c + 4, n);
      for (size_t k = c + 1; k < end; ++k)
        if (v_[best] < v_[k]) best = k;
      if (!(last < v_[best])) break;
      place(i, v_[best]);
      i = best;
    }
    place(i, last);
    return top;
  }

 private:
  void place(size_t i, const Node& n) {
    v_[i] = n;
    pos_[n.idx] = static_cast<int32_t>(i);
  }
  std::vector<Node> v_;
  std::vector<int32_t>& pos_;
};

double octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return (std::max(dx, dy) - std::min(dx, dy)) + kSqrt2 * std::min(dx, dy);
}

}  // namespace

void inflate_grid(const GridMap& map, double radius, bool unknown_is_free, std::vector<uint8_t>& out) {
  const int w = map.width(), h = map.height();
  const auto& cells = map.cells();
  out.resize(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < cells.size(); ++i)
    out[i] = cells[i] == Cell::Occupied                         ? kBlocked
             : (cells[i] == Cell::Unknown && !unknown_is_free) ? kBlocked
             : cells[i] == Cell::Unknown                        ? kUnknown
                                                                : kFree;
  // Stamp the disc of cell offsets within the radius around every occupied
  // cell (centre to centre). Each row of the disc is one run of cells,
  // |dx| <= half[dy], so a stamp is one fill per row (the centre is blocked
  // already).
  const int r = static_cast<int>(std::floor(radius / map.resolution() + 1e-9));
  const double r2 = (radius / map.resolution()) * (radius / map.resolution()) + 1e-9;
  std::vector<int> half(static_cast<size_t>(2 * r + 1), -1);  // per dy + r: largest |dx| inside, -1 none
  bool any = false;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = 0; dx <= r; ++dx)
      if ((dx || dy) && double(dx) * dx + double(dy) * dy <= r2) {
        half[static_cast<size_t>(dy + r)] = dx;
        any = true;
      }
  if (!any) return;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (cells[static_cast<size_t>(y) * w + x] != Cell::Occupied) continue;
      for (int dy = -r; dy <= r; ++dy) {
        const int ny = y + dy, hw = half[static_cast<size_t>(dy + r)];
        if (ny < 0 || ny >= h || hw < 0) continue;
        const int x0 = std::max(0, x - hw), x1 = std::min(w - 1, x + hw);
        if (x0 <= x1) std::fill_n(out.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(ny) * w + x0), x1 - x0 + 1, kBlocked);
      }
    }
}

// Whether the straight line from a to b crosses no occupied cell of the map
// (unknown ones do not count).
static bool no_wall_between(const GridMap& map, CellIndex a, CellIndex b) {
  const int n = 2 * std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
  for (int i = 1; i <= n; ++i) {
    const double s = double(i) / n;
    const CellIndex c{static_cast<int>(std::lround(a.x + s * (b.x - a.x))), static_cast<int>(std::lround(a.y + s * (b.y - a.y)))};
    if (map.at(c) == Cell::Occupied) return false;
  }
  return true;
}

// A point in open space (not on an obstacle) stands for a place to be: the
// cell that stands in for it must be on its side of any wall (a goal in a
// room just opened, still unknown inside, was snapped to the known floor
// behind the room's wall, and the base drove round to the room next door).
// A point on an obstacle (an object on a table) has no side, nor has one in
// a pocket of unknown cells a little larger than an object (inside a box of
// furniture): there the nearest reachable cell is the one to go to.
static bool open_point(const GridMap& map, CellIndex c) {
  constexpr size_t kPocketCells = 100;  // 1 m^2 at 0.1 m
  if (!map.in_bounds(c) || map.at(c) == Cell::Occupied) return false;
  if (map.at(c) == Cell::Free) return true;
  std::vector<CellIndex> todo{c}, seen{c};
  while (!todo.empty() && seen.size() < kPocketCells) {
    const CellIndex q = todo.back();
    todo.pop_back();
    for (const CellIndex n : {CellIndex{q.x + 1, q.y}, CellIndex{q.x - 1, q.y}, CellIndex{q.x, q.y + 1}, CellIndex{q.x, q.y - 1}}) {
      if (!map.in_bounds(n) || map.at(n) != Cell::Unknown) continue;
      if (std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
      seen.push_back(n);
      todo.push_back(n);
    }
  }
  return seen.size() >= kPocketCells;
}

// Nearest traversable cell to c within max_dist; ties go to the cell nearer
// `prefer` (the other end of the route).
static std::optional<CellIndex> nearest_traversable(const GridMap& map, const std::vector<uint8_t>& grid, CellIndex c,
                                                    double max_dist, CellIndex prefer) {
  if (map.in_bounds(c) && grid[map.index(c)] != kBlocked) return c;
  const bool same_side = open_point(map, c);
  const int r = static_cast<int>(std::ceil(max_dist / map.resolution()));
  std::optional<CellIndex> best;
  double best_d2 = 1e18, best_p2 = 1e18;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex n{c.x + dx, c.y + dy};
      if (!map.in_bounds(n) || grid[map.index(n)] == kBlocked) continue;
      const double d2 = double(dx) * dx + double(dy) * dy;
      if (d2 * map.resolution() * map.resolution() > max_dist * max_dist + 1e-9) continue;
      const double p2 = double(n.x - prefer.x) * (n.x - prefer.x) + double(n.y - prefer.y) * (n.y - prefer.y);
      if (!(d2 < best_d2 || (d2 == best_d2 && p2 < best_p2))) continue;
      if (same_side && !no_wall_between(map, c, n)) continue;
      best_d2 = d2;
      best_p2 = p2;
      best = n;
    }
  return best;
}

std::optional<GridPath> Astar::plan(const GridMap& map, hal::Vec2 from, hal::Vec2 to) {
  expansions_ = 0;
  inflate_grid(map, cfg_.inflation_radius, cfg_.unknown_is_free, inflated_);
  const CellIndex from_c = map.to_cell(from.x, from.y), to_c = map.to_cell(to.x, to.y);
  const auto start = nearest_traversable(map, inflated_, from_c, kSnapRadius, to_c);
  if (!start) return std::nullopt;
  const auto goal = nearest_traversable(map, inflated_, to_c, kSnapRadius, *start);
  if (!goal) return std::nullopt;
  const bool goal_snapped = !(*goal == map.to_cell(to.x, to.y));
  const bool start_snapped = !(*start == map.to_cell(from.x, from.y));

  const int w = map.width(), h = map.height();
  const size_t n = static_cast<size_t>(w) * h;
  g_.assign(n, 1e300);
  parent_.assign(n, -1);
  closed_.assign(n, 0);
  auto& g = g_;
  auto& parent = parent_;
  auto& closed = closed_;
  const double res = map.resolution();
  const auto heur = [&](int x, int y) { return res * octile(goal->x - x, goal->y - y); };

  heap_pos_.assign(n, -1);
  OpenHeap open(heap_pos_);
  const size_t s = map.index(*start), t = map.index(*goal);
  g[s] = 0;
  open.push_or_decrease({heur(start->x, start->y), heur(start->x, start->y), static_cast<uint32_t>(s)});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!open.empty()) {
    const Node cur = open.pop();
    closed[cur.idx] = 1;
    if (cur.idx == t) {
      found = true;
      break;
    }
    if (++expansions_ > cfg_.max_expansions) return std::nullopt;
    const int cx = static_cast<int>(cur.idx % w), cy = static_cast<int>(cur.idx / w);
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const size_t ni = static_cast<size_t>(ny) * w + nx;
      if (closed[ni] || inflated_[ni] == kBlocked) continue;
      const bool diag = k >= 4;
      // No corner cutting: both orthogonal neighbours must be traversable.
      if (diag && (inflated_[static_cast<size_t>(cy) * w + nx] == kBlocked ||
                   inflated_[static_cast<size_t>(ny) * w + cx] == kBlocked))
        continue;
      double step = diag ? kSqrt2 * res : res;
      if (inflated_[ni] == kUnknown) step *= cfg_.unknown_cost;
      const double ng = g[cur.idx] + step;
      if (ng < g[ni]) {
        g[ni] = ng;
        parent[ni] = static_cast<int32_t>(cur.idx);
        const double hn = heur(nx, ny);
        open.push_or_decrease({ng + hn, hn, static_cast<uint32_t>(ni)});
      }
    }
  }
  size_t end = t;
  if (!found) {
    // The open list ran dry: the goal (or the cell it snapped to) lies
    // outside the start's component, e.g. just behind a thin wall or in a
    // pocket inside furniture. The closed set is that component, with
    // optimal costs (consistent heuristic); the nearest of its cells within
    // the snap radius of the requested goal stands in for it.
    // Not behind a wall from a goal in open space (as nearest_traversable).
    const int r = static_cast<int>(std::ceil(kSnapRadius / res));
    const bool same_side = open_point(map, to_c);
    double best_d2 = 1e18;
    bool any = false;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const CellIndex c{to_c.x + dx, to_c.y + dy};
        if (!map.in_bounds(c) || !closed[map.index(c)]) continue;
        const double d2 = double(dx) * dx + double(dy) * dy;
        if (d2 * res * res > kSnapRadius * kSnapRadius + 1e-9 || d2 >= best_d2) continue;
        if (same_side && !no_wall_between(map, to_c, c)) continue;
        best_d2 = d2;
        end = map.index(c);
        any = true;
      }
    if (!any) return std::nullopt;
  }
  const bool end_snapped = goal_snapped || end != t;

  GridPath out;
  out.cost = g[end];
  std::vector<size_t> cells;
  for (int64_t i = static_cast<int64_t>(end); i >= 0; i = parent[i]) cells.push_back(static_cast<size_t>(i));
  std::reverse(cells.begin(), cells.end());
  if (start_snapped) out.points.push_back(from);
  for (size_t i : cells) out.points.push_back(map.to_world({static_cast<int>(i % w), static_cast<int>(i / w)}));
  // The exact endpoints replace the cell centres they fall in.
  if (!start_snapped) out.points.front() = from;
  if (!end_snapped) out.points.back() = to;
  if (out.points.size() == 1) out.points.push_back(out.points.front());
  for (size_t i = 1; i < out.points.size(); ++i)
    out.length += std::hypot(out.points[i].x - out.points[i - 1].x, out.points[i].y - out.points[i - 1].y);
  return out;
}

bool segment_clear(const GridMap& map, const std::vector<uint8_t>& grid, hal::Vec2 a, hal::Vec2 b) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * map.resolution()))));
  for (int i = 0; i <= n; ++i) {
    const double s = double(i) / n;
    const CellIndex c = map.to_cell(a.x + s * (b.x - a.x), a.y + s * (b.y - a.y));
    if (!map.in_bounds(c) || grid[map.index(c)] == kBlocked) return false;
  }
  return true;
}

std::vector<hal::Vec2> shortcut_path(const GridMap& map, const std::vector<hal::Vec2>& path, double radius) {
  if (path.size() <= 2) return path;
  std::vector<uint8_t> grid;
  inflate_grid(map, radius, true, grid);
  return shortcut_path(map, grid, path);
}

std::vector<hal::Vec2> Astar::shortcut(const GridMap& map, const std::vector<hal::Vec2>& path) const {
  if (cfg_.unknown_is_free && inflated_.size() == map.cells().size()) return shortcut_path(map, inflated_, path);
  return shortcut_path(map, path, cfg_.inflation_radius);
}

std::vector<hal::Vec2> shortcut_path(const GridMap& map, const std::vector<uint8_t>& grid,
                                     const std::vector<hal::Vec2>& path) {
  if (path.size() <= 2) return path;
  std::vector<hal::Vec2> out{path.front()};
  size_t anchor = 0;
  while (anchor + 1 < path.size()) {
    size_t next = anchor + 1;
    for (size_t j = path.size() - 1; j > anchor + 1; --j)
      if (segment_clear(map, grid, path[anchor], path[j])) {
        next = j;
        break;
      }
    out.push_back(path[next]);
    anchor = next;
  }
  return out;
}

}  // namespace dvlc::onboard
