#include "drivers/camera/video_capture_camera.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace dvlc::drivers {

namespace {
constexpr int kMaxConsecutiveFailures = 50;  // then the source is taken as ended

std::string present_devices() {
  std::string out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev", ec)) {
    const auto n = e.path().filename().string();
    if (n.rfind("video", 0) == 0) out += (out.empty() ? "" : " ") + e.path().string();
  }
  return out.empty() ? "none" : out;
}
}  // namespace

struct VideoCaptureCamera::Impl {
  cv::VideoCapture cap;
  cv::Mat bgr, rgb, sized;
};

const char* camera_health_name(CameraHealth h) {
  switch (h) {
    case CameraHealth::Streaming: return "streaming";
    case CameraHealth::NoFrameYet: return "no frame yet";
    case CameraHealth::Stalled: return "stalled";
    case CameraHealth::Failed: return "failed";
  }
  return "?";
}

std::string check_video_device(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return path + " does not exist (video devices present: " + present_devices() +
           "; check the cable and `v4l2-ctl --list-devices`)";
  if (!S_ISCHR(st.st_mode)) return path + " is not a character device";
  if (::access(path.c_str(), R_OK | W_OK) != 0)
    return path + ": permission denied (add the service user to group `video`, SupplementaryGroups=video in the unit)";
  return "";
}

std::unique_ptr<VideoCaptureCamera> VideoCaptureCamera::open(const VideoCaptureConfig& cfg, const hal::Clock& clock,
                                                             SetupStatus& status) {
  const std::string who = "camera '" + cfg.info.name + "': ";
  if (cfg.source.empty()) {
    status = SetupStatus::failure(who + "no source (a /dev/videoN device or a stream URL)");
    return nullptr;
  }
  if (cfg.info.width <= 0 || cfg.info.height <= 0) {
    status = SetupStatus::failure(who + "width and height must be positive");
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  const bool device = cfg.source.rfind("/dev/", 0) == 0;
  if (device) {
    if (auto err = check_video_device(cfg.source); !err.empty()) {
      status = SetupStatus::failure(who + err);
      return nullptr;
    }
    impl->cap.open(cfg.source, cv::CAP_V4L2);
    if (impl->cap.isOpened()) {
      impl->cap.set(cv::CAP_PROP_FRAME_WIDTH, cfg.info.width);
      impl->cap.set(cv::CAP_PROP_FRAME_HEIGHT, cfg.info.height);
      impl->cap.set(cv::CAP_PROP_BUFFERSIZE, 1);  // newest frame, not a queue of old ones
    }
  } else {
    const bool url = cfg.source.find("://") != std::string::npos;
    if (!url && !std::filesystem::exists(cfg.source)) {
      status = SetupStatus::failure(who + cfg.source + " does not exist (a /dev/videoN device, a URL or a video file)");
      return nullptr;
    }
    impl->cap.open(cfg.source, cv::CAP_ANY);
  }
  if (!impl->cap.isOpened()) {
    status = SetupStatus::failure(who + "OpenCV cannot open " + cfg.source +
                                  (device ? " (busy? another process may hold it: `fuser " + cfg.source + "`)"
                                          : " (unsupported format or unreachable stream)"));
    return nullptr;
  }
  status = SetupStatus::success();
  auto cam = std::unique_ptr<VideoCaptureCamera>(new VideoCaptureCamera(cfg, clock, std::move(impl)));
  if (cfg.mode == CaptureMode::Background) cam->thread_ = std::thread([c = cam.get()] { c->run(); });
  return cam;
}

VideoCaptureCamera::VideoCaptureCamera(const VideoCaptureConfig& cfg, const hal::Clock& clock,
                                       std::unique_ptr<Impl> impl)
    : cfg_(cfg), clock_(clock), impl_(std::move(impl)) {}

VideoCaptureCamera::~VideoCaptureCamera() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

bool VideoCaptureCamera::read_one() {
  Impl& m = *impl_;
  if (!m.cap.read(m.bgr) || m.bgr.empty()) {
    std::lock_guard lock(mu_);
    ++stats_.read_failures;
    return false;
  }
  const hal::Time stamp = clock_.now();
  if (m.bgr.channels() == 1) cv::cvtColor(m.bgr, m.rgb, cv::COLOR_GRAY2RGB);
  else cv::cvtColor(m.bgr, m.rgb, cv::COLOR_BGR2RGB);
  const bool resize = m.rgb.cols != cfg_.info.width || m.rgb.rows != cfg_.info.height;
  const cv::Mat* src = &m.rgb;
  if (resize) {
    cv::resize(m.rgb, m.sized, cv::Size(cfg_.info.width, cfg_.info.height), 0, 0, cv::INTER_AREA);
    src = &m.sized;
  }
  hal::Image img;
  img.stamp = stamp;
  img.width = cfg_.info.width;
  img.height = cfg_.info.height;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  for (int v = 0; v < img.height; ++v)
    std::memcpy(img.rgb.data() + static_cast<size_t>(v) * img.width * 3, src->ptr<uint8_t>(v),
                static_cast<size_t>(img.width) * 3);
  std::lock_guard lock(mu_);
  ++stats_.frames;
  if (resize) ++stats_.resized;
  stats_.last_frame = stamp;
  latest_ = std::move(img);
  return true;
}

void VideoCaptureCamera::run() {
  int failures = 0;
  while (!stop_) {
    if (read_one()) {
      failures = 0;
      continue;
    }
    if (++failures >= kMaxConsecutiveFailures) {
      ended_ = true;
      break;
    }
    std::this_thread::sleep_for(20ms);  // I/O edge: back off before retrying the device
  }
}

std::optional<hal::Image> VideoCaptureCamera::latest() {
  if (cfg_.mode == CaptureMode::OnDemand && !ended_) {
    if (!read_one()) ended_ = true;
  }
  std::lock_guard lock(mu_);
  return latest_;
}

CameraHealth VideoCaptureCamera::health() const {
  std::lock_guard lock(mu_);
  if (ended_ && stats_.frames == 0) return CameraHealth::Failed;
  if (stats_.frames == 0) return CameraHealth::NoFrameYet;
  if (ended_ || clock_.now() - stats_.last_frame > cfg_.stale_after) return CameraHealth::Stalled;
  return CameraHealth::Streaming;
}

VideoCaptureStats VideoCaptureCamera::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

std::string VideoCaptureCamera::status() const {
  const auto s = stats();
  const auto h = health();
  std::string out = "camera " + cfg_.info.name + " " + cfg_.source + " " + camera_health_name(h) +
                    " frames=" + std::to_string(s.frames) + " failures=" + std::to_string(s.read_failures);
  if (h == CameraHealth::Stalled || h == CameraHealth::Failed)
    out += ended_ ? " (the source stopped delivering frames: unplugged, stream closed or end of file)"
                  : " (no frame for longer than the stale limit)";
  return out;
}

}  // namespace dvlc::drivers
