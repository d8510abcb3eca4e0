#pragma once
// The frame transformations of docs/theory-beam.md §1, convention {new triad} = [T]{old triad}: a vector's
// components transform as a_new = T a_old. Templated so that they can carry derivatives.
#include <array>
#include <cmath>

namespace rota::beam {

template <typename T>
using Vec3 = std::array<T, 3>;
template <typename T>
using Mat3 = std::array<std::array<T, 3>, 3>;

template <typename T, typename U>
Mat3<T> mul(const Mat3<T>& a, const Mat3<U>& b) {
  Mat3<T> c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      T s(0.0);
      for (int k = 0; k < 3; ++k) s += a[i][k] * b[k][j];
      c[i][j] = s;
    }
  return c;
}
template <typename T>
Mat3<T> transpose(const Mat3<T>& a) {
  Mat3<T> t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}
template <typename T, typename U>
Vec3<T> mul(const Mat3<U>& a, const Vec3<T>& x) {
  Vec3<T> y{};
  for (int i = 0; i < 3; ++i) y[i] = a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2];
  return y;
}
template <typename T>
Mat3<T> to_scalar(const Mat3<double>& a) {
  Mat3<T> t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = T(a[i][j]);
  return t;
}

// Undeformed curvilinear <- element: pretwist beta about e_x (docs/theory-beam.md §1).
template <typename T>
Mat3<T> pretwist_rotation(const T& beta) {
  using std::cos, std::sin;
  const T c = cos(beta), s = sin(beta);
  return {{{T(1.0), T(0.0), T(0.0)}, {T(0.0), c, s}, {T(0.0), -s, c}}};
}

// Deformed <- undeformed curvilinear: Euler angles theta_zeta, then theta_eta, then theta_x (4.2.6).
template <typename T>
Mat3<T> euler_rotation(const T& tx, const T& te, const T& tz) {
  using std::cos, std::sin;
  const T ca = cos(tx), sa = sin(tx), cb = cos(te), sb = sin(te), cc = cos(tz), sc = sin(tz);
  return {{{cb * cc, cb * sc, -sb},
           {-ca * sc + sa * sb * cc, ca * cc + sa * sb * sc, sa * cb},
           {sa * sc + ca * sb * cc, -sa * cc + ca * sb * sc, ca * cb}}};
}

// Blade-fixed <- rotating: precone beta_p about -j_r, then pitch theta_p about the new i (4.2.2).
Mat3<double> blade_from_rotating(double precone, double pitch);
// Element <- blade-fixed for the swept tip: sweep (positive aft) and anhedral (positive up) (4.2.4).
Mat3<double> tip_from_blade(double sweep, double anhedral);

}  // namespace rota::beam
