// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rays across a blend (paper §4.2): straightest geodesics shot from a feature curve,
// perpendicular to it, into a region, and where they enter its flat part. The offset
// curves are made of them; the tangency lines that place the offset nodes at the corners
// of the faces are fitted to their hits.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BLEND_RAYS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BLEND_RAYS_H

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

// Rays near a node stop within this many radii of it (see ridge_curvature()).
constexpr double ridge_node_clearance = 2;
// A ray whose hit lies within this many edge lengths of the feature curve may be a blend
// narrower than the blur of the curvature (see narrow_blend_tangency()).
constexpr double narrow_blend_width = 2;

// A ray from the feature curve pl of a context's edge at arc length t into the region:
// where it starts, and its direction (perpendicular to the curve, to its left for side 0).
template <class Context>
std::pair<typename Context::Face_location, Vec3> ray_start(const Context& ctx, const typename Context::Polyline& pl, double t,
                                                           std::size_t side)
{
  const auto pt = pl.at(t);
  const typename Context::Face_location l = ctx.project(pt.first, pl.face[pl.index_at(t)]);
  const Vec3 n = ctx.face_normal(l.first);
  // the tangent over two edge lengths on either side: the tangent of one segment flips
  // where a smoothed curve on a noisy mesh jitters back by a hair, and the ray with it
  const double reach = 2 * ctx.mean_edge();
  const double t0 = pl.closed ? t - reach : (std::max)(0., t - reach);
  const double t1 = pl.closed ? t + reach : (std::min)(pl.length(), t + reach);
  Vec3 tangent = normalized(pl.at(t1).first - pl.at(t0).first);
  if(squared_norm(tangent) == 0) tangent = pt.second;
  Vec3 dir = normalized(cross(n, tangent));
  if(side == 1) dir = -dir;
  return {l, dir};
}

// On a noisy mesh, the curvature of the ridge of edge e's blend at arc length s of its
// feature curve pl: the inverse of its radius there (see Layout_context::radius_along()).
// NaN on a clean mesh, where the largest value along a ray is the ridge's (see
// shoot_to_flat_part()), and within `ridge_node_clearance` radii of a node: the ridge
// runs into the node blend there, whose curvature is not the fillet's (lower in the
// saddle where a convex and a concave fillet meet).
template <class Context>
double ridge_curvature(const Context& ctx, std::size_t e, const typename Context::Polyline& pl, double s)
{
  const double none_found = std::numeric_limits<double>::quiet_NaN();
  if(ctx.flat_normal_angle() > 0) return none_found;
  const double rad = ctx.radius_along(e, pl.index_at(s));
  if(!(rad > 0)) return none_found;
  if(!ctx.graph().edges[e].is_closed() && (std::min)(s, pl.length() - s) < ridge_node_clearance * rad) return none_found;
  return 1 / rad;
}

// Where the ray from `start` along `dir` is after `length`.
template <class Context>
typename Context::Face_location shoot_to(const Context& ctx, const typename Context::Face_location& start, const Vec3& dir,
                                         double length)
{
  const auto path = ctx.walker().walk(start, dir, length, [](typename Context::face_descriptor) { return true; });
  return path.points.back().location;
}

// Where the ray enters the first face of region r whose normal is within the context's
// flat normal angle of that of the face where the walk ended (in the plane); infinite when
// the normals cannot tell (a noisy mesh, or a blend that turns too little for the noise
// of the normals), or find nothing before point `until`.
template <class Context, class Path>
double tangency_by_normals(const Context& ctx, const Path& path, std::size_t r, std::size_t until, bool cut,
                           typename Context::face_descriptor last)
{
  const double none_found = std::numeric_limits<double>::infinity();
  const auto& pts = path.points;
  const double flat_angle = ctx.flat_normal_angle();
  if(!(flat_angle > 0) || pts.size() < 2) return none_found;
  const Vec3 plane = ctx.face_normal(last), blend = ctx.face_normal(pts[0].location.first);
  const double turned = std::acos((std::max)(-1., (std::min)(1., dot(plane, blend))));
  if(turned < 4 * flat_angle) return none_found;
  const double cos_flat = std::cos(flat_angle);
  for(std::size_t k = 1; k <= until && k < pts.size(); ++k)
  {
    // the segment from point k - 1 to k lies in the face of point k (see shoot_to_flat_part())
    const auto f = cut && k + 1 == pts.size() ? last : pts[k].location.first;
    if(ctx.region_of(f) == r && dot(ctx.face_normal(f), plane) > cos_flat) return pts[k - 1].length;
  }
  return none_found;
}

// The half height of the blurred curvature step is the tangency line only for a blend
// wider than the blur: a narrow one (a shallow ridge, 1.5 edges wide) blurs into a bump
// whose half height lies further out, by up to the blur's radius. On a mesh whose flat
// faces are flat, the tangency line is where the ray enters the first face as flat as the
// plane beyond (tangency_by_normals()), if that comes first.
template <class Context, class Path>
double narrow_blend_tangency(const Context& ctx, double by_curvature, const Path& path, std::size_t r, std::size_t until,
                             bool cut, typename Context::face_descriptor last)
{
  if(by_curvature > narrow_blend_width * ctx.mean_edge()) return by_curvature; // wider than the blur
  return (std::min)(by_curvature, tangency_by_normals(ctx, path, r, until, cut, last));
}

// The length of the ray until it enters the flat part of region r: where |k_max| falls
// below half of the height of the step (the ray starts on the ridge of the blend, so this
// is the half height of its blurred curvature step: the tangency line, for a blend of any
// radius, variable or not), or into an initial face. NaN if it leaves the region first or
// never gets there within `max_length`. The height is the largest value on the way, or
// `ridge` when given (the curvature of the ridge where the ray starts, see
// ridge_curvature()): on a noisy mesh the largest value lies above the ridge by the
// noise, and its half height closer to the ridge.
template <class Context>
double shoot_to_flat_part(const Context& ctx, const typename Context::Face_location& start, const Vec3& dir, std::size_t r,
                          double max_length, double ridge = std::numeric_limits<double>::quiet_NaN())
{
  typedef typename Context::face_descriptor face_descriptor;
  const std::size_t none = Context::none;
  const bool fixed_height = std::isfinite(ridge) && ridge > 0;
  // the smoothed curve may run a little on the other side of the region boundary, so the
  // ray may cross other faces until it reaches r, but not after
  bool reached = ctx.region_of(start.first) == r;
  // The walk also stops after a face of r whose corners all lie below half of a curvature
  // the ray has already seen (every point of a face it entered before lies at least as
  // high as that face's lowest corner): the scan below finds its answer in that face at
  // the latest, and the rest of the way (rays reach several fillet radii) is saved. The
  // last point of a walk cut short lies in the next face; it is read as a point of the
  // face walked through, as it would be on the whole walk.
  double seen = fixed_height ? ridge : ctx.k_at(start);
  bool cut_next = false, cut = false;
  face_descriptor last_walked = start.first;
  auto keep_going = [&](face_descriptor f) {
    if(cut_next) { cut = true; return false; }
    const std::size_t region = ctx.region_of(f);
    reached = reached || region == r;
    if(reached && region != r && region != none) return false;
    const auto c = ctx.walker().corners(f);
    const double k0 = ctx.vertex_k(c[0]), k1 = ctx.vertex_k(c[1]), k2 = ctx.vertex_k(c[2]);
    cut_next = region == r && (std::max)(k0, (std::max)(k1, k2)) < 0.5 * seen;
    if(!fixed_height) seen = (std::max)(seen, (std::min)(k0, (std::min)(k1, k2)));
    last_walked = f;
    return true;
  };
  const auto path = ctx.walker().walk(start, dir, max_length, keep_going);
  const auto& pts = path.points;
  double highest = fixed_height ? ridge : pts.empty() ? 0. : ctx.k_at(pts[0].location);
  for(std::size_t k = 0; k + 1 < pts.size(); ++k)
  {
    const face_descriptor f = cut && k + 2 == pts.size() ? last_walked : pts[k + 1].location.first;
    if(ctx.region_of(f) == r && ctx.is_initial(f))
      return narrow_blend_tangency(ctx, pts[k + 1].length, path, r, k + 1, cut, last_walked);
    const double k0 = ctx.k_at(pts[k].location), k1 = ctx.k_at(pts[k + 1].location);
    if(!fixed_height) highest = (std::max)(highest, k0);
    const double flat = 0.5 * highest;
    if(k1 < flat && ctx.region_of(f) == r)
    {
      const double u = k0 > k1 ? (std::max)(0., (std::min)(1., (k0 - flat) / (k0 - k1))) : 1.;
      return narrow_blend_tangency(ctx, pts[k].length + u * (pts[k + 1].length - pts[k].length), path, r, k + 1, cut, last_walked);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Whether q, where a ray from edge e (curve pl) entered the flat part of region r near
// node n, lies nearer to the curve of another edge of r at n than to e's: the ray ran
// past the corner of the flat part into the strip of that edge, and q is not on e's
// tangency line.
template <class Context>
bool nearer_to_other_edge(const Context& ctx, const Vec3& q, const typename Context::Polyline& pl, std::size_t e,
                          std::size_t n, std::size_t r)
{
  const double own = pl.distance_to(q);
  for(const auto& other : ctx.bounding_edges(n, r))
    if(other.first != e && ctx.polyline_of(other.first).distance_to(q) < own) return true;
  return false;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
