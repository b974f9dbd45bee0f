#pragma once

// Binning a block of samples into the performance grid's cells and the capability map's
// entries, in vector registers (binning_lanes.cc, the kernel's vector flags), and the direction
// bin arithmetic (DirectionBins::Bin) it shares with capability_map.cc (baseline CPU). Internal
// linkage (static) so that each unit keeps its own copy for its own CPU target; no Eigen, so that
// no Eigen code is compiled for the vector target. ISO C++ (no -ffp-contract=fast, no FMA
// contraction): the same IEEE operations in the same order give the same bin in both units.
namespace workcell::hpa::internal {

/// Abramowitz and Stegun 4.4.49: atan(x) for x in [0, 1] within 1.2e-5 rad (7-digit coefficients).
static inline double AtanUnitPoly(double x) {
  const double x2 = x * x;
  return x *
         (0.9998660 + x2 * (-0.3302995 + x2 * (0.1801410 + x2 * (-0.0851330 + x2 * 0.0208351))));
}

/// The bin j * n + i (as a double) of unit direction (x, y, z) on an n x n octahedral
/// equal-area square; branch-free.
static inline double DirectionBinOf(double x, double y, double z, double n) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  const double ax = x < 0.0 ? -x : x;
  const double ay = y < 0.0 ? -y : y;
  const double az = z < 0.0 ? -z : z;
  const double one_minus = 1.0 - az;
  const double t = __builtin_sqrt(one_minus > 0.0 ? one_minus : 0.0);  // sqrt(1 - |z|)
  const double lo = ax < ay ? ax : ay;
  const double hi = ax < ay ? ay : ax;
  // The azimuth in the quadrant as a fraction of it, phi / (pi / 2).
  const double q = AtanUnitPoly(lo / (hi > 0.0 ? hi : 1.0)) * kTwoOverPi;
  const double s = ay > ax ? 1.0 - q : q;
  const double v_up = t * s;
  const double u_up = t - v_up;
  // The lower hemisphere folded over the diamond's edges; then the signs of x and y.
  const bool lower = z < 0.0;
  const double u_abs = lower ? 1.0 - v_up : u_up;
  const double v_abs = lower ? 1.0 - u_up : v_up;
  const double u = x < 0.0 ? -u_abs : u_abs;
  const double v = y < 0.0 ? -v_abs : v_abs;
  const double max = n - 1.0;
  double i = __builtin_floor((u + 1.0) * 0.5 * n);
  double j = __builtin_floor((v + 1.0) * 0.5 * n);
  i = i < 0.0 ? 0.0 : (i > max ? max : i);
  j = j < 0.0 ? 0.0 : (j > max ? max : j);
  return j * n + i;
}

/// IndexCode (capability_map.h) of a float f >= 0 from its bits, branch-free: truncation, so the
/// code's value is the largest representable one not above f.
static inline int IndexCodeOfFloatBits(int bits) {
  const int e = bits >> 23;  // biased exponent (f >= 0: no sign bit)
  const int m = bits & 0x7fffff;
  const int normal = ((e - 112) << 11) | (m >> 12);
  return e < 113 ? 1 : (e > 143 ? 0xffff : normal);
}

/// The flat cell (half, row j, column i, as PerformanceGrid::Add numbers them) of point
/// (x, r, z), r = sqrt(x^2 + y^2), on a lattice of cells of 1 / inv_cell from z0 with n_r
/// columns and n_z rows; -1 outside it. Branch-free.
static inline double FlatCellOf(double x, double r, double z, double inv_cell, double z0,
                                double n_r, double n_z) {
  const double fi = __builtin_floor(r * inv_cell);
  const double fj = __builtin_floor((z - z0) * inv_cell);
  const bool inside = (fi >= 0.0) & (fi < n_r) & (fj >= 0.0) & (fj < n_z);
  const double half = x >= 0.0 ? 0.0 : 1.0;
  return inside ? (half * n_z + fj) * n_r + fi : -1.0;
}

/// The lattice of a CapabilityMap, plain numbers, for the block binning.
struct CapabilityLattice {
  double inv_cell = 0.0;
  double z0 = 0.0;
  double n_r = 0.0;
  double n_z = 0.0;
  double bins_per_side = 0.0;
};

/// Per lane l < n of the block's arrays (x, y, z: reference point in H; ax, ay, az: tool axis;
/// w: index, < 0 for a dropped sample), the map entry cell * bins + bin, or -1 for a dropped
/// sample, or -2 for one outside the lattice, and w's IndexCode (`code`). In
/// binning_lanes.cc.
void CapabilityEntries(const CapabilityLattice& lattice, const double* x, const double* y,
                       const double* z, const double* ax, const double* ay, const double* az,
                       const double* w, int n, long long* entry, unsigned short* code);

/// Per lane l < n: the flat cell of PerformanceGrid (half, row j, column i) that point
/// (x, y, z) falls in, as PerformanceGrid::Add computes it, or -1 outside the lattice.
void GridCells(double inv_cell, double z0, double n_r, double n_z, const double* x, const double* y,
               const double* z, int n, long long* cell);

}  // namespace workcell::hpa::internal
