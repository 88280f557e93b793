#pragma once
// The kinematic description of a six-joint arm (standard Denavit-Hartenberg
// parameters) and its forward kinematics. It is part of the Arm interface:
// the arm planner and the simulated arm use the same description.
#include <array>
#include <cmath>

#include "hal/actuators.hpp"

namespace dvlc::hal {

struct DhJoint {
  double a = 0;       // link length (m)
  double d = 0;       // link offset (m)
  double alpha = 0;   // link twist (rad)
  double offset = 0;  // joint angle offset (rad)
  double lower = -M_PI;
  double upper = M_PI;
  double max_velocity = 1.0;  // rad/s
};

// Row-major homogeneous transform.
struct Transform {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double operator()(int r, int c) const { return m[r * 4 + c]; }
  double& operator()(int r, int c) { return m[r * 4 + c]; }
  Transform operator*(const Transform& o) const {
    Transform t;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += (*this)(r, k) * o(k, c);
        t(r, c) = s;
      }
    return t;
  }
  double x() const { return m[3]; }
  double y() const { return m[7]; }
  double z() const { return m[11]; }
};

inline Transform dh_transform(const DhJoint& j, double q) {
  const double th = q + j.offset;
  const double ct = std::cos(th), st = std::sin(th), ca = std::cos(j.alpha), sa = std::sin(j.alpha);
  Transform t;
  t.m = {ct, -st * ca, st * sa, j.a * ct, st, ct * ca, -ct * sa, j.a * st, 0, sa, ca, j.d, 0, 0, 0, 1};
  return t;
}

struct ArmModel {
  std::array<DhJoint, kArmJoints> joints{};
  // Arm base in the body frame (x forward, z up).
  double mount_x = 0.0, mount_y = 0.0, mount_z = 0.0;

  bool within_limits(const JointVector& q) const {
    for (int i = 0; i < kArmJoints; ++i)
      if (!(q[i] >= joints[i].lower && q[i] <= joints[i].upper)) return false;
    return true;
  }

  // Transform of every link frame (index 0 = arm base, 6 = end effector) in
  // the body frame.
  std::array<Transform, kArmJoints + 1> link_frames(const JointVector& q) const {
    std::array<Transform, kArmJoints + 1> f;
    f[0].m[3] = mount_x;
    f[0].m[7] = mount_y;
    f[0].m[11] = mount_z;
    for (int i = 0; i < kArmJoints; ++i) f[i + 1] = f[i] * dh_transform(joints[i], q[i]);
    return f;
  }

  Transform forward_kinematics(const JointVector& q) const { return link_frames(q)[kArmJoints]; }

  // The default arm of the mobile manipulator: a UR5-like 6R arm scaled to a
  // 0.85 m reach, mounted 0.45 m above the base centre.
  static ArmModel default_manipulator() {
    ArmModel m;
    const double h = M_PI / 2;
    m.joints = {DhJoint{0.0, 0.089, h, 0, -2 * M_PI, 2 * M_PI, 1.5},
                DhJoint{-0.425, 0.0, 0, 0, -M_PI, M_PI, 1.5},
                DhJoint{-0.392, 0.0, 0, 0, -M_PI, M_PI, 1.5},
                DhJoint{0.0, 0.109, h, 0, -2 * M_PI, 2 * M_PI, 2.0},
                DhJoint{0.0, 0.095, -h, 0, -2 * M_PI, 2 * M_PI, 2.0},
                DhJoint{0.0, 0.082, 0, 0, -2 * M_PI, 2 * M_PI, 2.0}};
    m.mount_x = 0.1;
    m.mount_z = 0.45;
    return m;
  }
};

}  // namespace dvlc::hal
