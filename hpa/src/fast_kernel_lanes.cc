// The fast sampling kernel's lanes, written on GCC/Clang vector extensions: every variable below
// holds kWidth samples, so each arithmetic line is one SIMD instruction (or two or four on
// narrower CPUs) whatever the auto-vectoriser would have done. Compiled with -O3 (and
// -march=native unless WORKCELL_NATIVE is off). No -ffast-math: IEEE results, within rounding
// of the reference kernel.
#include <cstdint>
#include <cstring>

#include "fast_kernel_constants.h"

namespace workcell::hpa {
namespace {

constexpr int kWidth = 8;
static_assert(kFastBlock % kWidth == 0, "a block is a whole number of packs");

typedef double Vd __attribute__((vector_size(8 * kWidth)));
typedef std::int64_t Vl __attribute__((vector_size(8 * kWidth)));
typedef std::uint64_t Vu __attribute__((vector_size(8 * kWidth)));

constexpr double kTwoOverPi = 0.6366197723675814;
// pi/2 = kPio2Hi + kPio2Mid + kPio2Lo; kPio2Hi has 33 significant bits, so k * kPio2Hi is exact
// for the |k| < 2^20 of any joint angle.
constexpr double kPio2Hi = 1.5707963267341256;
constexpr double kPio2Mid = 6.077100506506192e-11;
constexpr double kPio2Lo = 3.5215598651832e-27;
// Adding and subtracting 1.5 * 2^52 rounds a double of magnitude < 2^51 to the nearest integer.
constexpr double kRoundMagic = 0x1.8p52;

constexpr double Factorial(int n) { return n <= 1 ? 1.0 : n * Factorial(n - 1); }

// sin and cos: x = k pi/2 + r with |r| <= pi/4 (Cody-Waite), Taylor polynomials in r to degree
// 15 and 16 (truncation error below 5e-17 on that interval), then the quadrant k mod 4 picks
// and signs them.
inline void SinCos(Vd x, Vd* s, Vd* c) {
  const Vd k = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
  const Vd r = ((x - k * kPio2Hi) - k * kPio2Mid) - k * kPio2Lo;
  const Vd r2 = r * r;
  Vd ps = r2 * (-1.0 / Factorial(15)) + 1.0 / Factorial(13);
  ps = ps * r2 - 1.0 / Factorial(11);
  ps = ps * r2 + 1.0 / Factorial(9);
  ps = ps * r2 - 1.0 / Factorial(7);
  ps = ps * r2 + 1.0 / Factorial(5);
  ps = ps * r2 - 1.0 / Factorial(3);
  const Vd sin_r = r + r * r2 * ps;
  Vd pc = r2 * (1.0 / Factorial(16)) - 1.0 / Factorial(14);
  pc = pc * r2 + 1.0 / Factorial(12);
  pc = pc * r2 - 1.0 / Factorial(10);
  pc = pc * r2 + 1.0 / Factorial(8);
  pc = pc * r2 - 1.0 / Factorial(6);
  pc = pc * r2 + 1.0 / Factorial(4);
  pc = pc * r2 - 0.5;
  const Vd cos_r = 1.0 + r2 * pc;
  const Vl quadrant = __builtin_convertvector(k, Vl) & 3;
  const Vl odd = (quadrant & 1) != 0;
  const Vd s0 = odd ? cos_r : sin_r;
  const Vd c0 = odd ? sin_r : cos_r;
  *s = quadrant >= 2 ? -s0 : s0;
  *c = ((quadrant == 1) | (quadrant == 2)) ? -c0 : c0;
}

// Philox4x32-10 (philox.h) on kWidth counters at once; 32-bit words held in 64-bit lanes.
inline void Philox(Vu c0, Vu c1, Vu c2, Vu c3, std::uint32_t k0, std::uint32_t k1, Vu* o0,
                   Vu* o1, Vu* o2, Vu* o3) {
  const std::uint64_t kLow = 0xffffffffu;
  for (int round = 0; round < 10; ++round) {
    const Vu p0 = c0 * std::uint64_t{0xD2511F53u};
    const Vu p1 = c2 * std::uint64_t{0xCD9E8D57u};
    const Vu n0 = (p1 >> 32) ^ c1 ^ std::uint64_t{k0};
    const Vu n2 = (p0 >> 32) ^ c3 ^ std::uint64_t{k1};
    c1 = p1 & kLow;
    c3 = p0 & kLow;
    c0 = n0;
    c2 = n2;
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
  *o0 = c0;
  *o1 = c1;
  *o2 = c2;
  *o3 = c3;
}

// UniformFromBits of philox.h: 53 bits as a double in [0, 1).
inline Vd Uniform(Vu hi, Vu lo) {
  const Vu bits = (hi << 21) ^ (lo >> 11);
  return __builtin_convertvector(reinterpret_cast<Vl>(bits), Vd) * 0x1.0p-53;
}

// det [a b c] = a . (b x c)
inline Vd Triple(const Vd a[3], const Vd b[3], const Vd c[3]) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Column triples S of {0..4} (0-based) for the Laplace expansion along rows 1-3, with their
// complements in {0..5} and the sign (-1)^(sum of the 1-based rows and columns of S).
struct Minor {
  int s[3];
  int sc[3];
  double sign;
};
constexpr Minor kMinors[10] = {
    {{0, 1, 2}, {3, 4, 5}, +1}, {{0, 1, 3}, {2, 4, 5}, -1}, {{0, 1, 4}, {2, 3, 5}, +1},
    {{0, 2, 3}, {1, 4, 5}, +1}, {{0, 2, 4}, {1, 3, 5}, -1}, {{0, 3, 4}, {1, 2, 5}, +1},
    {{1, 2, 3}, {0, 4, 5}, -1}, {{1, 2, 4}, {0, 3, 5}, +1}, {{1, 3, 4}, {0, 2, 5}, -1},
    {{2, 3, 4}, {0, 1, 5}, +1}};

template <bool kSphericalWrist>
void EvaluatePack(const FastKernelConstants& kc, std::uint64_t seed, std::uint64_t first,
                  SampleBlock* out, int offset) {
  Vu index;
  for (int i = 0; i < kWidth; ++i) index[i] = first + static_cast<std::uint64_t>(i);
  const Vu k_lo = index & std::uint64_t{0xffffffffu};
  const Vu k_hi = index >> 32;
  const std::uint32_t key0 = static_cast<std::uint32_t>(seed);
  const std::uint32_t key1 = static_cast<std::uint32_t>(seed >> 32);
  const Vu zero = Vu{} + std::uint64_t{0};
  // Eq. 4 in SampleJoints' word layout: joints (2, 3) from block 0, (4, 5) from block 1,
  // joint 6 from block 2.
  Vd u[6];
  Vu b0, b1, b2, b3;
  Philox(k_lo, k_hi, zero, zero, key0, key1, &b0, &b1, &b2, &b3);
  u[1] = Uniform(b0, b1);
  u[2] = Uniform(b2, b3);
  Philox(k_lo, k_hi, zero + 1, zero, key0, key1, &b0, &b1, &b2, &b3);
  u[3] = Uniform(b0, b1);
  u[4] = Uniform(b2, b3);
  Philox(k_lo, k_hi, zero + 2, zero, key0, key1, &b0, &b1, &b2, &b3);
  u[5] = Uniform(b0, b1);

  // Eq. 5: X_BJ = X_BP * X_PJ * Rot(a, theta), Rodrigues with the per-joint constants.
  Vd R[9], t[3], z[6][3], p[6][3];
  for (int e = 0; e < 9; ++e) R[e] = Vd{} + kc.R_HJ1[e];
  for (int e = 0; e < 3; ++e) {
    t[e] = Vd{} + kc.p_HJ1[e];
    z[0][e] = Vd{} + kc.z_H[e];
    p[0][e] = t[e];
  }
  for (int j = 1; j < 6; ++j) {
    const FastKernelConstants::Joint& jc = kc.joints[j];
    Vd s, c;
    SinCos((jc.q_min + u[j] * jc.q_span) + jc.offset, &s, &c);
    Vd M[9];
    for (int e = 0; e < 9; ++e) M[e] = jc.C[e] + c * jc.R_minus_C[e] + s * jc.RA[e];
    Vd R_new[9];
    for (int r = 0; r < 3; ++r) {
      z[j][r] = R[3 * r] * jc.Ra[0] + R[3 * r + 1] * jc.Ra[1] + R[3 * r + 2] * jc.Ra[2];
      t[r] = t[r] + R[3 * r] * jc.t[0] + R[3 * r + 1] * jc.t[1] + R[3 * r + 2] * jc.t[2];
      p[j][r] = t[r];
      for (int col = 0; col < 3; ++col) {
        R_new[3 * r + col] =
            R[3 * r] * M[col] + R[3 * r + 1] * M[3 + col] + R[3 * r + 2] * M[6 + col];
      }
    }
    for (int e = 0; e < 9; ++e) R[e] = R_new[e];
  }

  // Eq. 3 at a point on axis 6, p_w = p_6 + s z_6 (the wrist centre, or joint 6's origin):
  // v_i = z_i x (p_w - p_i), and v_6 = 0.
  Vd p_w[3];
  for (int e = 0; e < 3; ++e) p_w[e] = p[5][e] + kc.wrist_offset * z[5][e];
  Vd v[5][3];
  for (int i = 0; i < 5; ++i) {
    const Vd d0 = p_w[0] - p[i][0], d1 = p_w[1] - p[i][1], d2 = p_w[2] - p[i][2];
    v[i][0] = z[i][1] * d2 - z[i][2] * d1;
    v[i][1] = z[i][2] * d0 - z[i][0] * d2;
    v[i][2] = z[i][0] * d1 - z[i][1] * d0;
  }
  Vd det;
  if constexpr (kSphericalWrist) {
    det = Triple(v[0], v[1], v[2]) * Triple(z[3], z[4], z[5]);
  } else {
    det = Vd{} + 0.0;
    for (const Minor& m : kMinors) {
      det += m.sign * Triple(v[m.s[0]], v[m.s[1]], v[m.s[2]]) *
             Triple(z[m.sc[0]], z[m.sc[1]], z[m.sc[2]]);
    }
  }
  const Vd w = det < 0.0 ? -det : det;

  // The tool reference point (Eq. 5).
  const Vd x = t[0] + R[0] * kc.t_NT[0] + R[1] * kc.t_NT[1] + R[2] * kc.t_NT[2];
  const Vd y = t[1] + R[3] * kc.t_NT[0] + R[4] * kc.t_NT[1] + R[5] * kc.t_NT[2];
  const Vd zz = t[2] + R[6] * kc.t_NT[0] + R[7] * kc.t_NT[1] + R[8] * kc.t_NT[2];
  std::memcpy(out->x.data() + offset, &x, sizeof x);
  std::memcpy(out->y.data() + offset, &y, sizeof y);
  std::memcpy(out->z.data() + offset, &zz, sizeof zz);
  std::memcpy(out->w.data() + offset, &w, sizeof w);
}

}  // namespace

void EvaluateFastLanes(const FastKernelConstants& constants, bool spherical_wrist,
                       std::uint64_t seed, std::uint64_t first, int count, SampleBlock* out) {
  // Whole packs; lanes past `count` compute the next samples' values, which the caller ignores.
  for (int offset = 0; offset < count; offset += kWidth) {
    if (spherical_wrist) {
      EvaluatePack<true>(constants, seed, first + offset, out, offset);
    } else {
      EvaluatePack<false>(constants, seed, first + offset, out, offset);
    }
  }
}

}  // namespace workcell::hpa
