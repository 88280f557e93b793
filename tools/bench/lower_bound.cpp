#include "tools/bench/lower_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <tuple>

#include "sim_hal/world/geometry.hpp"
#include "sim_hal/world/occupancy_raster.hpp"

namespace dvlc::tools {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class TaskKind { Object, Room, Door };

struct Task {
  TaskKind kind;
  std::string name;
  sim::Vec2 point{};                 // object position / door midpoint
  double tol = 0;                    // radius around the point
  std::vector<sim::Vec2> polygon;    // room
};

struct Robot {
  int body = 0;  // 0 drone, 1 ground
  double speed = 1;
  sim::Vec2 start{};
  bool opener = false;
};

// Rasters per body and phase (0: doors as they are, 1: required doors open),
// distance fields cached by their source cell.
class Fields {
 public:
  Fields(const sim::Scenario& s, const std::vector<std::string>& doors, double res, std::array<double, 2> radius)
      : radius_(radius) {
    sim::Scenario opened = s;
    for (auto& d : opened.doors)
      if (std::find(doors.begin(), doors.end(), d.id) != doors.end()) d.state = sim::DoorState::Open;
    for (int b = 0; b < 2; ++b) {
      sim::RasterOptions ro;
      ro.resolution = res;
      ro.include_objects = true;
      ro.ignore_objects_below = b == 0 ? kDroneClearsBelow : 0.0;
      raster_[b][0] = std::make_unique<sim::OccupancyRaster>(s, ro);
      raster_[b][1] = doors.empty() ? nullptr : std::make_unique<sim::OccupancyRaster>(opened, ro);
    }
  }

  const sim::OccupancyRaster& raster(int body, int phase) const {
    return raster_[body][phase] ? *raster_[body][phase] : *raster_[body][0];
  }

  const sim::DistanceField& from(int body, int phase, sim::Vec2 p) {
    const auto& r = raster(body, phase);
    const sim::Cell c = r.cell_of(p);
    const auto key = std::make_tuple(body, raster_[body][phase] ? phase : 0, c.i, c.j);
    auto it = cache_.find(key);
    if (it == cache_.end())
      it = cache_.emplace(key, r.distances_from(r.centre(c), radius_[body], false)).first;
    return it->second;
  }

 private:
  std::array<double, 2> radius_;
  std::unique_ptr<sim::OccupancyRaster> raster_[2][2];
  std::map<std::tuple<int, int, int, int>, sim::DistanceField> cache_;
};

double region_distance(const sim::DistanceField& f, const Task& t) {
  return t.kind == TaskKind::Room ? f.nearest_to(t.polygon, 0.0) : f.nearest_to(t.point, t.tol);
}

// The reached cell of the task's region nearest to the field's source.
std::optional<sim::Vec2> region_argmin(const sim::OccupancyRaster& r, const sim::DistanceField& f, const Task& t) {
  double x0, y0, x1, y1;
  if (t.kind == TaskKind::Room) {
    x0 = x1 = t.polygon.front().x;
    y0 = y1 = t.polygon.front().y;
    for (const auto& p : t.polygon) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  } else {
    x0 = t.point.x - t.tol, x1 = t.point.x + t.tol, y0 = t.point.y - t.tol, y1 = t.point.y + t.tol;
  }
  const sim::Cell a = r.cell_of({x0, y0}), b = r.cell_of({x1, y1});
  double best = kInf;
  std::optional<sim::Vec2> at;
  for (int j = std::max(0, a.j); j <= std::min(r.height() - 1, b.j); ++j)
    for (int i = std::max(0, a.i); i <= std::min(r.width() - 1, b.i); ++i) {
      const sim::Vec2 c = r.centre({i, j});
      const bool inside = t.kind == TaskKind::Room ? sim::point_in_polygon(c, t.polygon) : sim::distance(c, t.point) <= t.tol;
      if (!inside) continue;
      const double d = f.at(sim::Cell{i, j});
      if (d < best) best = d, at = c;
    }
  return at;
}

struct Tables {
  int n = 0, nr = 0, nd = 0;
  std::vector<int> door_of_task;                         // task -> door index or -1
  std::vector<std::vector<std::array<double, 2>>> start;  // [robot][task][phase] metres
  std::vector<std::vector<std::vector<std::array<double, 2>>>> leg;  // [robot][from task][task][phase]
  std::vector<std::vector<std::vector<std::vector<double>>>> gate;   // [opener robot][door][robot][task], phase 1
};

class Search {
 public:
  Search(const Tables& t, const std::vector<Robot>& robots, const std::vector<Task>& tasks)
      : t_(t), robots_(robots), tasks_(tasks) {}

  // Finish time of robot r doing `order`, given door opening times (who, when).
  double route(int r, const std::vector<int>& order, std::vector<std::pair<int, double>>& open) const {
    const Robot& rb = robots_[r];
    double time = 0;
    int from = -1;
    for (int task : order) {
      const auto d = from < 0 ? t_.start[r][task] : t_.leg[r][from][task];
      double arr = time + d[0] / rb.speed;
      for (int k = 0; k < t_.nd; ++k) {
        if (open[k].first < 0 || !std::isfinite(open[k].second)) continue;
        const double via = t_.gate[open[k].first][k][r][task];
        arr = std::min(arr, std::max(time + d[1] / rb.speed, open[k].second + via / rb.speed));
      }
      if (!std::isfinite(arr)) return kInf;
      time = arr;
      if (t_.door_of_task[task] >= 0) {
        time += kDoorOpenTime;
        open[t_.door_of_task[task]] = {r, time};
      }
      from = task;
    }
    return time;
  }

  double best_order(int r, std::vector<int> tasks, std::vector<std::pair<int, double>> open) const {
    std::sort(tasks.begin(), tasks.end());
    double best = kInf;
    do {
      auto o = open;
      best = std::min(best, route(r, tasks, o));
    } while (std::next_permutation(tasks.begin(), tasks.end()));
    return best;
  }

  double evaluate(const std::vector<int>& assign, double cap) const {
    std::vector<std::vector<int>> per(robots_.size());
    for (int i = 0; i < t_.n; ++i) per[assign[i]].push_back(i);
    std::vector<int> openers;
    for (size_t r = 0; r < robots_.size(); ++r)
      if (robots_[r].opener && !per[r].empty()) openers.push_back(static_cast<int>(r));
    double best = kInf;
    // Every order of every opener, then the others' best order given the doors.
    std::function<void(size_t, std::vector<std::pair<int, double>>, double)> rec =
        [&](size_t oi, std::vector<std::pair<int, double>> open, double worst) {
          if (worst >= std::min(best, cap)) return;
          if (oi == openers.size()) {
            for (size_t r = 0; r < robots_.size(); ++r) {
              if (per[r].empty() || std::find(openers.begin(), openers.end(), static_cast<int>(r)) != openers.end()) continue;
              worst = std::max(worst, best_order(static_cast<int>(r), per[r], open));
              if (worst >= best) return;
            }
            best = std::min(best, worst);
            return;
          }
          auto order = per[openers[oi]];
          std::sort(order.begin(), order.end());
          do {
            auto o = open;
            const double f = route(openers[oi], order, o);
            rec(oi + 1, o, std::max(worst, f));
          } while (std::next_permutation(order.begin(), order.end()));
        };
    rec(0, std::vector<std::pair<int, double>>(t_.nd, {-1, kInf}), 0.0);
    return best;
  }

  double brute_force() const {
    std::vector<int> assign(t_.n, 0);
    double best = kInf;
    std::function<void(int)> rec = [&](int i) {
      if (i == t_.n) {
        best = std::min(best, evaluate(assign, best));
        return;
      }
      for (int r = 0; r < t_.nr; ++r) {
        if (t_.door_of_task[i] >= 0 && !robots_[r].opener) continue;
        assign[i] = r;
        rec(i + 1);
      }
    };
    rec(0);
    return best;
  }

  // Valid for any number of tasks: the hardest task for its best robot, the
  // doors opened as early as possible.
  double single_task() const {
    std::vector<std::pair<int, double>> open(t_.nd, {-1, kInf});
    for (int i = 0; i < t_.n; ++i) {
      const int k = t_.door_of_task[i];
      if (k < 0) continue;
      for (int r = 0; r < t_.nr; ++r)
        if (robots_[r].opener) {
          const double tm = t_.start[r][i][0] / robots_[r].speed + kDoorOpenTime;
          if (tm < open[k].second) open[k] = {r, tm};
        }
    }
    double worst = 0;
    for (int i = 0; i < t_.n; ++i) {
      double b = kInf;
      for (int r = 0; r < t_.nr; ++r) {
        if (t_.door_of_task[i] >= 0 && !robots_[r].opener) continue;
        auto o = open;
        b = std::min(b, route(r, {i}, o));
      }
      worst = std::max(worst, b);
    }
    return worst;
  }

 private:
  const Tables& t_;
  const std::vector<Robot>& robots_;
  const std::vector<Task>& tasks_;
};

}  // namespace

LowerBound known_map_lower_bound(const sim::Scenario& s, const onboard::TeamConfig& team, const LowerBoundOptions& opt) {
  LowerBound out;
  std::vector<Task> tasks;
  const auto& ok = s.mission.success;
  for (const auto& name : ok.objects) {
    const auto* o = s.find_object(name);
    if (!o) return {std::nullopt, 0, true, "unknown success object " + name};
    tasks.push_back({TaskKind::Object, name, o->position, kSightRange, {}});
  }
  for (const auto& name : ok.rooms) {
    const auto* rm = s.find_room(name);
    if (!rm) return {std::nullopt, 0, true, "unknown success room " + name};
    tasks.push_back({TaskKind::Room, name, {}, 0, rm->polygon});
  }
  for (const auto& id : ok.doors_opened) {
    const auto* d = s.find_door(id);
    if (!d) return {std::nullopt, 0, true, "unknown success door " + id};
    tasks.push_back({TaskKind::Door, id, sim::Vec2{(d->a.x + d->b.x) / 2, (d->a.y + d->b.y) / 2}, kDoorReach, {}});
  }
  out.tasks = static_cast<int>(tasks.size());
  if (tasks.empty()) {
    out.time_s = 0.0;
    return out;
  }

  std::vector<Robot> robots;
  std::array<double, 2> radius{0.3, 0.35};
  for (const auto& st : s.robots) {
    const auto* m = team.find(st.id);
    if (!m) return {std::nullopt, out.tasks, true, "scenario robot not in the team"};
    Robot r;
    r.body = m->description.robot_type == "drone" || m->altitude > 0 ? 0 : 1;
    r.speed = std::max(1e-3, m->max_speed);
    r.start = {st.x, st.y};
    r.opener = m->description.can("open_door");
    radius[r.body] = m->radius;  // one radius per body kind (the team's)
    robots.push_back(r);
  }

  Fields fields(s, ok.doors_opened, opt.resolution, radius);
  Tables t;
  t.n = static_cast<int>(tasks.size());
  t.nr = static_cast<int>(robots.size());
  t.nd = static_cast<int>(ok.doors_opened.size());
  for (const auto& task : tasks) {
    int k = -1;
    if (task.kind == TaskKind::Door)
      k = static_cast<int>(std::find(ok.doors_opened.begin(), ok.doors_opened.end(), task.name) - ok.doors_opened.begin());
    t.door_of_task.push_back(k);
  }
  std::vector<std::vector<sim::Vec2>> anchor(t.nr, std::vector<sim::Vec2>(t.n));
  std::vector<std::vector<bool>> has_anchor(t.nr, std::vector<bool>(t.n, false));
  t.start.assign(t.nr, std::vector<std::array<double, 2>>(t.n, {kInf, kInf}));
  for (int r = 0; r < t.nr; ++r)
    for (int i = 0; i < t.n; ++i)
      for (int ph = 1; ph >= 0; --ph) {
        const auto& f = fields.from(robots[r].body, ph, robots[r].start);
        t.start[r][i][ph] = region_distance(f, tasks[i]);
        if (std::isfinite(t.start[r][i][ph])) {
          if (auto a = region_argmin(fields.raster(robots[r].body, ph), f, tasks[i])) anchor[r][i] = *a, has_anchor[r][i] = true;
        }
      }
  t.leg.assign(t.nr, std::vector<std::vector<std::array<double, 2>>>(t.n, std::vector<std::array<double, 2>>(t.n, {kInf, kInf})));
  for (int r = 0; r < t.nr; ++r)
    for (int a = 0; a < t.n; ++a) {
      if (!has_anchor[r][a]) continue;
      for (int ph = 0; ph < 2; ++ph) {
        const auto& f = fields.from(robots[r].body, ph, anchor[r][a]);
        for (int i = 0; i < t.n; ++i) t.leg[r][a][i][ph] = a == i ? 0.0 : region_distance(f, tasks[i]);
      }
    }
  t.gate.assign(t.nr, std::vector<std::vector<std::vector<double>>>(
                          t.nd, std::vector<std::vector<double>>(t.nr, std::vector<double>(t.n, kInf))));
  for (int m = 0; m < t.nr; ++m) {
    if (!robots[m].opener) continue;
    for (int i = 0; i < t.n; ++i) {
      const int k = t.door_of_task[i];
      if (k < 0 || !has_anchor[m][i]) continue;
      for (int r = 0; r < t.nr; ++r) {
        const auto& f = fields.from(robots[r].body, 1, anchor[m][i]);
        for (int j = 0; j < t.n; ++j) t.gate[m][k][r][j] = region_distance(f, tasks[j]);
      }
    }
  }
  for (int i = 0; i < t.n; ++i) {
    bool any = false;
    for (int r = 0; r < t.nr; ++r)
      any = any || ((t.door_of_task[i] < 0 || robots[r].opener) && std::isfinite(std::min(t.start[r][i][0], t.start[r][i][1])));
    if (!any) return {std::nullopt, out.tasks, true, "no robot can reach " + tasks[i].name};
  }

  Search search(t, robots, tasks);
  double best;
  if (t.n <= kMaxBruteForceTasks) {
    best = search.brute_force();
  } else {
    out.brute_force = false;
    best = search.single_task();
  }
  if (!std::isfinite(best)) {
    out.note = "the success criteria cannot be met on the known map";
    return out;
  }
  out.time_s = std::round(best * 10) / 10;
  return out;
}

}  // namespace dvlc::tools
