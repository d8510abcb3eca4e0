// The blade's control pitch as a motion of its frame (docs/theory-beam.md §1): the blade turns about i_b
// through its root, which stays fixed in the rotating hub frame. Updates the frame-dependent
// geometry of every element and point, and the frame's angular velocity and acceleration.
#include <cmath>

#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_model.hpp"

namespace rota::beam {
namespace {

Vec3<double> cross3(const Vec3<double>& a, const Vec3<double>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3<double> add(const Vec3<double>& a, const Vec3<double>& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3<double> scale(const Vec3<double>& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Mat3<double> scale3(Mat3<double> a, double s) {
  for (auto& row : a)
    for (double& x : row) x *= s;
  return a;
}

struct FrameMotion {
  Vec3<double> omega, omega_dot, root, accel_offset, velocity_offset, velocity_offset_rate;
};

}  // namespace

void BladeModel::set_pitch(const PitchMotion& m) {
  pitch_ = m;
  const double bp = case_.rotor.precone_deg * M_PI / 180.0, e1 = case_.rotor.root_offset;
  const Mat3<double> Tbr = blade_from_rotating(bp, m.angle);
  // d Tbr / d theta = S Tbr (pitch about the blade's own x axis)
  const Mat3<double> S{{{0, 0, 0}, {0, 0, 1}, {0, -1, 0}}};
  const Mat3<double> dTbr = mul(S, Tbr);
  const Vec3<double> k_r = mul(Tbr, Vec3<double>{0.0, 0.0, 1.0}), dk_r = mul(dTbr, Vec3<double>{0.0, 0.0, 1.0});
  // blade-frame components: omega = Omega k_r + theta_dot i_b, and the rate of those components
  FrameMotion f;
  f.omega = add(scale(k_r, omega_), {m.rate, 0.0, 0.0});
  f.omega_dot = add(scale(dk_r, omega_ * m.rate), {m.acceleration, 0.0, 0.0});
  f.root = mul(Tbr, Vec3<double>{e1, 0.0, 0.0});
  const Vec3<double> root_rate = scale(mul(dTbr, Vec3<double>{e1, 0.0, 0.0}), m.rate);
  const Vec3<double> spin = scale(k_r, omega_);
  const Vec3<double> a_root = cross3(spin, cross3(spin, f.root));
  f.accel_offset = add(a_root, scale(add(cross3(f.omega, cross3(f.omega, f.root)), cross3(f.omega_dot, f.root)), -1.0));
  const Vec3<double> ib{1.0, 0.0, 0.0};
  f.velocity_offset = scale(cross3(ib, f.root), -m.rate);
  f.velocity_offset_rate = add(scale(cross3(ib, f.root), -m.acceleration), scale(cross3(ib, root_rate), -m.rate));
  dofs_.omega_blade = f.omega;

  for (Element& e : elements_) {
    e.from_rotating = mul(e.frame, Tbr);
    e.from_rotating_rate = mul(e.frame, scale3(dTbr, m.rate));
    const Vec3<double> origin = mul(e.frame, add(f.root, e.origin_blade));
    auto update = [&](PointData& p) {
      p.origin = origin;
      p.omega_dot = mul(e.frame, f.omega_dot);
      p.accel_offset = mul(e.frame, f.accel_offset);
      p.velocity_offset = mul(e.frame, f.velocity_offset);
      p.velocity_offset_rate = mul(e.frame, f.velocity_offset_rate);
      p.pitch_axis = mul(e.frame, ib);
      p.pitch_rate = m.rate;
      p.pitch_acceleration = m.acceleration;
      const Vec3<double> pos_rot = mul(transpose(e.from_rotating), Vec3<double>{origin[0] + p.x, origin[1], origin[2]});
      p.radius = pos_rot[0];
    };
    for (PointData& p : e.points) update(p);
    if (e.tip_loaded) update(e.tip_point);
  }
}

}  // namespace rota::beam
