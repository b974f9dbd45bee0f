#pragma once

// atan2 for the closed-form inverse kinematics, where it is the largest single cost (22 calls a
// solve, a quarter of its time with glibc's correctly rounded atan2).
//
// Formula: with a = min(|x|, |y|) and b = max(|x|, |y|), atan(a / b) in [0, pi/4] is
// atan(t_k) + atan(u), t_k = k / 16 the nearest sixteenth of a / b and
// u = (a - t_k b) / (b + t_k a), |u| <= 1/32 (the tangent subtraction formula). atan(u) is its
// Taylor series to u^11: the first term left out, u^13 / 13, is below 7e-20 |u|. The octant is
// then undone with pi/2 - r, pi - r and the sign of y, as std::atan2 does (y = -0 with x < 0
// gives -pi). Plain multiplications and additions, no fma: the baseline x86-64 build has no fma
// instruction (std::fma would be a library call), and the results stay the same bytes on every
// machine. The error is below 5e-16 rad (tests/robot/atan2_test.cc), against half a unit in the
// last place for glibc: far below the solver's 1e-9 tolerances. Zero, infinite and NaN arguments
// go to std::atan2.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace workcell::robot::internal {

/// atan(k / 16), k = 0..16, correctly rounded.
inline constexpr std::array<double, 17> kAtanSixteenths = {0x0.0p+0,
                                                           0x1.ff55bb72cfdeap-5,
                                                           0x1.fd5ba9aac2f6ep-4,
                                                           0x1.7b97b4bce5b02p-3,
                                                           0x1.f5b75f92c80ddp-3,
                                                           0x1.362773707ebccp-2,
                                                           0x1.6f61941e4def1p-2,
                                                           0x1.a64eec3cc23fdp-2,
                                                           0x1.dac670561bb4fp-2,
                                                           0x1.0657e94db30d0p-1,
                                                           0x1.1e00babdefeb4p-1,
                                                           0x1.345f01cce37bbp-1,
                                                           0x1.4978fa3269ee1p-1,
                                                           0x1.5d58987169b18p-1,
                                                           0x1.700a7c5784634p-1,
                                                           0x1.819d0b7158a4dp-1,
                                                           0x1.921fb54442d18p-1};

/// The angle of (x, y) in [-pi, pi], as std::atan2(y, x) to within 5e-16 rad.
inline double Atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double a = std::min(ax, ay), b = std::max(ax, ay);
  if (!(ax < HUGE_VAL && ay < HUGE_VAL && b > 0.0)) return std::atan2(y, x);
  const int k = static_cast<int>(a / b * 16.0 + 0.5);
  const double t_k = k * (1.0 / 16.0);  // exact
  const double u = (a - t_k * b) / (b + t_k * a);
  const double u2 = u * u;
  // u (1 - u^2/3 + u^4/5 - u^6/7 + u^8/9 - u^10/11), Horner from the small end.
  const double p =
      ((((-1.0 / 11.0 * u2 + 1.0 / 9.0) * u2 - 1.0 / 7.0) * u2 + 1.0 / 5.0) * u2 - 1.0 / 3.0);
  const double r = kAtanSixteenths[k] + (u + u * u2 * p);
  // The octant undone without branches (which way it goes is a coin toss for the branch
  // predictor): s r + o with s = +-1 and o in {0, pi/2} or {0, pi} is exactly r, pi/2 - r or
  // pi - r.
  const double steep = ay > ax, left = x < 0.0;
  const double r1 = steep * (std::numbers::pi / 2) + (1.0 - 2.0 * steep) * r;
  const double r2 = left * std::numbers::pi + (1.0 - 2.0 * left) * r1;
  return std::copysign(r2, y);
}

}  // namespace workcell::robot::internal
