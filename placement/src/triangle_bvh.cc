#include "triangle_bvh.h"

#include <algorithm>
#include <limits>

namespace workcell::placement {
namespace {

using Eigen::Vector3d;

// The squared distance between segments p1-q1 and p2-q2 (Ericson 5.1.9), either of which may
// have no length.
double SegmentSegmentDistanceSquared(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2,
                                     const Vector3d& q2) {
  constexpr double kTiny = 1e-300;
  const Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) return r.squaredNorm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + s * d1 - (p2 + t * d2)).squaredNorm();
}

// Whether segment p0-p1 crosses the triangle's plane inside the triangle (not in its plane).
bool SegmentCrossesTriangle(const Vector3d& p0, const Vector3d& p1, const Vector3d& a,
                            const Vector3d& b, const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  const double s0 = n.dot(p0 - a), s1 = n.dot(p1 - a);
  if ((s0 > 0.0 && s1 > 0.0) || (s0 < 0.0 && s1 < 0.0) || s0 == s1) return false;
  const Vector3d q = p0 + (s0 / (s0 - s1)) * (p1 - p0);
  // q inside: on the inner side of each edge, by the signs of the edge normals along n.
  return n.dot((b - a).cross(q - a)) >= 0.0 && n.dot((c - b).cross(q - b)) >= 0.0 &&
         n.dot((a - c).cross(q - c)) >= 0.0;
}

// Whether segment a + t d, t in [0, 1], meets the box [lo, hi] (slabs).
bool SegmentMeetsBox(const Vector3d& a, const Vector3d& d, const Vector3d& lo, const Vector3d& hi) {
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

Vector3d ClosestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                           const Vector3d& c) {
  // n / d for d >= 0, and 0 where d is 0: a degenerate triangle's point is then one of its
  // corners or edges, not NaN.
  const auto ratio = [](double n, double d) { return d > 0.0 ? n / d : 0.0; };
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * ratio(d1, d1 - d3);
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * ratio(d2, d2 - d6);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + (c - b) * ratio(d4 - d3, (d4 - d3) + (d5 - d6));
  }
  const double denom = ratio(1.0, va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double SegmentTriangleDistanceSquared(const Vector3d& p0, const Vector3d& p1, const Vector3d& t0,
                                      const Vector3d& t1, const Vector3d& t2) {
  if (SegmentCrossesTriangle(p0, p1, t0, t1, t2)) return 0.0;
  double d = std::min((p0 - ClosestOnTriangle(p0, t0, t1, t2)).squaredNorm(),
                      (p1 - ClosestOnTriangle(p1, t0, t1, t2)).squaredNorm());
  d = std::min(d, SegmentSegmentDistanceSquared(p0, p1, t0, t1));
  d = std::min(d, SegmentSegmentDistanceSquared(p0, p1, t1, t2));
  return std::min(d, SegmentSegmentDistanceSquared(p0, p1, t2, t0));
}

TriangleBvh::TriangleBvh(const TriangleMesh& mesh)
    : vertices_(mesh.vertices), triangles_(mesh.triangles) {
  order_.resize(triangles_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  nodes_.reserve(2 * order_.size() + 1);
  if (!order_.empty()) Build(0, static_cast<int>(order_.size()));
}

int TriangleBvh::Build(int first, int count) {
  constexpr int kLeaf = 4;  // triangles a leaf holds at most
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Vector3d clo = lo, chi = hi;  // the centroids' box
  for (int k = first; k < first + count; ++k) {
    const Eigen::Vector3i& t = triangles_[order_[k]];
    Vector3d centroid = Vector3d::Zero();
    for (int j = 0; j < 3; ++j) {
      lo = lo.cwiseMin(vertices_[t[j]]);
      hi = hi.cwiseMax(vertices_[t[j]]);
      centroid += vertices_[t[j]] / 3.0;
    }
    clo = clo.cwiseMin(centroid);
    chi = chi.cwiseMax(centroid);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (count <= kLeaf) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Split at the median centroid along the centroids' longest extent.
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  auto centre = [&](int i) {
    const Eigen::Vector3i& t = triangles_[i];
    return vertices_[t[0]][axis] + vertices_[t[1]][axis] + vertices_[t[2]][axis];
  };
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count, [&](int a, int b) {
                     const double ca = centre(a), cb = centre(b);
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = Build(first, half);
  const int right = Build(first + half, count - half);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

bool TriangleBvh::Touches(const Vector3d& a, const Vector3d& b, double radius) const {
  if (nodes_.empty()) return false;
  const Vector3d d = b - a, grow = Vector3d::Constant(radius);
  const double r2 = radius * radius;
  int stack[64];
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const Node& node = nodes_[stack[--size]];
    // The box grown by the radius holds every point within `radius` of the box.
    if (!SegmentMeetsBox(a, d, node.lo - grow, node.hi + grow)) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Eigen::Vector3i& t = triangles_[order_[k]];
        if (SegmentTriangleDistanceSquared(a, b, vertices_[t[0]], vertices_[t[1]],
                                           vertices_[t[2]]) <= r2) {
          return true;
        }
      }
      continue;
    }
    stack[size++] = node.left;
    stack[size++] = node.right;
  }
  return false;
}

}  // namespace workcell::placement
