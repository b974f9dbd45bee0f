#pragma once
// The side view's geometry (cell_figure.cc): the vertical plane through joint 1 and the paths,
// and the parts of bodies within the paths' azimuths, turned about joint 1 into that plane.

#include <Eigen/Core>
#include <vector>

namespace workcell::io {

/// A wedge of azimuths about H's z axis (joint 1's axis): [centre - half_width, centre +
/// half_width], rad. half_width >= pi is the full turn.
struct AzimuthWedge {
  double centre = 0.0;
  double half_width = 0.0;
  bool full() const;
  /// Whether (x, y) of H lies in the wedge (the axis itself counts as inside).
  bool Contains(double x, double y) const;
};

/// The narrowest wedge holding the azimuth of every point (x, y) of H, widened by `pad` (rad) on
/// each side; points within 1e-9 m of the axis hold every azimuth and are skipped. With no other
/// point: centre 0 and half width `pad`.
AzimuthWedge PathsWedge(const std::vector<Eigen::Vector2d>& xy_H, double pad);

/// The wedge facing `wedge` across the axis, as wide as it can be without overlapping it: centre
/// + pi, half width min(half_width, pi - half_width); a half width of 0 when `wedge` is the full
/// turn or half of it (nothing is left behind).
AzimuthWedge OppositeWedge(const AzimuthWedge& wedge);

/// The part of a mesh (vertices in H) within `wedge`, turned about H's z axis into the (r, z)
/// half-plane: the convex hull of its faces clipped to the wedge (their corners and
/// `edge_steps - 1` points along each clipped edge, as r is not linear along an edge), down to
/// r = 0 over the clipped part's heights when `holds_axis` (the body's plan holds joint 1's
/// axis). Fewer than 3 points when no face reaches into the wedge.
std::vector<Eigen::Vector2d> WedgeSilhouette(const std::vector<Eigen::Vector3d>& v_H,
                                             const std::vector<Eigen::Vector3i>& triangles,
                                             const AzimuthWedge& wedge, bool holds_axis,
                                             int edge_steps);

/// The part of a polygon (u, z) at or above height z (Sutherland-Hodgman against one half-plane;
/// a non-convex polygon may come back with edges along the cut, which draw as the cut).
std::vector<Eigen::Vector2d> AboveHeight(const std::vector<Eigen::Vector2d>& polygon, double z);

}  // namespace workcell::io
