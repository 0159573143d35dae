// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tangency line of a fillet near a node (paper §4.1, made precise): a line fitted to
// the points where rays from the feature curve enter the flat part of a region. Two of
// them meet at the corner of a face patch; a corner arc is tangent to two of them.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENCY_LINES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENCY_LINES_H

#include <CGAL/Surface_mesh_patch_layout/internal/bent_tangency_line.h>
#include <CGAL/Surface_mesh_patch_layout/internal/blend_rays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/feature_polyline.h>
#include <CGAL/Surface_mesh_patch_layout/internal/inliers.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Degrees: a tangency line may cross its fillet's spine by this much beyond what a taper explains.
constexpr double max_tangency_line_tilt = 15;
// Fillet radii: the fitting window on a tapered fillet, and on one at a face's corner.
constexpr double tapered_window = 3;
constexpr double tapered_corner_window = 1.5;
// Rays per window at most: the error of the fitted direction falls with the square root
// of their number, and on a fine mesh a ray per edge over many radii costs as much as all
// the offset curves together.
constexpr std::size_t max_tangency_rays = 48;
// A change of radius by more than this fraction over the window is a taper (noise
// changes the estimate by up to a fifth).
constexpr double taper_change = 0.25;
// Rays reach this many fillet radii.
constexpr double ray_reach_in_radii = 6;

// A tangency line: a point on it and its unit direction.
struct Tangency_line
{
  Vec3 origin, direction;
  bool tapered = false; // fitted near the node only: its fillet's radius changes along the window
};

// The line through the points, robust to a few far off: a ray near the other end of the
// edge can run along the next blend and enter the flat part far from the tangency line,
// and one such point tilts a least-squares line by degrees. The line is fitted again to
// the points within `tolerance` (or three times the median distance, on a noisy mesh) of
// the last one. False if fewer than three points remain.
// The main axis is found by power iteration on the 3x3 covariance (twenty steps, from
// the chord of the points): CGAL's linear_least_squares_fitting_3() finds the same axis
// by an eigensolver; the package's thresholds were set with this one, and replacing it
// would move every fitted line by rounding.
inline bool fit_robust_line(const std::vector<Vec3>& points, double tolerance, Vec3& origin, Vec3& direction)
{
  std::vector<char> inlier(points.size(), 1);
  std::vector<double> residual(points.size());
  for(int round = 0; round < 3; ++round)
  {
    std::size_t count = 0;
    Vec3 c;
    for(std::size_t i = 0; i < points.size(); ++i) if(inlier[i]) { c += points[i]; ++count; }
    if(count < 3) return false;
    c = c / double(count);
    Sym3 cov;
    for(std::size_t i = 0; i < points.size(); ++i) if(inlier[i]) cov.add_outer(points[i] - c, 1.);
    Vec3 d = normalized(points.back() - points.front());
    for(int it = 0; it < 20; ++it) d = normalized(cov.apply(d)); // power iteration: main axis
    if(!(squared_norm(d) > 0)) return false;
    origin = c;
    direction = d;
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      const Vec3 u = points[i] - c;
      residual[i] = std::sqrt((std::max)(0., squared_norm(u) - dot(u, d) * dot(u, d)));
    }
    if(!mark_inliers(residual, tolerance, inlier)) break;
  }
  return std::count(inlier.begin(), inlier.end(), char(1)) >= 3;
}

// The tangency line of the side `side` of edge e near node n: a line fitted to the points
// where rays from the feature curve enter the flat part, between `from_radii` and
// `to_radii` fillet radii from the node (by default along the fillet, past the blur of the
// corner), and at most up to as far from the other end. A long window: the line is
// extrapolated to the corner, where an error in its direction counts several times. False
// if there are too few hits. On a tapered fillet the line is bent (see
// bent_tangency_line.h) to be the tangent of the tangency curve nearest to `near`, when
// given.
template <class Context>
bool tangency_line_near(const Context& ctx, std::size_t e, std::size_t side, std::size_t n, Tangency_line& line,
                        double from_radii = 1.5, double to_radii = 10, const Vec3* near = nullptr)
{
  const auto& edge = ctx.graph().edges[e];
  const std::size_t r = side == 0 ? edge.left_region : edge.right_region;
  const typename Context::Polyline pl = ctx.polyline_of(e);
  const double L = pl.length();
  const double kappa = ctx.kappa(e), mean_edge = ctx.mean_edge();
  if(pl.p.size() < 2 || !(kappa > 0) || !(L > 0)) return false;
  const double rad = 1 / kappa;
  double from = (std::min)(from_radii * rad, 0.3 * L);
  double to = (std::min)(to_radii * rad, L - from);
  if(!(to > from)) return false;
  const bool at_start = edge.source_node == n;
  double s0 = at_start ? from : L - from;
  double s1 = at_start ? to : L - to;
  const double r0 = ctx.radius_along(e, pl.index_at(s0));
  double r1 = ctx.radius_along(e, pl.index_at(s1));
  // A fillet whose radius changes along the window has a tangency line that bends: CAD
  // kernels vary the radius smoothly, slowest at the ends. Near the node only, then; for
  // a face's corner (`near` given) as near as the blur of the node blend allows, and bent
  // to the curve there.
  const bool tapered = std::abs(r1 - r0) > taper_change * (std::max)(r0, r1) && to_radii > from_radii + tapered_window;
  line.tapered = tapered;
  if(tapered)
  {
    if(near != nullptr)
    {
      // from half an edge past the start of the flat part (the first guess, the flat
      // vertex nearest to the node: the blur of the node blend ends there)
      from = (std::min)(ctx.distance_along_from(e, n, *near) + 0.5 * mean_edge, 0.3 * L);
      to = (std::min)(from + tapered_corner_window * rad, L - from);
      if(!(to > from)) return false;
    }
    else to = (std::min)(to, from + tapered_window * rad);
    s0 = at_start ? from : L - from;
    s1 = at_start ? to : L - to;
    r1 = ctx.radius_along(e, pl.index_at(s1));
  }
  std::vector<Vec3> hits;
  const std::size_t samples = (std::min)(max_tangency_rays, (std::max<std::size_t>)(4, std::size_t((to - from) / mean_edge) + 1));
  for(std::size_t k = 0; k < samples; ++k)
  {
    const double s = from + (to - from) * double(k) / double(samples - 1);
    const auto start = ray_start(ctx, pl, at_start ? s : L - s, side);
    const double d = shoot_to_flat_part(ctx, start.first, start.second, r, ray_reach_in_radii * rad,
                                        ridge_curvature(ctx, e, pl, at_start ? s : L - s));
    if(std::isfinite(d)) hits.push_back(ctx.point(shoot_to(ctx, start.first, start.second, d)));
  }
  Vec3& origin = line.origin;
  Vec3& direction = line.direction;
  if(!fit_robust_line(hits, mean_edge, origin, direction)) return false;
  // A fillet's tangency line runs along its spine, or as far off it as the radius changes
  // along the window (a tapered fillet: atan of the change of radius over the window's
  // length). On an edge about as short as its radius the window lies in the node blends
  // at both ends, the hits bend with them and the fitted line can cross the spine by 40
  // degrees: if it is more than `max_tangency_line_tilt` further off than the taper
  // explains, the line is the parallel to the spine through the hit at the median
  // distance, within the face.
  const Vec3 a = pl.at(s0).first;
  const Vec3 spine = normalized(pl.at(s1).first - a);
  const double taper = std::atan(std::abs(r1 - r0) / (to - from));
  if(std::acos((std::min)(1., std::abs(dot(spine, direction)))) < taper + max_tangency_line_tilt * M_PI / 180)
  {
    if(tapered && near != nullptr)
    {
      const Vec3 normal = ctx.face_normal(ctx.project(origin, pl.face[pl.index_at(s0)]).first);
      const Vec3 across = normalized(cross(normal, direction));
      if(squared_norm(across) > 0) bend_to_parabola(hits, *near, across, 0.25 * mean_edge, mean_edge, origin, direction);
    }
    return true;
  }
  std::vector<std::pair<double, std::size_t>> off(hits.size());
  for(std::size_t k = 0; k < hits.size(); ++k) off[k] = std::make_pair(distance_to_line(hits[k], a, spine), k);
  std::nth_element(off.begin(), off.begin() + long(off.size() / 2), off.end());
  origin = hits[off[off.size() / 2].second];
  const Vec3 normal = ctx.face_normal(ctx.project(origin, pl.face[pl.index_at(s0)]).first);
  direction = normalized(tangential(spine, normal));
  return squared_norm(direction) > 0;
}

// Where the rays from edge e (on `side`) enter the flat part, from node n up to `until`
// along the curve: a ray every half edge (the outline near a node spans a few edges only,
// and the hits, interpolated where the curvature falls, resolve it below the edge length),
// at most `max_outline_rays`.
constexpr std::size_t max_outline_rays = 40;
template <class Context>
std::vector<Vec3> flat_hits_near(const Context& ctx, std::size_t e, std::size_t side, std::size_t n, double until)
{
  const auto& edge = ctx.graph().edges[e];
  const std::size_t r = side == 0 ? edge.left_region : edge.right_region;
  const typename Context::Polyline pl = ctx.polyline_of(e);
  const double L = pl.length();
  std::vector<Vec3> hits;
  if(pl.p.size() < 2 || !(ctx.kappa(e) > 0) || !(L > 0)) return hits;
  until = (std::min)(until, L);
  const bool at_start = edge.source_node == n;
  const std::size_t samples = (std::min)(max_outline_rays, std::size_t(until / (0.5 * ctx.mean_edge())) + 1);
  for(std::size_t k = 0; k <= samples; ++k)
  {
    const double s = until * double(k) / double(samples);
    const auto start = ray_start(ctx, pl, at_start ? s : L - s, side);
    const double d = shoot_to_flat_part(ctx, start.first, start.second, r, ray_reach_in_radii / ctx.kappa(e),
                                        ridge_curvature(ctx, e, pl, at_start ? s : L - s));
    if(std::isfinite(d)) hits.push_back(ctx.point(shoot_to(ctx, start.first, start.second, d)));
  }
  return hits;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
