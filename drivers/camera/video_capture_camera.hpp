#pragma once
// hal::Camera over OpenCV's cv::VideoCapture: a V4L2 device (/dev/video0),
// a stream URL (rtsp://, http://) or a video file. Frames are converted to
// RGB, resized to the configured size if the device delivers another one,
// and stamped with the injected clock when read.
//
// Two modes: Background (a capture thread keeps the newest frame; latest()
// never blocks — for devices and streams) and OnDemand (latest() reads one
// frame — files, tests). A missing device, one that cannot be opened or one
// that stops delivering frames is reported by open() / status() with what
// to check.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "drivers/can/setup_status.hpp"
#include "hal/clock.hpp"
#include "hal/sensors.hpp"

namespace dvlc::drivers {

using namespace std::chrono_literals;

enum class CaptureMode { Background, OnDemand };

struct VideoCaptureConfig {
  hal::CameraInfo info;           // name, yaw offset, hfov, width, height, mount height
  std::string source;             // /dev/videoN, a URL, or a file
  CaptureMode mode = CaptureMode::Background;
  hal::Duration stale_after = 2s; // no frame for this long: status() says the camera stalled
};

enum class CameraHealth { Streaming, NoFrameYet, Stalled, Failed };
const char* camera_health_name(CameraHealth h);

struct VideoCaptureStats {
  uint64_t frames = 0;
  uint64_t read_failures = 0;
  uint64_t resized = 0;          // frames that came at another size
  hal::Time last_frame{-1};
};

class VideoCaptureCamera final : public hal::Camera {
 public:
  static std::unique_ptr<VideoCaptureCamera> open(const VideoCaptureConfig& cfg, const hal::Clock& clock,
                                                  SetupStatus& status);
  ~VideoCaptureCamera() override;
  VideoCaptureCamera(const VideoCaptureCamera&) = delete;
  VideoCaptureCamera& operator=(const VideoCaptureCamera&) = delete;

  const hal::CameraInfo& info() const override { return cfg_.info; }
  std::optional<hal::Image> latest() override;

  CameraHealth health() const;
  VideoCaptureStats stats() const;
  std::string status() const;

 private:
  struct Impl;
  VideoCaptureCamera(const VideoCaptureConfig& cfg, const hal::Clock& clock, std::unique_ptr<Impl> impl);
  bool read_one();  // reads a frame into latest_ (OnDemand, or the thread)
  void run();

  VideoCaptureConfig cfg_;
  const hal::Clock& clock_;
  std::unique_ptr<Impl> impl_;
  mutable std::mutex mu_;
  std::optional<hal::Image> latest_;
  VideoCaptureStats stats_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> ended_{false};  // the source has no more frames (end of file, device gone)
  std::thread thread_;
};

// Checks a V4L2 device path before opening it: exists, is a character
// device, is readable and writable by this process. "" when fine.
std::string check_video_device(const std::string& path);

}  // namespace dvlc::drivers
