#include "onboard/reasoning/scene_text.hpp"

#include <algorithm>
#include <map>

#include "hal/attribute_colours.hpp"
#include "hal/object_vocabulary.hpp"
#include "onboard/perception/image_analysis.hpp"
#include "onboard/perception/object_attributes.hpp"

namespace dvlc::onboard {

namespace {

constexpr hal::Rgb kSchematicBackground{200, 200, 196};

// The class most of the pixels right under a box belong to, if most do.
std::string support_under(const hal::Image& img, const BoundingBox& b) {
  std::map<std::string, int> n;
  int total = 0;
  for (int v = std::max(0, b.y_max); v < std::min(img.height, b.y_max + kSupportRows); ++v)
    for (int u = std::max(0, b.x_min); u < std::min(img.width, b.x_max); ++u) {
      const uint8_t* p = img.at(u, v);
      const hal::Rgb c{p[0], p[1], p[2]};
      if (hal::attribute_colour_of(c)) continue;
      ++total;
      if (const auto* cls = hal::object_class_by_colour(c)) ++n[std::string(cls->name)];
    }
  for (const auto& [cls, k] : n)
    if (k * 1.0 >= kRestsOnFraction * total) return cls;
  return "";
}

hal::Rgb colour_of(const std::string& name) {
  if (name == "closed door") return hal::kClosedDoorColour;
  if (name == "door handle") return hal::kDoorHandleColour;
  if (name == "open door") return hal::kOpenDoorColour;
  if (const auto* c = hal::find_object_class(name)) return c->colour;
  return kSchematicBackground;
}

void fill(hal::Image& img, int x0, int y0, int x1, int y1, hal::Rgb c) {
  for (int v = std::max(0, y0); v < std::min(img.height, y1); ++v)
    for (int u = std::max(0, x0); u < std::min(img.width, x1); ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
}

}  // namespace

Json describe_image(const hal::Image& img) {
  Json d = {{"width", img.width}, {"height", img.height}, {"detections", Json::array()}};
  if (img.empty()) return d;
  for (const auto& b : find_colour_blobs(img)) {
    Json o = {{"object", b.cls ? std::string(b.cls->name) : b.name},
              {"box", {b.box.x_min, b.box.y_min, b.box.x_max, b.box.y_max}},
              {"pixels", b.pixels}};
    if (b.cls) {
      if (auto c = colour_attribute(img, b.box)) o["colour"] = *c;
      if (auto s = support_under(img, b.box); !s.empty() && s != b.cls->name) o["on"] = s;
    }
    d["detections"].push_back(o);
  }
  return d;
}

void make_text_only(ReasonerRequest& req) {
  if (req.images.empty()) return;
  Json all = Json::array();
  for (const auto& img : req.images) all.push_back(img.empty() ? Json() : describe_image(img));
  req.user["image_descriptions"] = all;
  req.images.clear();
}

std::vector<hal::Image> imagine_images(const Json& descriptions) {
  std::vector<hal::Image> out;
  if (!descriptions.is_array()) return out;
  for (const auto& d : descriptions) {
    hal::Image img;
    if (!d.is_object()) {
      out.push_back(img);
      continue;
    }
    img.width = std::clamp(d.value("width", 0), 0, 4096);
    img.height = std::clamp(d.value("height", 0), 0, 4096);
    img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
    fill(img, 0, 0, img.width, img.height, kSchematicBackground);
    const Json dets = d.value("detections", Json::array());
    // Largest first, as detected: smaller ones (a handle on its door) end on top.
    for (const auto& o : dets) {
      const Json box = o.value("box", Json::array());
      if (!box.is_array() || box.size() != 4 || !box[0].is_number_integer()) continue;
      const int x0 = box[0], y0 = box[1], x1 = box[2], y1 = box[3];
      const std::string name = o.value("object", "");
      if (o.contains("on") && o["on"].is_string()) fill(img, x0, y1, x1, y1 + kSupportRows, colour_of(o["on"]));
      if (o.contains("colour") && o["colour"].is_string())
        if (const auto* a = hal::find_attribute_colour(o["colour"].get<std::string>()))
          fill(img, x0, y0 - std::max(2, (y1 - y0) / 2), x1, y0, a->shade);
      fill(img, x0, y0, x1, y1, colour_of(name));
    }
    out.push_back(std::move(img));
  }
  return out;
}

}  // namespace dvlc::onboard
