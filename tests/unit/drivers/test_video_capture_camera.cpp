// Camera over cv::VideoCapture: a missing device is a clear error; frames
// from a video file written here (MJPG .avi) come out RGB, sized and stamped.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "drivers/camera/video_capture_camera.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

namespace {

VideoCaptureConfig config(const std::string& source, int w = 64, int h = 48) {
  VideoCaptureConfig c;
  c.info.name = "front";
  c.info.width = w;
  c.info.height = h;
  c.source = source;
  return c;
}

// Writes a 64x48 MJPG .avi: frame i is solid (R,G,B) = (200, 20*i, 10); "" if unsupported.
std::string write_video(int frames) {
  const auto path = (std::filesystem::temp_directory_path() /
                     ("dvlc_cam_" + std::to_string(::getpid()) + ".avi")).string();
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48), true);
  if (!w.isOpened()) return "";
  for (int i = 0; i < frames; ++i) w.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20 * i, 200)));  // BGR
  w.release();
  cv::VideoCapture probe(path);
  if (!probe.isOpened()) return "";
  return path;
}

}  // namespace

TEST(VideoCaptureCamera, MissingDeviceIsAClearError) {
  hal::ManualClock clock;
  SetupStatus st;
  auto cam = VideoCaptureCamera::open(config("/dev/video99"), clock, st);
  EXPECT_FALSE(cam);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("camera 'front'"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("/dev/video99 does not exist"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("v4l2-ctl"), std::string::npos) << st.message;
}

TEST(VideoCaptureCamera, MissingFileAndEmptySource) {
  hal::ManualClock clock;
  SetupStatus st;
  EXPECT_FALSE(VideoCaptureCamera::open(config("/nonexistent/video.avi"), clock, st));
  EXPECT_NE(st.message.find("does not exist"), std::string::npos);
  EXPECT_FALSE(VideoCaptureCamera::open(config(""), clock, st));
  EXPECT_NE(st.message.find("no source"), std::string::npos);
  EXPECT_EQ(check_video_device("/dev/null"), "");  // a readable character device
  EXPECT_NE(check_video_device("/proc/self/status").find("not a character device"), std::string::npos);
}

TEST(VideoCaptureCamera, ReadsFramesFromAVideoFile) {
  const std::string path = write_video(5);
  if (path.empty()) GTEST_SKIP() << "this OpenCV build cannot write and read MJPG .avi (no MJPEG backend)";
  hal::ManualClock clock(3s);
  auto cfg = config(path, 32, 24);  // half size: frames are resized
  cfg.mode = CaptureMode::OnDemand;
  SetupStatus st;
  auto cam = VideoCaptureCamera::open(cfg, clock, st);
  ASSERT_TRUE(cam) << st.message;
  EXPECT_EQ(cam->health(), CameraHealth::NoFrameYet);
  for (int i = 0; i < 5; ++i) {
    clock.advance(100ms);
    auto img = cam->latest();
    ASSERT_TRUE(img.has_value()) << "frame " << i;
    EXPECT_EQ(img->width, 32);
    EXPECT_EQ(img->height, 24);
    EXPECT_EQ(img->stamp, hal::Time(3s) + (i + 1) * 100ms);
    const uint8_t* px = img->at(16, 12);
    EXPECT_NEAR(px[0], 200, 12);  // R
    EXPECT_NEAR(px[1], 20 * i, 12);
    EXPECT_NEAR(px[2], 10, 12);
  }
  EXPECT_EQ(cam->health(), CameraHealth::Streaming);
  // End of the file: the last frame stays, the camera reports it stopped.
  auto again = cam->latest();
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->stamp, hal::Time(3500ms));
  EXPECT_EQ(cam->health(), CameraHealth::Stalled);
  EXPECT_NE(cam->status().find("stopped delivering"), std::string::npos) << cam->status();
  EXPECT_EQ(cam->stats().frames, 5u);
  EXPECT_EQ(cam->stats().resized, 5u);
  std::filesystem::remove(path);
}

TEST(VideoCaptureCamera, BackgroundModeDeliversFrames) {
  const std::string path = write_video(3);
  if (path.empty()) GTEST_SKIP() << "this OpenCV build cannot write and read MJPG .avi (no MJPEG backend)";
  hal::ManualClock clock(1s);
  SetupStatus st;
  auto cam = VideoCaptureCamera::open(config(path), clock, st);
  ASSERT_TRUE(cam) << st.message;
  std::optional<hal::Image> img;
  for (int i = 0; i < 200 && !(img = cam->latest()); ++i) std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(img.has_value());
  EXPECT_EQ(img->width, 64);
  EXPECT_EQ(img->stamp, hal::Time(1s));
  std::filesystem::remove(path);
}
