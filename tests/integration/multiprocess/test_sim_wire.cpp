// The simulator link's payload codecs (sim_hal/server/sim_wire.hpp): round
// trips, quantisation bounds, and refusal of truncated or corrupt payloads.
#include <gtest/gtest.h>

#include <random>

#include "sim_hal/server/remote_actuators.hpp"
#include "sim_hal/server/sim_wire.hpp"

namespace dvlc::sim {
namespace {

TEST(SimWire, BodyStateRoundTrip) {
  BodyState b;
  b.pose = {1.25, -3.5, 1.5, 0.75};
  b.moving = true;
  b.has_arm = true;
  b.joints = {0.1, -2.0, 2.4, -0.4, 1.57, 0.0};
  b.gripper_closed = true;
  auto d = decode_body(encode(b));
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->pose.x, 1.25);
  EXPECT_DOUBLE_EQ(d->pose.yaw, 0.75);
  EXPECT_TRUE(d->moving);
  EXPECT_TRUE(d->gripper_closed);
  EXPECT_FALSE(d->arm_moving);
  EXPECT_DOUBLE_EQ(d->joints[4], 1.57);
  auto bytes = encode(b);
  bytes.resize(bytes.size() - 3);
  EXPECT_FALSE(decode_body(bytes));
}

TEST(SimWire, LidarQuantisedToMillimetresAndCompressed) {
  LidarFrame f;
  f.max_range = 20;
  f.mount_height = 0.5;
  f.scan.stamp = hal::Time(123456789);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-19.0f, 19.0f);
  for (int i = 0; i < 14400; ++i) {
    f.scan.points.push_back({u(rng), u(rng), u(rng) / 10});
    f.scan.ring.push_back(static_cast<uint8_t>(i % 16));
  }
  const auto bytes = encode(f);
  EXPECT_LT(bytes.size(), 14400u * 12u / 2u);  // well under the float size
  auto d = decode_lidar(bytes);
  ASSERT_TRUE(d);
  ASSERT_EQ(d->scan.points.size(), f.scan.points.size());
  EXPECT_EQ(d->scan.stamp, f.scan.stamp);
  EXPECT_DOUBLE_EQ(d->mount_height, 0.5);
  for (size_t i = 0; i < f.scan.points.size(); i += 97) {
    EXPECT_NEAR(d->scan.points[i].x, f.scan.points[i].x, 0.0006);
    EXPECT_NEAR(d->scan.points[i].z, f.scan.points[i].z, 0.0006);
    EXPECT_EQ(d->scan.ring[i], f.scan.ring[i]);
  }
  auto bad = bytes;
  bad[bad.size() - 5] ^= 0xff;
  auto c = decode_lidar(bad);
  EXPECT_TRUE(!c || c->scan.points.size() == f.scan.points.size());  // zlib catches it or the size does
  bad.resize(bad.size() / 2);
  EXPECT_FALSE(decode_lidar(bad));
}

TEST(SimWire, CameraFrameRoundTripWithGeometry) {
  CameraFrame f;
  f.index = 2;
  f.info = {"back", 3.14159, 1.5708, 320, 240, 1.0};
  f.image.stamp = hal::Time(5);
  f.image.width = 320;
  f.image.height = 240;
  f.image.rgb.assign(320 * 240 * 3, 0);
  for (size_t i = 0; i < f.image.rgb.size(); ++i) f.image.rgb[i] = static_cast<uint8_t>((i / 960) % 7 * 30);
  const auto bytes = encode(f);
  EXPECT_LT(bytes.size(), f.image.rgb.size() / 10);  // flat rendered colours compress well
  auto d = decode_camera(bytes);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->index, 2);
  EXPECT_EQ(d->info.name, "back");
  EXPECT_DOUBLE_EQ(d->info.mount_height, 1.0);
  EXPECT_EQ(d->image.rgb, f.image.rgb);
  CameraFrame g = f;
  g.image.width = 1 << 20;
  g.image.height = 1 << 20;
  g.image.rgb.clear();
  EXPECT_FALSE(decode_camera(encode(g)));
}

TEST(SimWire, CommandsRoundTripAndNonFiniteRefused) {
  auto fc = decode_flight(encode(FlightCommand{0.5, -0.25, 0.0, 0.1, false}));
  ASSERT_TRUE(fc);
  EXPECT_DOUBLE_EQ(fc->vy, -0.25);
  EXPECT_FALSE(decode_flight(encode(FlightCommand{std::nan(""), 0, 0, 0, false})));
  auto bc = decode_base(encode(BaseCommand{0.3, -0.2, false}));
  ASSERT_TRUE(bc);
  EXPECT_DOUBLE_EQ(bc->omega, -0.2);
  ArmCommand a;
  a.has_target = true;
  a.target = {0, 0.5, 0, 0, 0, 0};
  a.gripper_closed = true;
  auto ac = decode_arm(encode(a));
  ASSERT_TRUE(ac);
  EXPECT_TRUE(ac->has_target && ac->gripper_closed && !ac->stop);
  EXPECT_DOUBLE_EQ(ac->target[1], 0.5);
  EXPECT_EQ(decode_text(encode_text("{\"a\":1}")), "{\"a\":1}");
}

TEST(RemoteActuators, LimitsClampedAndCommandsTakenOnce) {
  RemoteFlight f(2.0, 1.0);
  f.command(3.0, 4.0, 0, 0);  // 5 m/s asked
  auto c = f.take();
  ASSERT_TRUE(c);
  EXPECT_NEAR(std::hypot(c->vx, c->vy), 2.0, 1e-9);
  EXPECT_FALSE(f.take());
  RemoteBase b(0.8, 1.5);
  b.command(2.0, -3.0);
  auto bc = b.take();
  ASSERT_TRUE(bc);
  EXPECT_DOUBLE_EQ(bc->v, 0.8);
  EXPECT_DOUBLE_EQ(bc->omega, -1.5);
  RemoteArm arm(hal::ArmModel::default_manipulator());
  EXPECT_FALSE(arm.command_joints({0, 4.0, 0, 0, 0, 0}));  // beyond joint 2's limit
  EXPECT_FALSE(arm.take());
  EXPECT_TRUE(arm.command_joints({0, 0.5, 0, 0, 0, 0}));
  EXPECT_EQ(arm.state(), hal::ActuatorState::Moving);
  ASSERT_TRUE(arm.take());
}

}  // namespace
}  // namespace dvlc::sim
