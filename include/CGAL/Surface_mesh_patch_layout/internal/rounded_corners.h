// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Rounded corners of a face patch (paper §4.1, made precise). At a reflex corner of a
// region (the inner corner of an L-shaped face) the flat part ends in an arc around the
// node blend; at a convex corner, where a blend rolls a small fillet around a large one,
// in a large arc. The offset node is replaced by the two ends of that arc, one for each
// edge, and the arc becomes the node curve between them, so that the node patch is the
// whole blend.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_ROUNDED_CORNERS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_ROUNDED_CORNERS_H

#include <CGAL/Surface_mesh_patch_layout/internal/corner_arc.h>
#include <CGAL/Surface_mesh_patch_layout/internal/feature_polyline.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/tangency_lines.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Interior angles (radians) above the first are reflex corners; between the second and
// the first, nearly straight: a split or nothing.
constexpr double reflex_angle = 200 * M_PI / 180, convex_angle = 150 * M_PI / 180;
// Degrees: tangency lines closer to parallel make no corner an arc can round.
constexpr double min_arc_corner_angle = 10;
// An arc fitted with fewer samples, or farther from them (relative RMS), is no arc.
constexpr std::size_t min_arc_samples = 5;
constexpr double max_arc_rms = 0.05;

// A rounded corner found: the arc's ends, its radius and its points on the mesh.
template <class FaceLocation>
struct Rounded_corner
{
  Vec3 start, end;
  double radius = 0;
  std::vector<FaceLocation> locations;
};

// The arc of the flat part of region r at node n, between its edges e1 (on side s1) and
// e2: the circle tangent to the two tangency lines that fits the points where rays near
// the node enter the flat part. False when that fit fails.
template <class Context>
bool fit_rounded_corner(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes, std::size_t n, std::size_t r,
                        std::size_t e1, std::size_t s1, std::size_t e2, std::size_t s2,
                        Rounded_corner<typename Context::Face_location>& out)
{
  const double rad1 = 1 / ctx.kappa(e1), rad2 = 1 / ctx.kappa(e2), mean_edge = ctx.mean_edge();
  double from1 = 1.5, from2 = 1.5; // where the tangency lines are fitted, in fillet radii from the node
  for(int attempt = 0; attempt < 2; ++attempt)
  {
    Tangency_line line1, line2;
    if(!tangency_line_near(ctx, e1, s1, n, line1, from1, from1 + 8.5) ||
       !tangency_line_near(ctx, e2, s2, n, line2, from2, from2 + 8.5)) return false;
    const Vec3 o1 = line1.origin, o2 = line2.origin;
    Vec3 d1 = line1.direction, d2 = line2.direction;
    // directed away from the node, along the fillets
    if(dot(d1, ctx.tangent_at_node(e1, n)) < 0) d1 = -d1;
    if(dot(d2, ctx.tangent_at_node(e2, n)) < 0) d2 = -d2;
    const double c = dot(d1, d2);
    if(std::abs(c) > std::cos(min_arc_corner_angle * M_PI / 180)) return false;
    const Vec3 w = o1 - o2;
    const double den = 1 - c * c, p = dot(d1, w), q = dot(d2, w);
    const double t1 = (c * q - p) / den, t2 = (q - c * p) / den;
    const Vec3 corner = (o1 + d1 * t1 + o2 + d2 * t2) * 0.5;
    if(distance(o1 + d1 * t1, o2 + d2 * t2) > 2 * mean_edge) return false; // the lines do not meet
    // the outline near the node: hits off the straight lines
    std::vector<Vec3> samples;
    const double tol = 0.25 * mean_edge;
    auto off_lines = [&](const Vec3& h) { return distance_to_line(h, o1, d1) > tol && distance_to_line(h, o2, d2) > tol; };
    for(const Vec3& h : flat_hits_near(ctx, e1, s1, n, from1 * rad1)) if(off_lines(h)) samples.push_back(h);
    for(const Vec3& h : flat_hits_near(ctx, e2, s2, n, from2 * rad2)) if(off_lines(h)) samples.push_back(h);
    const double max_radius = 10 * (std::max)(rad1, rad2);
    const Corner_arc arc = fit_corner_arc(corner, d1, d2, samples, max_radius);
    // a true arc: enough samples, all close to the circle (the outline of a blurred sharp
    // corner or of noise fits a circle far worse)
    if(!arc.valid || samples.size() < min_arc_samples || arc.rms > max_arc_rms * arc.radius) return false;
    // the arc must end before the part of the lines they were fitted to; else fit them
    // further out once more
    const double a1 = ctx.distance_along_from(e1, n, arc.start) / rad1, a2 = ctx.distance_along_from(e2, n, arc.end) / rad2;
    if(a1 > from1 || a2 > from2)
    {
      from1 = (std::max)(from1, a1 + 1);
      from2 = (std::max)(from2, a2 + 1);
      continue;
    }
    out.locations.clear();
    // walked from the first guess of the offset node, near the corner
    auto near = nodes.nodes[nodes.of_corner.at(Node_region(n, r))].location.first;
    for(const Vec3& x : arc.points(mean_edge))
    {
      const auto l = ctx.project(x, near);
      near = l.first;
      if(ctx.region_of(l.first) != r) return false;
      out.locations.push_back(l);
    }
    out.start = arc.start;
    out.end = arc.end;
    out.radius = arc.radius;
    return true;
  }
  return false;
}

// The offset nodes with every rounded corner replaced by the two ends of its arc (see
// above). At a convex corner only a large arc counts: a small one is the blur of a sharp
// corner (a sphere blend touches the face in one point). Between two fillets that end
// side by side on the border there is no node blend to round.
template <class ConcurrencyTag, class Context>
Offset_nodes<typename Context::Layout> round_corners(const Context& ctx, Offset_nodes<typename Context::Layout> in)
{
  typedef Offset_nodes<typename Context::Layout> Nodes;
  typedef Rounded_corner<typename Context::Face_location> Corner;
  std::vector<Node_region> keys;
  for(const auto& entry : in.of_corner) keys.push_back(entry.first);
  // the fits, independent of each other (in parallel with ConcurrencyTag: they read the
  // context and the first offset nodes only), then the arcs added in the order of the keys
  std::vector<std::optional<Corner>> fitted(keys.size());
  parallel_for<ConcurrencyTag>(keys.size(), [&](std::size_t k) {
    const std::size_t n = keys[k].first, r = keys[k].second;
    const auto bounding = ctx.bounding_edges(n, r);
    if(bounding.size() != 2 || bounding[0].first == bounding[1].first || ctx.between_fillets_ending_on_border(n, r)) return;
    const std::size_t e1 = bounding[0].first, s1 = bounding[0].second, e2 = bounding[1].first, s2 = bounding[1].second;
    const double angle = interior_angle(ctx, in, n, r, e1, e2);
    const bool reflex = angle > reflex_angle;
    if(!reflex && angle > convex_angle) return;
    Corner corner;
    if(!fit_rounded_corner(ctx, in, n, r, e1, s1, e2, s2, corner)) return;
    if(!reflex && corner.radius < (std::max)(3 * ctx.mean_edge(), 1 / (std::max)(ctx.kappa(e1), ctx.kappa(e2)))) return;
    fitted[k] = std::move(corner);
  });
  for(std::size_t k = 0; k < keys.size(); ++k)
  {
    if(!fitted[k]) continue;
    const Node_region& key = keys[k];
    const std::size_t n = key.first, r = key.second;
    const auto bounding = ctx.bounding_edges(n, r);
    const std::size_t e1 = bounding[0].first, e2 = bounding[1].first;
    const Corner& corner = *fitted[k];
    auto make_node = [&](std::size_t e, const Vec3& p, typename Context::face_descriptor near) {
      typename Nodes::Offset_node o;
      o.node = n;
      o.region = r;
      o.edge = e;
      o.location = ctx.project(p, near);
      in.nodes.push_back(o);
      in.of_arc_end[Node_region_edge(n, r, e)] = in.nodes.size() - 1;
      return in.nodes.size() - 1;
    };
    typename Nodes::Corner_arc_curve curve;
    curve.node = n;
    curve.start = make_node(e1, corner.start, corner.locations.front().first);
    curve.end = make_node(e2, corner.end, corner.locations.back().first);
    curve.locations = corner.locations;
    curve.locations.front() = in.nodes[curve.start].location;
    curve.locations.back() = in.nodes[curve.end].location;
    in.arcs.push_back(curve);
    in.rounded.insert(key);
  }
  for(auto it = in.of_corner.begin(); it != in.of_corner.end();)
    it = in.rounded.count(it->first) ? in.of_corner.erase(it) : std::next(it);
  in.drop_unused();
  return in;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
