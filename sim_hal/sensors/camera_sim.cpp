#include "sim_hal/sensors/camera_sim.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim_hal/sensors/object_painter.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

namespace {
// Low-saturation room tints (under 25 % saturation, far from every class colour).
constexpr hal::Rgb kRoomTints[] = {{236, 214, 180}, {180, 204, 232}, {190, 226, 180}, {236, 194, 194},
                                   {206, 192, 236}, {230, 230, 176}, {180, 226, 218}, {226, 200, 232},
                                   {214, 214, 214}};
constexpr int kTints = sizeof(kRoomTints) / sizeof(kRoomTints[0]);
constexpr hal::Rgb kNoRoomWall{205, 205, 200};
constexpr hal::Rgb kNoRoomFloor{150, 150, 146};
constexpr hal::Rgb kCeiling{238, 238, 232};
constexpr hal::Rgb kClosedFrame{108, 98, 90};
constexpr hal::Rgb kUnknownObject{128, 128, 128};
constexpr double kLightX = 0.6, kLightY = 0.8;

inline uint8_t scale8(uint8_t c, double f) { return static_cast<uint8_t>(std::clamp(c * f + 0.5, 0.0, 255.0)); }
inline hal::Rgb scaled(hal::Rgb c, double f) { return {scale8(c.r, f), scale8(c.g, f), scale8(c.b, f)}; }
inline double distance_factor(double d) { return std::clamp(1.0 - 0.03 * d, 0.6, 1.0); }
}  // namespace

CameraSim::CameraSim(const World& world, CameraParams params)
    : world_(world), params_(params), caster_(world.obstacles()) {
  const auto& s = world_.scenario();
  const double c = params_.room_cell;
  rnx_ = std::max(1, static_cast<int>(std::ceil(s.size.x / c)));
  rny_ = std::max(1, static_cast<int>(std::ceil(s.size.y / c)));
  room_raster_.assign(static_cast<size_t>(rnx_) * rny_, -1);
  for (int iy = 0; iy < rny_; ++iy)
    for (int ix = 0; ix < rnx_; ++ix) {
      const Vec2 p{(ix + 0.5) * c, (iy + 0.5) * c};
      for (size_t r = 0; r < s.rooms.size(); ++r)
        if (point_in_polygon(p, s.rooms[r].polygon)) {
          room_raster_[static_cast<size_t>(iy) * rnx_ + ix] = static_cast<int16_t>(r);
          break;
        }
    }
}

std::vector<hal::CameraInfo> CameraSim::standard_rig(double mount_height, int width, int height) {
  std::vector<hal::CameraInfo> rig;
  const char* names[] = {"front", "left", "back", "right"};
  for (int i = 0; i < 4; ++i) {
    hal::CameraInfo c;
    c.name = names[i];
    c.yaw_offset = i == 3 ? -M_PI / 2 : i * M_PI / 2;
    c.width = width;
    c.height = height;
    c.mount_height = mount_height;
    rig.push_back(c);
  }
  return rig;
}

int CameraSim::room_index_at(double x, double y) const {
  const int ix = static_cast<int>(x / params_.room_cell), iy = static_cast<int>(y / params_.room_cell);
  if (x < 0 || y < 0 || ix >= rnx_ || iy >= rny_) return -1;
  return room_raster_[static_cast<size_t>(iy) * rnx_ + ix];
}

hal::Rgb CameraSim::wall_colour(int room, double distance, double facing) const {
  const hal::Rgb base = room < 0 ? kNoRoomWall : kRoomTints[room % kTints];
  return scaled(base, (0.72 + 0.28 * facing) * distance_factor(distance));
}

hal::Rgb CameraSim::floor_colour(int room, double distance) const {
  const hal::Rgb base = room < 0 ? kNoRoomFloor : kRoomTints[room % kTints];
  return scaled(base, 0.66 * distance_factor(distance * 0.7));
}

void CameraSim::prepare(const hal::CameraInfo& info) {
  if (info.width == width_ && info.height == height_ && info.hfov == hfov_) return;
  width_ = info.width;
  height_ = info.height;
  hfov_ = info.hfov;
  const double f = (width_ / 2.0) / std::tan(hfov_ / 2);
  col_angle_.resize(width_);
  col_k_.resize(width_);
  for (int u = 0; u < width_; ++u) {
    const double a = (width_ / 2.0 - u - 0.5) / f;
    col_angle_[u] = std::atan(a);
    col_k_[u] = 1.0 / (f * std::sqrt(1 + a * a));
  }
  filled_.assign(height_, 0);
}

void CameraSim::render(const hal::Pose& body, const hal::CameraInfo& info, hal::Image& img, InstanceImage* ids_out,
                       hal::Time stamp) {
  prepare(info);
  const int W = width_, H = height_;
  img.stamp = stamp;
  img.width = W;
  img.height = H;
  img.rgb.resize(static_cast<size_t>(W) * H * 3);
  std::vector<uint16_t>& ids = ids_out ? ids_out->ids : scratch_ids_;
  ids.resize(static_cast<size_t>(W) * H);
  if (ids_out) {
    ids_out->stamp = stamp;
    ids_out->width = W;
    ids_out->height = H;
  }
  ++stats_.frames;
  const ObstacleMap& map = world_.obstacles();
  const auto& doors = world_.doors();
  const auto& objects = world_.scenario().objects;
  const double h = body.z + info.mount_height;
  const double yaw = body.yaw + info.yaw_offset;
  const Vec2 o{body.x, body.y};
  const double half = H / 2.0 - 0.5;
  uint8_t* px = img.rgb.data();
  uint16_t* idp = ids.data();
  const size_t row_stride = static_cast<size_t>(W);

  // Per row, the distance of the surface painted there: a box entered later
  // (farther) still shows over the far part of a nearer box's top face (a cup
  // standing on a table), never over its front face.
  std::vector<float> depth(static_cast<size_t>(H), 0.0f);
  for (int u = 0; u < W; ++u) {
    const double az = yaw + col_angle_[u];
    const Vec2 d{std::cos(az), std::sin(az)};
    caster_.cast(o, d, 1e3, kMaskAll, hits_);
    const double k = col_k_[u];
    std::fill(filled_.begin(), filled_.end(), 0);
    int remaining = H;
    double max_depth = 0;
    auto put = [&](int v, hal::Rgb c, uint16_t id) {
      const size_t i = static_cast<size_t>(v) * row_stride + u;
      uint8_t* p = px + i * 3;
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      idp[i] = id;
    };
    for (const RayHit& hit : hits_) {
      if (remaining == 0 && hit.t_in >= max_depth) break;
      const double din = std::max<double>(hit.t_in, 1e-3), dout = std::max<double>(hit.t_out, din);
      const double tlo = hit.z0 < h ? (hit.z0 - h) / din : (hit.z0 - h) / dout;
      const double thi = hit.z1 > h ? (hit.z1 - h) / din : (hit.z1 - h) / dout;
      const int v0 = std::max(0, static_cast<int>(std::ceil(half - thi / k)));
      const int v1 = std::min(H - 1, static_cast<int>(std::floor(half - tlo / k)));
      if (v0 > v1) continue;
      const Primitive& p = map.prim(static_cast<int>(hit.prim));
      const uint16_t id = static_cast<uint16_t>(p.instance);
      hal::Rgb c;
      std::optional<ObjectPainter> painter;  // objects with a colour band or a dial
      bool handle_check = false;
      double handle_s = 0, s_hit = 0;
      switch (p.kind) {
        case kPrimWall: {
          const double back = std::max(0.0, hit.t_in - 0.1);
          const int room = room_index_at(o.x + d.x * back, o.y + d.y * back);
          const double nx = hit.face == 0 ? p.box.ux : -p.box.uy, ny = hit.face == 0 ? p.box.uy : p.box.ux;
          c = wall_colour(room, hit.t_in, std::abs(nx * kLightX + ny * kLightY));
          break;
        }
        case kPrimDoorPanel: {
          const DoorModel& door = doors[p.index];
          if (door.phase() == DoorPhase::Open) {
            c = hal::kOpenDoorColour;
          } else {
            c = hal::kClosedDoorColour;
            handle_check = true;
            const double hx = o.x + d.x * hit.t_in - door.hinge().x, hy = o.y + d.y * hit.t_in - door.hinge().y;
            s_hit = hx * p.box.ux + hy * p.box.uy;
            handle_s = door.width() - door.params().handle_inset;
          }
          break;
        }
        case kPrimDoorFrame:
          c = doors[p.index].phase() == DoorPhase::Open ? hal::kOpenDoorColour : kClosedFrame;
          break;
        case kPrimObject: {
          const hal::ObjectClass* cls = hal::find_object_class(objects[p.index].cls);
          c = cls ? cls->colour : kUnknownObject;
          const Object& obj = objects[p.index];
          if (!obj.color.empty() || !obj.shows.empty()) {
            painter.emplace(obj, c, hit.z0, hit.z1);
            if (painter->plain()) painter.reset();
            else painter->set_hit(p.box, {o.x + d.x * din, o.y + d.y * din}, hit.face, o);
          }
          break;
        }
      }
      const bool in_handle_band = handle_check && std::abs(s_hit - handle_s) < 0.07;
      const double handle_z = in_handle_band ? doors[p.index].params().handle_height : 0;
      for (int v = v0; v <= v1; ++v) {
        const double tr = (half - v) * k;  // the row's slope
        double dv = din;                   // front face; a top or bottom face lies farther in
        if (tr < 0 && h + tr * din > hit.z1) dv = (hit.z1 - h) / tr;
        else if (tr > 0 && h + tr * din < hit.z0) dv = (hit.z0 - h) / tr;
        if (filled_[v] && dv >= depth[v]) continue;
        if (!filled_[v]) {
          filled_[v] = 1;
          --remaining;
        }
        depth[v] = static_cast<float>(dv);
        max_depth = std::max(max_depth, dv);
        hal::Rgb cv = c;
        if (painter) cv = painter->at(h + (half - v) * k * din);
        if (in_handle_band) {
          const double z = h + (half - v) * k * din;
          if (std::abs(z - handle_z) < 0.05) cv = hal::kDoorHandleColour;
        }
        put(v, cv, id);
      }
    }
    if (remaining == 0) continue;
    for (int v = 0; v < H; ++v) {
      if (filled_[v]) continue;
      const double t = (half - v) * k;
      if (t < 0) {
        const double dist = h / -t;
        const int room = room_index_at(o.x + d.x * dist, o.y + d.y * dist);
        put(v, floor_colour(room, dist), 0);
      } else {
        const double dist = t > 0 ? (kWallHeight - h) / t : 1e3;
        put(v, scaled(kCeiling, 0.8 + 0.2 * distance_factor(dist)), 0);
      }
    }
  }
  if (params_.labels) draw_labels(img, ids);
}

void CameraSim::draw_labels(hal::Image& img, const std::vector<uint16_t>& ids) {
  const auto& objects = world_.scenario().objects;
  if (objects.empty()) return;
  struct Bbox {
    int u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1, n = 0;
  };
  std::vector<Bbox> boxes(objects.size());
  const int W = img.width, H = img.height;
  for (int v = 0; v < H; ++v) {
    const uint16_t* row = ids.data() + static_cast<size_t>(v) * W;
    for (int u = 0; u < W; ++u) {
      const uint32_t id = row[u];
      if (id < kObjectIdBase || id - kObjectIdBase >= objects.size()) continue;
      Bbox& b = boxes[id - kObjectIdBase];
      b.u0 = std::min(b.u0, u);
      b.u1 = std::max(b.u1, u);
      b.v0 = std::min(b.v0, v);
      b.v1 = std::max(b.v1, v);
      ++b.n;
    }
  }
  cv::Mat rgb(H, W, CV_8UC3, img.rgb.data());
  for (size_t i = 0; i < objects.size(); ++i) {
    const Bbox& b = boxes[i];
    if (b.n < 150 || !objects[i].shows.empty()) continue;  // a dial is its own label
    const hal::ObjectClass* cls = hal::find_object_class(objects[i].cls);
    const std::string text(cls ? cls->label : std::string_view(objects[i].cls));
    const int bw = b.u1 - b.u0 + 1, bh = b.v1 - b.v0 + 1;
    int base = 0;
    const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_PLAIN, 1.0, 1, &base);
    const double scale = std::min(1.2, (bw - 4.0) / ts.width);
    if (scale < 0.7 || ts.height * scale + 6 > bh) continue;
    const int tw = static_cast<int>(ts.width * scale), th = static_cast<int>(ts.height * scale);
    cv::Mat mask(th + 6, tw + 4, CV_8U, cv::Scalar(0));
    cv::putText(mask, text, {2, th + 2}, cv::FONT_HERSHEY_PLAIN, scale, cv::Scalar(255), 1, cv::LINE_8);
    const hal::Rgb col = cls ? cls->colour : kUnknownObject;
    const bool dark_text = 0.299 * col.r + 0.587 * col.g + 0.114 * col.b > 140;
    const cv::Vec3b ink = dark_text ? cv::Vec3b(0, 0, 0) : cv::Vec3b(255, 255, 255);
    const int ou = b.u0 + (bw - mask.cols) / 2, ov = b.v0 + 2;
    const uint16_t want = static_cast<uint16_t>(kObjectIdBase + i);
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x) {
        const int u = ou + x, v = ov + y;
        if (u < 0 || v < 0 || u >= W || v >= H || !mask.at<uint8_t>(y, x)) continue;
        if (ids[static_cast<size_t>(v) * W + u] != want) continue;
        const cv::Vec3b& under = rgb.at<cv::Vec3b>(v, u);
        if (under[0] != col.r || under[1] != col.g || under[2] != col.b) continue;  // not over a colour band
        rgb.at<cv::Vec3b>(v, u) = ink;
      }
    ++stats_.labels;
  }
}

}  // namespace dvlc::sim
