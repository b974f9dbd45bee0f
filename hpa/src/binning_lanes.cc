// The grid's and the capability map's binning of a block of samples, compiled with the fast
// kernel's vector flags (hpa/CMakeLists.txt): plain arrays in and out, no Eigen.
#include "binning_lanes.h"

namespace workcell::hpa::internal {

void CapabilityEntries(const CapabilityLattice& lattice, const double* x, const double* y,
                       const double* z, const double* ax, const double* ay, const double* az,
                       const double* w, int n, long long* entry, unsigned short* code) {
  const double n_bins = lattice.bins_per_side * lattice.bins_per_side;
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double r = __builtin_sqrt(x[l] * x[l] + y[l] * y[l]);
    const double cell =
        FlatCellOf(x[l], r, z[l], lattice.inv_cell, lattice.z0, lattice.n_r, lattice.n_z);
    // The axis in the cylindrical frame at the point (radial, tangential, vertical).
    const bool on_axis = !(r > 0.0);
    // Divisions are not speculated under a condition (they may trap): divide always, select after.
    const double inv_r = 1.0 / (on_axis ? 1.0 : r);
    const double ex = on_axis ? 1.0 : x[l] * inv_r;
    const double ey = on_axis ? 0.0 : y[l] * inv_r;
    const double bin = DirectionBinOf(ax[l] * ex + ay[l] * ey, -ax[l] * ey + ay[l] * ex, az[l],
                                      lattice.bins_per_side);
    const double e = w[l] < 0.0 ? -1.0 : (cell >= 0.0 ? cell * n_bins + bin : -2.0);
    entry[l] = static_cast<long long>(e);
    // Rounded toward -infinity twice (to float, then to the code): the map never holds more
    // than was sampled. For w >= 0 the next float down is the bit pattern less one (f > w
    // implies f > 0).
    const float f = static_cast<float>(w[l]);
    const int bits = __builtin_bit_cast(int, f) - (static_cast<double>(f) > w[l] ? 1 : 0);
    code[l] = static_cast<unsigned short>(IndexCodeOfFloatBits(bits < 0 ? 0 : bits));
  }
}

void GridCells(double inv_cell, double z0, double n_r, double n_z, const double* x, const double* y,
               const double* z, int n, long long* cell) {
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double r = __builtin_sqrt(x[l] * x[l] + y[l] * y[l]);
    cell[l] = static_cast<long long>(FlatCellOf(x[l], r, z[l], inv_cell, z0, n_r, n_z));
  }
}

}  // namespace workcell::hpa::internal
