// Forward-mode AD (core/dual.hpp) and time jets (core/jet.hpp): every operator and function
// against closed-form first and second derivatives, and jets of composed motions against their
// closed-form velocities and accelerations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "rota/core/dual.hpp"
#include "rota/core/jet.hpp"

using rota::Dual;
using rota::Jet;

namespace {

// relative, with an absolute floor at unit scale for results that are zero in exact arithmetic
void expect_close(double a, double b, const char* what = "") {
  EXPECT_NEAR(a, b, 1e-13 * std::max(std::abs(b), 1.0)) << what;
}

using D1 = Dual<double, 1>;
using D2 = Dual<double, 2>;
using DD1 = Dual<D1, 1>;  // second derivatives of a function of one variable
using DD2 = Dual<D2, 2>;  // Hessians of functions of two variables

// x at x0 seeded for f, f' and f'' (d/dx in both levels)
DD1 seed1(double x0) {
  DD1 x(D1::variable(x0, 0));
  x.d[0] = D1(1.0);  // d/dx of the inner value is 1, its own derivative 0
  return x;
}

// (x, y) at (x0, y0): value v.v, gradient d[i].v (= v.d[i]), Hessian d[i].d[j]
DD2 seed2(double v0, int i) {
  DD2 x(D2::variable(v0, i));
  x.d[i] = D2(1.0);
  return x;
}

// f(u) with f', f'' in closed form, through both the first- and the second-order dual numbers
template <typename F>
void check_univariate(F f, double u, double f0, double f1, double f2, const char* name) {
  const D1 a = f(D1::variable(u, 0));
  expect_close(a.v, f0, name);
  expect_close(a.d[0], f1, name);
  const DD1 b = f(seed1(u));
  expect_close(b.v.v, f0, name);
  expect_close(b.v.d[0], f1, name);
  expect_close(b.d[0].v, f1, name);
  expect_close(b.d[0].d[0], f2, name);
}

// g(x, y) with gradient (gx, gy) and Hessian (gxx, gxy, gyy)
template <typename G>
void check_bivariate(G g, double x, double y, double g0, double gx, double gy, double gxx, double gxy, double gyy,
                     const char* name) {
  const D2 a = g(D2::variable(x, 0), D2::variable(y, 1));
  expect_close(a.v, g0, name);
  expect_close(a.d[0], gx, name);
  expect_close(a.d[1], gy, name);
  const DD2 h = g(seed2(x, 0), seed2(y, 1));
  expect_close(h.v.v, g0, name);
  expect_close(h.v.d[0], gx, name);
  expect_close(h.v.d[1], gy, name);
  expect_close(h.d[0].v, gx, name);
  expect_close(h.d[1].v, gy, name);
  expect_close(h.d[0].d[0], gxx, name);
  expect_close(h.d[0].d[1], gxy, name);
  expect_close(h.d[1].d[0], gxy, name);
  expect_close(h.d[1].d[1], gyy, name);
}

}  // namespace

TEST(Dual, ConstantsAndVariables) {
  const D2 c = 3.5;
  EXPECT_EQ(c.v, 3.5);
  EXPECT_EQ(c.d[0], 0.0);
  EXPECT_EQ(c.d[1], 0.0);
  const D2 x = D2::variable(2.0, 1);
  EXPECT_EQ(x.v, 2.0);
  EXPECT_EQ(x.d[0], 0.0);
  EXPECT_EQ(x.d[1], 1.0);
  const DD2 y = seed2(-1.5, 0);
  EXPECT_EQ(rota::value_of(y), -1.5);
  EXPECT_EQ(rota::value_of(x), 2.0);
  EXPECT_EQ(rota::value_of(4.25), 4.25);
}

TEST(Dual, ArithmeticOperators) {
  for (const auto& [x, y] : {std::pair{1.3, -0.7}, {-2.5, 4.0}, {0.2, 0.9}}) {
    check_bivariate([](auto a, auto b) { return a + b; }, x, y, x + y, 1, 1, 0, 0, 0, "+");
    check_bivariate([](auto a, auto b) { return a - b; }, x, y, x - y, 1, -1, 0, 0, 0, "-");
    check_bivariate([](auto a, auto) { return -a; }, x, y, -x, -1, 0, 0, 0, 0, "unary -");
    check_bivariate([](auto a, auto b) { return a * b; }, x, y, x * y, y, x, 0, 1, 0, "*");
    check_bivariate([](auto a, auto b) { return a / b; }, x, y, x / y, 1 / y, -x / (y * y), 0, -1 / (y * y),
                    2 * x / (y * y * y), "/");
    // x^2 y: a product with itself and a chain of products
    check_bivariate([](auto a, auto b) { return a * a * b; }, x, y, x * x * y, 2 * x * y, x * x, 2 * y, 2 * x, 0,
                    "x^2 y");
    // with double operands: s x, x s, x / s, x + s, s - y (constants convert implicitly)
    check_bivariate([](auto a, auto) { return 2.5 * a; }, x, y, 2.5 * x, 2.5, 0, 0, 0, 0, "s*x");
    check_bivariate([](auto a, auto) { return a * -1.5; }, x, y, -1.5 * x, -1.5, 0, 0, 0, 0, "x*s");
    check_bivariate([](auto a, auto) { return a / 4.0; }, x, y, x / 4.0, 0.25, 0, 0, 0, 0, "x/s");
    check_bivariate([](auto a, auto) { return a + 3.0; }, x, y, x + 3.0, 1, 0, 0, 0, 0, "x+s");
    check_bivariate([](auto, auto b) { return 3.0 - b; }, x, y, 3.0 - y, 0, -1, 0, 0, 0, "s-y");
    check_bivariate([](auto, auto b) { return 1.0 / b; }, x, y, 1.0 / y, 0, -1 / (y * y), 0, 0, 2 / (y * y * y),
                    "s/y");
  }
}

TEST(Dual, CompoundAssignments) {
  for (const auto& [x, y] : {std::pair{1.3, -0.7}, {-2.5, 4.0}}) {
    check_bivariate([](auto a, auto b) { return a += b; }, x, y, x + y, 1, 1, 0, 0, 0, "+=");
    check_bivariate([](auto a, auto b) { return a -= b; }, x, y, x - y, 1, -1, 0, 0, 0, "-=");
    check_bivariate([](auto a, auto b) { return a *= b; }, x, y, x * y, y, x, 0, 1, 0, "*=");
    check_bivariate([](auto a, auto b) { return a /= b; }, x, y, x / y, 1 / y, -x / (y * y), 0, -1 / (y * y),
                    2 * x / (y * y * y), "/=");
  }
}

TEST(Dual, ElementaryFunctions) {
  for (double u : {-0.9, -0.3, 0.1, 0.55, 0.8}) {
    check_univariate([](auto a) { return sin(a); }, u, std::sin(u), std::cos(u), -std::sin(u), "sin");
    check_univariate([](auto a) { return cos(a); }, u, std::cos(u), -std::sin(u), -std::cos(u), "cos");
    const double c = 1 - u * u;
    check_univariate([](auto a) { return asin(a); }, u, std::asin(u), 1 / std::sqrt(c), u / (c * std::sqrt(c)),
                     "asin");
  }
  for (double u : {0.04, 0.5, 2.0, 37.0}) {
    const double r = std::sqrt(u);
    check_univariate([](auto a) { return sqrt(a); }, u, r, 0.5 / r, -0.25 / (u * r), "sqrt");
  }
  // a function of the variable: sin(x^2), d = 2x cos(x^2), d2 = 2 cos(x^2) - 4 x^2 sin(x^2)
  for (double x : {-1.2, 0.3, 1.7}) {
    const double s = std::sin(x * x), c = std::cos(x * x);
    check_univariate([](auto a) { return sin(a * a); }, x, s, 2 * x * c, 2 * c - 4 * x * x * s, "sin(x^2)");
  }
}

TEST(Dual, Atan2InEveryQuadrant) {
  for (const auto& [x, y] : {std::pair{1.0, 0.5}, {-0.8, 1.3}, {-2.0, -0.4}, {0.3, -1.1}, {0.0, 2.0}}) {
    const double r = x * x + y * y;
    check_bivariate([](auto a, auto b) { return atan2(b, a); }, x, y, std::atan2(y, x), -y / r, x / r,
                    2 * x * y / (r * r), (y * y - x * x) / (r * r), -2 * x * y / (r * r), "atan2");
  }
}

TEST(Dual, ComparisonsUseTheValue) {
  const D2 a = D2::variable(1.0, 0), b = D2::variable(2.0, 1);
  EXPECT_TRUE(a < b);
  EXPECT_FALSE(b < a);
  EXPECT_TRUE(b > a);
  EXPECT_FALSE(a > b);
  D2 c = a;
  c.d[1] = 100.0;  // the derivatives do not order
  EXPECT_FALSE(a < c);
  EXPECT_FALSE(a > c);
  const DD2 p = seed2(-1.0, 0), q = seed2(0.5, 1);
  EXPECT_TRUE(p < q);
  EXPECT_TRUE(q > p);
}

TEST(Dual, ChainRule) {
  // chain(f(a), f'(a), a) of a = x y: the derivatives f'(xy) (y, x)
  const D2 a = D2::variable(0.6, 0) * D2::variable(-1.5, 1);
  const D2 e = D2::chain(std::exp(a.v), std::exp(a.v), a);
  expect_close(e.v, std::exp(-0.9));
  expect_close(e.d[0], -1.5 * std::exp(-0.9));
  expect_close(e.d[1], 0.6 * std::exp(-0.9));
}

TEST(Dual, NestedSecondDerivativesOfACompositeFunction) {
  // g = sqrt(x^2 + y^2) sin(x / y): the Hessian by hand
  for (const auto& [x, y] : {std::pair{0.7, 1.9}, {-1.4, 0.8}}) {
    const double r = std::sqrt(x * x + y * y), t = x / y, s = std::sin(t), c = std::cos(t);
    const double rx = x / r, ry = y / r, rxx = y * y / (r * r * r), rxy = -x * y / (r * r * r), ryy = x * x / (r * r * r);
    const double tx = 1 / y, ty = -x / (y * y), txx = 0, txy = -1 / (y * y), tyy = 2 * x / (y * y * y);
    // S = sin(t): S_i = c t_i, S_ij = -s t_i t_j + c t_ij
    const double Sx = c * tx, Sy = c * ty;
    const double Sxx = -s * tx * tx + c * txx, Sxy = -s * tx * ty + c * txy, Syy = -s * ty * ty + c * tyy;
    check_bivariate([](auto a, auto b) { return sqrt(a * a + b * b) * sin(a / b); }, x, y, r * s,
                    rx * s + r * Sx, ry * s + r * Sy, rxx * s + 2 * rx * Sx + r * Sxx,
                    rxy * s + rx * Sy + ry * Sx + r * Sxy, ryy * s + 2 * ry * Sy + r * Syy, "composite");
  }
}

namespace {

// the jet of u(t) = sin(w t + p) at t
Jet<double> sine_motion(double w, double p, double t) {
  return Jet<double>::motion(std::sin(w * t + p), w * std::cos(w * t + p), -w * w * std::sin(w * t + p));
}

void expect_jet(const Jet<double>& j, double x, double xd, double xdd, const char* what) {
  expect_close(j.c0, x, what);
  expect_close(j.rate(), xd, what);
  expect_close(j.acceleration(), xdd, what);
}

}  // namespace

TEST(Jet, MotionRateAcceleration) {
  const Jet<double> j = Jet<double>::motion(1.5, -2.0, 6.0);
  EXPECT_EQ(j.c0, 1.5);
  EXPECT_EQ(j.rate(), -2.0);
  EXPECT_EQ(j.acceleration(), 6.0);
  EXPECT_EQ(j.c2, 3.0);
  const Jet<double> k(0.5, 1.0, 2.0);  // the Taylor coefficients
  EXPECT_EQ(k.acceleration(), 4.0);
  const Jet<double> c = 2.5;  // a constant
  EXPECT_EQ(c.c0, 2.5);
  EXPECT_EQ(c.rate(), 0.0);
  EXPECT_EQ(c.acceleration(), 0.0);
}

TEST(Jet, ArithmeticOnMotions) {
  // a = a0 + a1 t + a2 t^2 / 2 style motions at a few states: (value, rate, acceleration)
  for (const auto& [a0, a1, a2, b0, b1, b2] : {std::tuple{1.2, -0.4, 0.9, 0.7, 1.1, -2.0},
                                               std::tuple{-0.3, 2.0, 0.0, -1.5, 0.25, 0.6}}) {
    const auto a = Jet<double>::motion(a0, a1, a2), b = Jet<double>::motion(b0, b1, b2);
    expect_jet(a + b, a0 + b0, a1 + b1, a2 + b2, "+");
    expect_jet(a - b, a0 - b0, a1 - b1, a2 - b2, "-");
    expect_jet(-a, -a0, -a1, -a2, "unary -");
    expect_jet(a * b, a0 * b0, a1 * b0 + a0 * b1, a2 * b0 + 2 * a1 * b1 + a0 * b2, "*");
    expect_jet(a * 3.0, 3 * a0, 3 * a1, 3 * a2, "a*s");
    expect_jet(-0.5 * a, -0.5 * a0, -0.5 * a1, -0.5 * a2, "s*a");
    expect_jet(a / 4.0, a0 / 4, a1 / 4, a2 / 4, "a/s");
    // a / b = a g, g = 1 / b: g' = -b' / b^2, g'' = 2 b'^2 / b^3 - b'' / b^2
    const double g = 1 / b0, g1 = -b1 / (b0 * b0), g2 = 2 * b1 * b1 / (b0 * b0 * b0) - b2 / (b0 * b0);
    expect_jet(a / b, a0 * g, a1 * g + a0 * g1, a2 * g + 2 * a1 * g1 + a0 * g2, "/");
    Jet<double> c = a;
    c += b;
    expect_jet(c, a0 + b0, a1 + b1, a2 + b2, "+=");
    c = a;
    c -= b;
    expect_jet(c, a0 - b0, a1 - b1, a2 - b2, "-=");
    c = a;
    c *= b;
    expect_jet(c, a0 * b0, a1 * b0 + a0 * b1, a2 * b0 + 2 * a1 * b1 + a0 * b2, "*=");
  }
}

TEST(Jet, FunctionsOfAMotion) {
  // f(u(t)): rate f'(u) u', acceleration f''(u) u'^2 + f'(u) u''
  for (const auto& [u0, u1, u2] : {std::tuple{0.3, 1.4, -0.8}, std::tuple{-0.75, -0.6, 2.2}, std::tuple{0.9, 0.1, 0.5}}) {
    const auto u = Jet<double>::motion(u0, u1, u2);
    const double ud = u1, udd = u2;
    auto f = [ud, udd](double f0, double f1, double f2) { return std::tuple{f0, f1 * ud, f2 * ud * ud + f1 * udd}; };
    const double s = std::sin(u0), c = std::cos(u0), q = 1 - u0 * u0;
    auto [s0, s1, s2] = f(s, c, -s);
    expect_jet(sin(u), s0, s1, s2, "sin");
    auto [c0, c1, c2] = f(c, -s, -c);
    expect_jet(cos(u), c0, c1, c2, "cos");
    auto [a0, a1, a2] = f(std::asin(u0), 1 / std::sqrt(q), u0 / (q * std::sqrt(q)));
    expect_jet(asin(u), a0, a1, a2, "asin");
    const double w0 = std::abs(u0) + 0.2;  // positive for the square root
    const auto w = Jet<double>::motion(w0, u1, u2);
    const double r = std::sqrt(w0);
    auto [r0, r1, r2] = f(r, 0.5 / r, -0.25 / (w0 * r));
    expect_jet(sqrt(w), r0, r1, r2, "sqrt");
    // atan2(u, 1) = atan(u): f' = 1 / (1 + u^2), f'' = -2 u / (1 + u^2)^2
    const double p = 1 + u0 * u0;
    auto [t0, t1, t2] = f(std::atan(u0), 1 / p, -2 * u0 / (p * p));
    expect_jet(atan2(u, Jet<double>(1.0)), t0, t1, t2, "atan2(u, 1)");
    // atan2(1, u) = pi / 2 - atan(u) for u > 0, -pi / 2 - atan(u) for u < 0
    expect_jet(atan2(Jet<double>(1.0), u), std::atan2(1.0, u0), -t1, -t2, "atan2(1, u)");
  }
}

TEST(Jet, ComposedMotions) {
  for (double t : {0.0, 0.37, 1.9, 4.4}) {
    // a point at radius r(t) = 2 + 0.1 t^2 turning at Omega: x = r cos(Omega t)
    const double Om = 3.0, r = 2 + 0.1 * t * t, rd = 0.2 * t, rdd = 0.2, th = Om * t;
    const auto rj = Jet<double>::motion(r, rd, rdd), thj = Jet<double>::motion(th, Om, 0.0);
    expect_jet(rj * cos(thj), r * std::cos(th), rd * std::cos(th) - r * Om * std::sin(th),
               rdd * std::cos(th) - 2 * rd * Om * std::sin(th) - r * Om * Om * std::cos(th), "r cos");
    // the angle of a spiral back from its coordinates: atan2(r sin(th), r cos(th)) = th (quadrant-wrapped)
    const double ph = 0.5 * t + 0.3 * t * t;
    const auto phj = Jet<double>::motion(ph, 0.5 + 0.6 * t, 0.6);
    const Jet<double> ang = atan2(rj * sin(phj), rj * cos(phj));
    expect_close(ang.c0, std::atan2(std::sin(ph), std::cos(ph)), "atan2 spiral");
    expect_close(ang.rate(), 0.5 + 0.6 * t, "atan2 spiral");
    expect_close(ang.acceleration(), 0.6, "atan2 spiral");
    // sin^2 + cos^2 = 1 and the length of (r cos, r sin) = r: rates and accelerations follow
    const Jet<double> one = sin(phj) * sin(phj) + cos(phj) * cos(phj);
    expect_jet(one, 1.0, 0.0, 0.0, "sin^2 + cos^2");
    const Jet<double> len = sqrt(rj * cos(phj) * (rj * cos(phj)) + rj * sin(phj) * (rj * sin(phj)));
    expect_jet(len, r, rd, rdd, "length");
    // asin(sin(u)) = u in (-pi/2, pi/2); a ratio of motions: sin(w t + p) / (2 + sin(w t))
    const auto u = sine_motion(1.3, 0.2, t) * 0.5;
    const Jet<double> back = asin(sin(u));
    expect_jet(back, u.c0, u.rate(), u.acceleration(), "asin(sin)");
    const double w = 0.8, A = std::sin(w * t + 0.4), Ad = w * std::cos(w * t + 0.4), Add = -w * w * A;
    const double B = 2 + std::sin(w * t), Bd = w * std::cos(w * t), Bdd = -w * w * std::sin(w * t);
    const Jet<double> q = sine_motion(w, 0.4, t) / (2.0 + sine_motion(w, 0.0, t));
    expect_jet(q, A / B, (Ad * B - A * Bd) / (B * B),
               (Add * B - A * Bdd) / (B * B) - 2 * Bd * (Ad * B - A * Bd) / (B * B * B), "ratio");
  }
}

TEST(Jet, OverDualNumbers) {
  // a jet over dual numbers: the time derivatives of x(t) = q cos(Omega t) differentiated in q
  const Dual<double, 1> q = Dual<double, 1>::variable(0.4, 0);
  const double Om = 2.0, t = 0.7;
  const Jet<Dual<double, 1>> x = Jet<Dual<double, 1>>(q) * cos(Jet<Dual<double, 1>>::motion(Om * t, Om, 0.0));
  expect_close(x.acceleration().v, -0.4 * Om * Om * std::cos(Om * t));
  expect_close(x.acceleration().d[0], -Om * Om * std::cos(Om * t));
  expect_close(x.rate().d[0], -Om * std::sin(Om * t));
}
