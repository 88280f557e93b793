#include "sim_hal/sensors/topdown_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hal/object_vocabulary.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

namespace {
constexpr hal::Rgb kTints[] = {{250, 236, 210}, {214, 232, 250}, {222, 244, 214}, {250, 222, 222},
                               {232, 224, 250}, {248, 248, 210}, {212, 244, 238}, {244, 228, 248}};
cv::Scalar sc(hal::Rgb c) { return {static_cast<double>(c.r), static_cast<double>(c.g), static_cast<double>(c.b)}; }

hal::Image to_image(const cv::Mat& m) {
  hal::Image img;
  img.width = m.cols;
  img.height = m.rows;
  img.rgb.assign(m.data, m.data + m.total() * 3);
  return img;
}

void centred_text(cv::Mat& m, const std::string& t, cv::Point c, double scale, cv::Scalar col, int thick = 1,
                  bool halo = true) {
  int base = 0;
  const cv::Size s = cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, scale, thick, &base);
  const cv::Point org{c.x - s.width / 2, c.y + s.height / 2};
  if (halo) cv::putText(m, t, org, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), thick + 2, cv::LINE_AA);
  cv::putText(m, t, org, cv::FONT_HERSHEY_SIMPLEX, scale, col, thick, cv::LINE_AA);
}
}  // namespace

hal::Rgb robot_colour(int id) {
  constexpr hal::Rgb k[] = {{220, 20, 60}, {30, 90, 230}, {20, 160, 60}, {240, 140, 0}, {150, 40, 200}, {0, 170, 190}};
  return k[((id % 6) + 6) % 6];
}

TopdownRenderer::TopdownRenderer(const World& world, TopdownStyle style) : world_(world), style_(style) {
  const auto& s = world_.scenario().size;
  width_ = static_cast<int>(std::ceil(s.x * style_.px_per_m)) + 2 * style_.margin_px;
  height_ = static_cast<int>(std::ceil(s.y * style_.px_per_m)) + 2 * style_.margin_px;
}

hal::Vec2 TopdownRenderer::to_pixel(hal::Vec2 p) const {
  return {style_.margin_px + p.x * style_.px_per_m,
          style_.margin_px + (world_.scenario().size.y - p.y) * style_.px_per_m};
}

hal::Image TopdownRenderer::render_static() const {
  cv::Mat m(height_, width_, CV_8UC3, cv::Scalar(250, 250, 250));
  auto px = [&](hal::Vec2 p) {
    const hal::Vec2 q = to_pixel(p);
    return cv::Point(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  };
  auto fill_box = [&](const Box2& b, cv::Scalar col) {
    std::vector<cv::Point> pts;
    for (const Vec2& c : b.corners()) pts.push_back(px(c));
    cv::fillConvexPoly(m, pts, col, cv::LINE_AA);
    return pts;
  };
  const Scenario& s = world_.scenario();
  for (size_t i = 0; i < s.rooms.size(); ++i) {
    std::vector<cv::Point> poly;
    for (const auto& p : s.rooms[i].polygon) poly.push_back(px(p));
    if (poly.size() >= 3) cv::fillPoly(m, std::vector<std::vector<cv::Point>>{poly}, sc(kTints[i % 8]));
  }
  for (const auto& p : world_.obstacles().prims())
    if (p.kind == kPrimWall) fill_box(p.box, cv::Scalar(0, 0, 0));
  for (const auto& d : world_.doors()) {
    const bool open = d.phase() == DoorPhase::Open;
    const hal::Rgb col = open ? hal::kOpenDoorColour : hal::kClosedDoorColour;
    if (open) cv::line(m, px(d.hinge()), px(d.latch()), sc(col), 2, cv::LINE_AA);
    Box2 leaf = d.panel_box();
    leaf.hy = std::max(leaf.hy, 0.05);
    fill_box(leaf, sc(col));
  }
  for (const auto& o : s.objects) {
    const hal::ObjectClass* cls = hal::find_object_class(o.cls);
    const Box2 b = Box2::from_centre(o.position, o.yaw, std::max(o.size.x, 0.08), std::max(o.size.y, 0.08));
    auto pts = fill_box(b, sc(cls ? cls->colour : hal::Rgb{128, 128, 128}));
    cv::polylines(m, pts, true, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  }
  // Names last so that nothing covers them.
  for (const auto& r : s.rooms) {
    if (r.polygon.empty()) continue;
    double cx = 0, cy = 0;
    for (const auto& p : r.polygon) cx += p.x, cy += p.y;
    const cv::Point c = px({cx / r.polygon.size(), cy / r.polygon.size()});
    centred_text(m, r.name, c, 0.55, cv::Scalar(60, 60, 60), 1);
    if (!r.type.empty() && r.type != r.name) centred_text(m, "(" + r.type + ")", {c.x, c.y + 18}, 0.4, cv::Scalar(100, 100, 100));
  }
  if (style_.object_labels)
    for (const auto& o : s.objects) {
      const hal::ObjectClass* cls = hal::find_object_class(o.cls);
      const cv::Point c = px(o.position);
      const double half = std::max(o.size.x, o.size.y) / 2 * style_.px_per_m;
      centred_text(m, std::string(cls ? cls->label : std::string_view(o.cls)), {c.x, c.y - static_cast<int>(half) - 8},
                   0.38, cv::Scalar(20, 20, 20));
    }
  for (const auto& d : world_.doors())
    centred_text(m, d.id(), px({(d.hinge().x + d.latch().x) / 2 + d.normal().x * 0.35,
                               (d.hinge().y + d.latch().y) / 2 + d.normal().y * 0.35}),
                 0.33, cv::Scalar(110, 60, 0));
  return to_image(m);
}

hal::Image TopdownRenderer::render() const {
  hal::Image img = static_layer();
  for (const auto& r : world_.scenario().robots) draw_robot(img, r.id, {r.x, r.y, 0, r.yaw});
  return img;
}

std::vector<double> TopdownRenderer::door_key() const {
  std::vector<double> k;
  for (const auto& d : world_.doors()) {
    const Box2 b = d.panel_box();
    k.insert(k.end(), {d.phase() == DoorPhase::Open ? 1.0 : 0.0, b.cx, b.cy, b.ux, b.uy, b.hx, b.hy});
  }
  return k;
}

const hal::Image& TopdownRenderer::static_layer() const {
  auto key = door_key();
  if (!have_static_ || key != static_key_) {
    static_cache_ = render_static();
    static_key_ = std::move(key);
    have_static_ = true;
  }
  return static_cache_;
}

hal::Image TopdownRenderer::render_bodies() const {
  hal::Image img = static_layer();
  for (const auto& b : world_.bodies()) draw_robot(img, b->robot_id(), b->pose());
  return img;
}

void TopdownRenderer::draw_robot(hal::Image& img, int id, const hal::Pose& pose) const {
  cv::Mat m(img.height, img.width, CV_8UC3, img.rgb.data());
  const hal::Vec2 c = to_pixel({pose.x, pose.y});
  const cv::Point pc(static_cast<int>(c.x), static_cast<int>(c.y));
  const int r = std::max(6, static_cast<int>(0.3 * style_.px_per_m));
  const cv::Scalar col = sc(robot_colour(id));
  cv::circle(m, pc, r, col, cv::FILLED, cv::LINE_AA);
  cv::circle(m, pc, r, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const cv::Point tip(pc.x + static_cast<int>(1.8 * r * std::cos(pose.yaw)), pc.y - static_cast<int>(1.8 * r * std::sin(pose.yaw)));
  cv::line(m, pc, tip, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  centred_text(m, std::to_string(id), pc, 0.45, cv::Scalar(255, 255, 255), 1, false);
}

void TopdownRenderer::overlay_tracks(hal::Image& img, const std::map<int, std::vector<hal::Vec2>>& tracks) const {
  cv::Mat m(img.height, img.width, CV_8UC3, img.rgb.data());
  for (const auto& [id, pts] : tracks) {
    if (pts.empty()) continue;
    std::vector<cv::Point> line;
    for (const auto& p : pts) {
      const hal::Vec2 q = to_pixel(p);
      line.emplace_back(static_cast<int>(q.x), static_cast<int>(q.y));
    }
    cv::polylines(m, line, false, sc(robot_colour(id)), 2, cv::LINE_AA);
    cv::circle(m, line.back(), 4, sc(robot_colour(id)), cv::FILLED, cv::LINE_AA);
  }
}

}  // namespace dvlc::sim
