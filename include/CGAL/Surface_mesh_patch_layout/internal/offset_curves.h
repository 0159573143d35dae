// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Offset curves (paper §4.2): each feature curve sampled by arc length between its two
// offset nodes, a ray from each sample into the region until it enters the flat part (the
// distance function d), d smoothed by a hat convolution, and the rays shot again with the
// smoothed lengths. Also the layout curves they become, with the new offset nodes at the
// split ends.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_OFFSET_CURVES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_OFFSET_CURVES_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/internal/blend_rays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/tangency_lines.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/for_each.h>

#include <boost/range/counting_range.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Smooths `d` (samples at uniform spacing over [a, b]) by convolution with a hat of
// half-width `half_width` samples, after extending it by point mirroring at both ends
// (d(a - x) = 2 d(a) - d(a + x)), which keeps the end values; periodic if `closed`.
inline std::vector<double> convolve_with_hat(const std::vector<double>& d, double half_width, bool closed)
{
  const long n = long(d.size());
  if(n < 3 || !(half_width > 0)) return d;
  long w = (std::max)(1L, long(std::ceil(half_width)));
  if(!closed) w = (std::min)(w, n - 1); // one mirror image on each side suffices
  auto value = [&](long k) -> double {
    if(closed) return d[std::size_t(((k % n) + n) % n)];
    if(k < 0) return 2 * d[0] - d[std::size_t(-k)];
    if(k >= n) return 2 * d[std::size_t(n - 1)] - d[std::size_t(2 * (n - 1) - k)];
    return d[std::size_t(k)];
  };
  std::vector<double> out(d.size());
  for(long i = 0; i < n; ++i)
  {
    double s = 0, ws = 0;
    for(long j = -w; j <= w; ++j)
    {
      const double weight = 1 - std::abs(double(j)) / (double(w) + 1);
      s += weight * value(i + j);
      ws += weight;
    }
    out[std::size_t(i)] = s / ws;
  }
  if(!closed) { out.front() = d.front(); out.back() = d.back(); } // equal by symmetry; exact here
  return out;
}

// Samples of an offset curve are about a mean edge length apart, at most this many a curve.
constexpr double max_offset_samples = 2000;

// The offset curve of one side of one feature edge, before it joins the layout.
template <class FaceLocation>
struct Offset_curve_samples
{
  static constexpr std::size_t none = no_region;
  std::size_t edge = none, side = 0, region = none;
  bool valid = false, closed = false;
  std::size_t start = none, end = none; // offset nodes (none at a split end)
  bool start_split = false, end_split = false;
  std::vector<FaceLocation> locations;
  std::vector<double> raw_distance, distance;
};

// Drops the inner points of an open offset curve that do not advance along the feature
// curve pl: where the curve bends into a node its rays fan out, and on a noisy mesh the
// hit of the last ray can fall behind the offset node, across the node curve there.
template <class Context>
void keep_in_order_along(const Context& ctx, const typename Context::Polyline& pl, std::vector<typename Context::Face_location>& locations)
{
  if(locations.size() < 3) return;
  const double last = pl.closest(ctx.point(locations.back()));
  std::vector<typename Context::Face_location> kept(1, locations.front());
  double at = pl.closest(ctx.point(locations.front()));
  for(std::size_t k = 1; k + 1 < locations.size(); ++k)
  {
    const double t = pl.closest(ctx.point(locations[k]));
    if(t > at && t < last) { kept.push_back(locations[k]); at = t; }
  }
  kept.push_back(locations.back());
  locations.swap(kept);
}

// The offset curve of edge e into the region on `side`, between the offset nodes of its
// ends (or, at a split end, from the first valid value of its distance function); not
// valid where it has none (its offset nodes coincide: the side is not offset).
template <class Context>
Offset_curve_samples<typename Context::Face_location> offset_curve(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes,
                                                                   std::size_t e, std::size_t side, double support)
{
  typedef typename Context::Face_location Face_location;
  const std::size_t none = Context::none;
  const auto& edge = ctx.graph().edges[e];
  Offset_curve_samples<Face_location> job;
  job.edge = e;
  job.side = side;
  job.region = side == 0 ? edge.left_region : edge.right_region;
  job.closed = edge.is_closed();
  const std::size_t r = job.region;
  const typename Context::Polyline pl = ctx.polyline_of(e);
  const double L = pl.length(), kappa = ctx.kappa(e);
  if(pl.p.size() < 2 || !(L > 0) || !(kappa > 0)) return job;
  const double max_ray = ray_reach_in_radii / kappa;
  double a = 0, b = L;
  Face_location node_a, node_b;
  const Face_location *section_a = nullptr, *section_b = nullptr; // ends placed at a split corner
  if(!job.closed)
  {
    job.start = nodes.at(edge.source_node, r, e);
    job.end = nodes.at(edge.target_node, r, e);
    job.start_split = nodes.is_split(edge.source_node, r);
    job.end_split = nodes.is_split(edge.target_node, r);
    if((!job.start_split && job.start == none) || (!job.end_split && job.end == none)) return job;
    if(!job.start_split && !job.end_split && job.start == job.end) return job; // coinciding: not offset
    section_a = nodes.section_end_of(edge.source_node, r, e);
    section_b = nodes.section_end_of(edge.target_node, r, e);
    if(!job.start_split || section_a) { node_a = section_a ? *section_a : nodes.nodes[job.start].location; a = pl.closest(ctx.point(node_a)); }
    if(!job.end_split || section_b) { node_b = section_b ? *section_b : nodes.nodes[job.end].location; b = pl.closest(ctx.point(node_b)); }
    if(!(b > a)) return job;
  }
  const double spacing = (std::max)(ctx.mean_edge(), L / max_offset_samples);
  const std::size_t intervals = (std::max<std::size_t>)(2, std::size_t(std::lround((b - a) / spacing)));
  const std::size_t samples = job.closed ? intervals : intervals + 1;
  const double dt = (b - a) / double(intervals);
  std::vector<double> d(samples, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::pair<Face_location, Vec3>> starts(samples);
  for(std::size_t k = 0; k < samples; ++k)
  {
    starts[k] = ray_start(ctx, pl, a + dt * double(k), side);
    d[k] = shoot_to_flat_part(ctx, starts[k].first, starts[k].second, r, max_ray, ridge_curvature(ctx, e, pl, a + dt * double(k)));
  }
  // the ends: distance to the offset node (an arc of the fillet's radius), or at a split
  // the first valid value from that end
  auto arc = [&](double chord) { const double rad = 1 / kappa; return chord < 2 * rad ? 2 * rad * std::asin(chord / (2 * rad)) : chord; };
  // At a split end, a ray near the node may run past the corner of the flat part into the
  // strip of the node's other edge of r (next to a short edge it even passes the offset of
  // that edge): a hit nearer to the other edge's curve than to e's is not e's.
  auto hit_of_other_edge = [&](std::size_t k, std::size_t node) {
    return nearer_to_other_edge(ctx, ctx.point(shoot_to(ctx, starts[k].first, starts[k].second, d[k])), pl, e, node, r);
  };
  std::size_t first = 0, last = samples - 1;
  if(!job.closed)
  {
    if(job.start_split && !section_a) { while(first < samples && (!std::isfinite(d[first]) || hit_of_other_edge(first, edge.source_node))) ++first; }
    else d[0] = arc(distance(pl.at(a).first, ctx.point(node_a)));
    if(job.end_split && !section_b) { while(last > first && (!std::isfinite(d[last]) || hit_of_other_edge(last, edge.target_node))) --last; }
    else d[samples - 1] = arc(distance(pl.at(b).first, ctx.point(node_b)));
    if(first >= last || !std::isfinite(d[first]) || !std::isfinite(d[last])) return job;
  }
  std::vector<double> dv(d.begin() + long(first), d.begin() + long(last) + 1);
  std::vector<std::pair<Face_location, Vec3>> sv(starts.begin() + long(first), starts.begin() + long(last) + 1);
  job.raw_distance = dv;
  // undefined values: linear between the nearest defined ones (periodically for loops)
  const std::size_t m = dv.size();
  std::vector<std::size_t> defined;
  for(std::size_t k = 0; k < m; ++k) if(std::isfinite(dv[k])) defined.push_back(k);
  if(defined.empty()) return job;
  for(std::size_t k = 0; k < m; ++k)
  {
    if(std::isfinite(dv[k])) continue;
    auto hi = std::upper_bound(defined.begin(), defined.end(), k);
    const bool has_hi = hi != defined.end(), has_lo = hi != defined.begin();
    if(has_lo && has_hi) { const std::size_t i0 = *(hi - 1), i1 = *hi; dv[k] = dv[i0] + (dv[i1] - dv[i0]) * double(k - i0) / double(i1 - i0); }
    else if(job.closed) { const std::size_t i0 = defined.back(), i1 = defined.front(); const double span = double(i1 + m - i0); const double u = double((k + m - i0) % m) / span; dv[k] = dv[i0] + (dv[i1] - dv[i0]) * u; }
    else dv[k] = has_lo ? dv[*(hi - 1)] : dv[*hi];
  }
  // the convolution: support a fraction of the curve's length
  const double length = dt * double(job.closed ? m : m - 1);
  job.distance = convolve_with_hat(dv, 0.5 * support * length / dt, job.closed);
  // the offset curve: the rays again, with the smoothed lengths
  for(std::size_t k = 0; k < m; ++k)
  {
    if(!job.closed && k == 0 && (!job.start_split || section_a)) { job.locations.push_back(node_a); continue; }
    if(!job.closed && k + 1 == m && (!job.end_split || section_b)) { job.locations.push_back(node_b); continue; }
    job.locations.push_back(shoot_to(ctx, sv[k].first, sv[k].second, job.distance[k]));
  }
  if(!job.closed) keep_in_order_along(ctx, pl, job.locations);
  job.valid = true;
  return job;
}

// The offset curves of a layout, in the order of their edges and sides, with the offset
// nodes their split ends add (numbered after the given ones).
template <class Layout>
struct Offset_curves
{
  std::vector<typename Layout::Curve> curves;
  std::vector<typename Layout::Offset_node> split_ends;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> of_edge_side;      // (edge, side): index in curves
  std::map<Node_region, std::vector<std::size_t>> split_ends_at;                 // (node, region): offset node indices
};

// Every offset curve (computed independently per edge and side, in parallel if the tag
// says so; the result does not depend on it), as layout curves.
template <class ConcurrencyTag, class Context>
Offset_curves<typename Context::Layout> compute_offset_curves(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes,
                                                              double support)
{
  typedef typename Context::Layout Layout;
  const auto& graph = ctx.graph();
  std::vector<std::pair<std::size_t, std::size_t>> jobs;
  for(std::size_t e = 0; e < graph.edges.size(); ++e)
    if(!graph.edges[e].is_border())
      for(std::size_t side = 0; side < 2; ++side) jobs.emplace_back(e, side);
  std::vector<Offset_curve_samples<typename Context::Face_location>> results(jobs.size());
  CGAL::for_each<ConcurrencyTag>(boost::counting_range(std::size_t(0), jobs.size()), [&](std::size_t j) {
    results[j] = offset_curve(ctx, nodes, jobs[j].first, jobs[j].second, support);
    return true;
  });

  Offset_curves<Layout> out;
  auto split_end = [&](std::size_t n, std::size_t r, std::size_t e, const typename Context::Face_location& l) {
    typename Layout::Offset_node o;
    o.node = n;
    o.region = r;
    o.edge = e;
    o.location = l;
    const std::size_t index = nodes.nodes.size() + out.split_ends.size();
    out.split_ends_at[Node_region(n, r)].push_back(index);
    out.split_ends.push_back(o);
    return index;
  };
  for(const auto& job : results)
  {
    if(!job.valid) continue; // e.g. its offset nodes coincide: this side is not offset
    typename Layout::Curve c;
    c.type = Layout_curve_type::OFFSET;
    c.edge = job.edge;
    c.side = job.side;
    c.region = job.region;
    c.closed = job.closed;
    c.locations = job.locations;
    c.raw_distance = job.raw_distance;
    c.distance = job.distance;
    if(!job.closed)
    {
      const auto& edge = graph.edges[job.edge];
      c.start = job.start_split ? split_end(edge.source_node, job.region, job.edge, job.locations.front()) : job.start;
      c.end = job.end_split ? split_end(edge.target_node, job.region, job.edge, job.locations.back()) : job.end;
    }
    out.of_edge_side[std::make_pair(job.edge, job.side)] = out.curves.size();
    out.curves.push_back(std::move(c));
  }
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
