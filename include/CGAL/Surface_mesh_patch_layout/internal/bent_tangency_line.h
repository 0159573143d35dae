// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tangency line of a tapered fillet bends: CAD kernels vary the radius along the
// edge smoothly, slowest at its ends, so the distance of the tangency line from the
// edge grows like the square of the distance from the end. A straight line fitted
// along the fillet and extrapolated to the face's corner falls short of it by a good
// part of the change of radius. A parabola fitted in the plane of the face and its
// tangent at the corner do not.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BENT_TANGENCY_LINE_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BENT_TANGENCY_LINE_H

#include <CGAL/Surface_mesh_patch_layout/internal/inliers.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Solves the 3x3 system a x = b by Cramer's rule; false if it is singular.
inline bool solve_3x3(const double a[3][3], const double b[3], double x[3])
{
  auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  if(!(std::abs(d) > 0)) return false;
  for(int c = 0; c < 3; ++c)
  {
    double m[3][3];
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) m[i][j] = j == c ? b[i] : a[i][j];
    x[c] = det(m) / d;
  }
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

// Replaces the line (origin, direction) fitted to `points` by the tangent, at the point
// of the line nearest to `near`, of the parabola u(t) = a + b t + c t^2 fitted to the
// points, where t runs along the line and u along `across` (a unit vector in the face,
// perpendicular to the line). Points off the parabola by more than three times the median
// (and more than `tolerance`) are left out and it is fitted again: a ray near the node
// can run through the blend to the next fillet's tangency line. The line is left as it
// is when fewer than five points remain or when the tangent is more than `keep` off the
// parabola at the points' nearer end (the parabola is not the fillet's).
inline void bend_to_parabola(const std::vector<Vec3>& points, const Vec3& near, const Vec3& across, double tolerance,
                             double keep, Vec3& origin, Vec3& direction)
{
  if(points.size() < 5) return;
  std::vector<double> t(points.size()), u(points.size());
  double lo = 0, hi = 0, scale = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    t[i] = dot(points[i] - origin, direction);
    u[i] = dot(points[i] - origin, across);
    lo = i == 0 ? t[i] : std::min(lo, t[i]);
    hi = i == 0 ? t[i] : std::max(hi, t[i]);
  }
  scale = std::max(hi - lo, 1e-300); // t in units of the points' spread: a well-conditioned system
  std::vector<char> used(points.size(), 1);
  double coef[3] = {0, 0, 0};
  for(int round = 0; round < 3; ++round)
  {
    double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0};
    std::size_t count = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      if(!used[i]) continue;
      const double x = t[i] / scale, p[3] = {1, x, x * x};
      for(int r = 0; r < 3; ++r)
      {
        for(int c = 0; c < 3; ++c) a[r][c] += p[r] * p[c];
        b[r] += p[r] * u[i];
      }
      ++count;
    }
    if(count < 5 || !solve_3x3(a, b, coef)) return;
    std::vector<double> residual(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      const double x = t[i] / scale;
      residual[i] = std::abs(coef[0] + coef[1] * x + coef[2] * x * x - u[i]);
    }
    if(!mark_inliers(residual, tolerance, used)) break;
  }
  const double x = dot(near - origin, direction) / scale;
  const double value = coef[0] + coef[1] * x + coef[2] * x * x, slope = (coef[1] + 2 * coef[2] * x) / scale;
  const Vec3 o = origin + direction * (x * scale) + across * value;
  const Vec3 d = normalized(direction + across * slope);
  // the tangent must still run along the points it came from
  const double end = std::abs(t.front() - x * scale) < std::abs(t.back() - x * scale) ? t.front() : t.back();
  const double line_there = value + slope * (end - x * scale);
  const double xe = end / scale, parabola_there = coef[0] + coef[1] * xe + coef[2] * xe * xe;
  if(!(squared_norm(d) > 0) || !(std::abs(line_there - parabola_there) <= keep)) return;
  origin = o;
  direction = d;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BENT_TANGENCY_LINE_H
