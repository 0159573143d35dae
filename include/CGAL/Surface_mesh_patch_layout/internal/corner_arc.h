// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rounded reflex corner of a flat face: where a convex fillet turns around a concave
// edge (the inner corner of an L-shaped face), the flat part of the face ends in a circle
// arc tangent to the two straight tangency lines of the fillets. The node blend (a torus)
// is bounded by that arc, so the layout follows it instead of the chord between its ends.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CORNER_ARC_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CORNER_ARC_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

struct Corner_arc
{
  bool valid = false;
  Vec3 center;
  double radius = 0;
  Vec3 start, end;   // the tangency points on the first and on the second line
  double rms = 0;    // root mean square distance of the fitted samples to the circle

  // Points of the arc from `start` to `end` (the side facing the corner), about
  // `spacing` apart, both ends included.
  std::vector<Vec3> points(double spacing) const
  {
    std::vector<Vec3> out;
    if(!valid) return out;
    const Vec3 a = start - center, b = end - center;
    const Vec3 axis = normalized(cross(a, b));
    const double angle = std::atan2(dot(cross(a, b), axis), dot(a, b)); // in (0, pi)
    const int n = std::max(2, int(std::ceil(angle * radius / spacing)));
    const Vec3 u = normalized(a), w = cross(axis, u);
    for(int k = 0; k <= n; ++k)
    {
      const double t = angle * double(k) / double(n);
      out.push_back(center + (u * std::cos(t) + w * std::sin(t)) * radius);
    }
    out.front() = start;
    out.back() = end;
    return out;
  }
};

// The circle tangent to the two lines through `corner` with unit directions d1, d2 (they
// leave the corner along the lines, away from the node), centred on their bisector, whose
// radius best fits `samples` (points of the flat face's outline near the corner, off the
// lines). Invalid if the lines are nearly parallel or too few samples are given.
inline Corner_arc fit_corner_arc(const Vec3& corner, const Vec3& d1, const Vec3& d2, const std::vector<Vec3>& samples,
                                 double max_radius)
{
  Corner_arc arc;
  const double c = std::max(-1., std::min(1., dot(d1, d2)));
  const double phi = std::acos(c); // the opening angle between the lines
  if(samples.size() < 3 || phi < 10 * M_PI / 180 || phi > 170 * M_PI / 180 || !(max_radius > 0)) return arc;
  const Vec3 bisector = normalized(d1 + d2);
  const double to_center = 1 / std::sin(phi / 2), to_tangency = 1 / std::tan(phi / 2); // per unit radius
  auto cost = [&](double rho) {
    const Vec3 m = corner + bisector * (rho * to_center);
    double s = 0;
    for(const Vec3& q : samples) { const double r = distance(q, m) - rho; s += r * r; }
    return s;
  };
  // coarse scan, then golden section around the best (the cost is smooth and unimodal
  // near its minimum, but may have a far local one)
  const int steps = 200;
  double best = 0, best_cost = cost(0);
  for(int k = 1; k <= steps; ++k)
  {
    const double rho = max_radius * double(k) / steps, v = cost(rho);
    if(v < best_cost) { best_cost = v; best = rho; }
  }
  double lo = std::max(0., best - max_radius / steps), hi = best + max_radius / steps;
  const double g = (std::sqrt(5.) - 1) / 2;
  for(int it = 0; it < 60; ++it)
  {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if(cost(x1) < cost(x2)) hi = x2; else lo = x1;
  }
  const double rho = 0.5 * (lo + hi);
  if(!(rho > 0)) return arc;
  arc.radius = rho;
  arc.center = corner + bisector * (rho * to_center);
  arc.start = corner + d1 * (rho * to_tangency);
  arc.end = corner + d2 * (rho * to_tangency);
  arc.rms = std::sqrt(cost(rho) / double(samples.size()));
  arc.valid = true;
  return arc;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
