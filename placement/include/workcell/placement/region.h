#pragma once

#include <Eigen/Core>
#include <vector>

namespace workcell::placement {

/// Closed polygons in the (r, z) half-plane (m), last vertex not repeated; disjoint loops of one
/// profile (several when rows without cells split it).
using Loops = std::vector<std::vector<Eigen::Vector2d>>;

/// Largest r of any vertex of `loops` (m); 0 for none.
double MaxR(const Loops& loops);

/// Signed Euclidean distance from `rz` to the union of `loops` in the (r, z) plane: positive
/// inside (even-odd rule over all loops), negative outside, m. -infinity for no loops.
double SignedDistanceToLoops(const Loops& loops, const Eigen::Vector2d& rz);

/// The azimuths joint 1 can turn a half-profile to: phi in [begin, end] (rad) about H's z axis
/// (joint 1's axis). A sector of 2 pi or more is the full turn.
class AzimuthSector {
 public:
  AzimuthSector() = default;
  AzimuthSector(double begin, double end);

  bool full() const { return full_; }
  double begin() const { return begin_; }
  double end() const { return end_; }
  /// Whether the point (x, y) of H lies in the wedge (the z axis itself counts as inside).
  bool Contains(double x, double y) const;
  /// Signed distance (m) from (x, y, any z) to the wedge's boundary half-planes, positive inside;
  /// +infinity for the full turn. Exact: the nearest point of a wedge boundary is on one of its
  /// two half-planes, at r sin(dphi) when dphi < 90 degrees, else on the axis.
  double SignedDistance(double x, double y) const;

 private:
  double begin_ = 0.0, end_ = 0.0;
  bool full_ = true;
  Eigen::Vector2d e_begin_ = Eigen::Vector2d::UnitX(), e_end_ = Eigen::Vector2d::UnitX();
  double width_ = 0.0;
};

/// The HPA region in the HPA frame H (hpa::HpaFrame; H = B for DH models): the profile revolved
/// about joint 1's axis (H's z), limited to joint 1's range. With q1 = 0 the HPA was sampled in
/// H's x-z plane; its front half
/// (x >= 0) turns with joint 1 to the azimuths [q1_min, q1_max], its back half (x < 0, reached
/// over or behind the base) to [q1_min + pi, q1_max + pi]. A point at azimuth phi and (r, z) is
/// inside when phi is in the front sector and (r, z) in the front profile, or phi in the back
/// sector and (r, z) in the back profile. With a full turn of joint 1 this is the paper's
/// folded profile.
class HpaRegion {
 public:
  /// `front` and `back` are smoothed loops in (r, z) (m; a point repeating the one before it is
  /// dropped, and a loop left with fewer than 3); q1 limits in radians.
  HpaRegion(Loops front, Loops back, double q1_min, double q1_max);

  bool Contains(const Eigen::Vector3d& p_H) const;
  /// Signed distance into the region (m, positive inside), continuous: for each half the smaller
  /// of the profile distance (in the point's meridian plane, exact for a surface of revolution)
  /// and the sector distance, then the larger of the two halves. Exact inside either half; outside
  /// it is the distance to the nearer half's profile or sector boundary.
  double SignedDistance(const Eigen::Vector3d& p_H) const;

  const Loops& front() const { return front_; }
  const Loops& back() const { return back_; }
  const AzimuthSector& front_sector() const { return front_sector_; }
  const AzimuthSector& back_sector() const { return back_sector_; }
  /// Largest r of any profile vertex (m), for figures and tables.
  double max_r() const;

 private:
  Loops front_, back_;
  AzimuthSector front_sector_, back_sector_;
};

/// HpaRegion::SignedDistance for optimisation: the profile distances come from precomputed
/// tables on a square lattice with bilinear interpolation (continuous, error below about the
/// lattice step near profile corners and far smaller along straight edges); the sector part is
/// computed exactly. Outside the tables the distance to the table's edge is added.
class FastRegionDistance {
 public:
  /// `step` is the lattice spacing (m); the tables cover both profiles' bounding box in (r, z)
  /// plus `margin` (m).
  FastRegionDistance(const HpaRegion& region, double step, double margin = 0.25);

  double SignedDistance(const Eigen::Vector3d& p_H) const;

 private:
  struct Table {
    double r0 = 0.0, z0 = 0.0, inv_step = 0.0, step = 0.0;
    int n_r = 0, n_z = 0;
    std::vector<float> values;  // row-major, row = z
    bool empty = true;
    double Lookup(double r, double z) const;
  };
  static Table Build(const Loops& loops, const Loops& both, double step, double margin);

  Table front_, back_;
  AzimuthSector front_sector_, back_sector_;
};

}  // namespace workcell::placement
