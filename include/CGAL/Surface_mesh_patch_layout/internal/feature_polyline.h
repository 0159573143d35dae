// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A feature curve as a 3D polyline with its arc length, for the patch layout's
// measures along a curve: points and tangents at an arc length, closest points.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FEATURE_POLYLINE_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FEATURE_POLYLINE_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

template <class FaceDescriptor>
struct Feature_polyline
{
  std::vector<Vec3> p;
  std::vector<FaceDescriptor> face; // of each point: where to look for points near it
  std::vector<double> s;            // cumulative arc length; one more than p on a loop
  bool closed = false;

  double length() const { return s.empty() ? 0 : s.back(); }
  // the point at arc length t, and the unit tangent there
  std::pair<Vec3, Vec3> at(double t) const
  {
    const std::size_t n = p.size();
    if(n == 1) return {p[0], Vec3()};
    t = wrapped(t);
    const std::size_t i = index_at(t);
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % n];
    const double seg = s[i + 1] - s[i];
    const double u = seg > 0 ? (t - s[i]) / seg : 0.;
    return {a * (1 - u) + b * u, normalized(b - a)};
  }
  // t brought into [0, length]: around a loop, clamped on an open curve
  double wrapped(double t) const
  {
    const double L = length();
    if(closed && L > 0) { t = std::fmod(t, L); if(t < 0) t += L; }
    return (std::max)(0., (std::min)(L, t));
  }
  // the index of the point that starts the segment at arc length t
  std::size_t index_at(double t) const
  {
    if(s.size() < 2) return 0;
    const std::size_t k = std::size_t(std::upper_bound(s.begin(), s.end(), wrapped(t)) - s.begin());
    return (std::min)((std::max<std::size_t>)(k, 1), s.size() - 1) - 1;
  }
  double closest(const Vec3& q) const { return closest_with_distance(q).first; }
  double distance_to(const Vec3& q) const { return closest_with_distance(q).second; }
  // arc length of the point closest to q, and its distance to q
  std::pair<double, double> closest_with_distance(const Vec3& q) const
  {
    double best = std::numeric_limits<double>::infinity(), best_t = 0;
    const std::size_t segments = closed ? p.size() : p.size() - 1;
    for(std::size_t k = 0; k < segments; ++k)
    {
      const Vec3& a = p[k];
      const Vec3& b = p[(k + 1) % p.size()];
      const double L2 = squared_norm(b - a);
      const double u = L2 > 0 ? (std::max)(0., (std::min)(1., dot(q - a, b - a) / L2)) : 0.;
      const double d = squared_distance(a + (b - a) * u, q);
      if(d < best) { best = d; best_t = s[k] + u * (s[k + 1] - s[k]); }
    }
    return std::make_pair(best_t, std::sqrt(best));
  }
};

inline double distance_to_line(const Vec3& q, const Vec3& origin, const Vec3& direction)
{
  const Vec3 v = q - origin;
  return norm(v - direction * dot(v, direction));
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
