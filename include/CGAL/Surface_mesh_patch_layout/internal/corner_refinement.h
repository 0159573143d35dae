// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Offset nodes at the convex corners of the face patches (paper §4.1, made precise).
// Where two tangency lines of a face meet at a convex corner, the blurred curvature
// rounds the corner off and the nearest flat vertex lies inside the face, off the corner.
// The offset node moves to the corner itself: the meeting point of the tangency lines of
// the two edges of the region at the node, when they meet at a clear angle and near the
// first guess. Such a corner is not split, whatever its angle: the split (paper figure 7)
// is for edges running on nearly straight, where the corner is lost in the blur. At an
// obtuse corner of a face beside a short edge the rays of that edge would all enter the
// flat part beside its neighbours' offset curves, and the edge would get no fillet.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CORNER_REFINEMENT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CORNER_REFINEMENT_H

#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/tangency_lines.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Degrees: tangency lines closer to parallel meet at no clear corner.
constexpr double min_corner_angle = 15;
// Mean edge lengths: a corner farther from the first guess is not this node's.
constexpr double max_corner_move = 5;
// Only corners whose interior angle is below this fraction of pi are convex.
constexpr double max_convex_corner = 0.9;

// What the refinement of the corners tells the later phases.
struct Corner_lines
{
  std::set<std::size_t> tapered_corners; // nodes where a tapered fillet makes a face's corner
  std::map<Node_region_edge, Vec3> direction; // (node, region, edge): its tangency line at the corner
};

template <class Layout>
struct Refined_offset_nodes
{
  Offset_nodes<Layout> nodes;
  Corner_lines lines;
};

// The offset nodes with those at convex corners moved to where the tangency lines meet
// (see above); those corners are no longer split.
template <class Context>
Refined_offset_nodes<typename Context::Layout> refine_corners(const Context& ctx, Offset_nodes<typename Context::Layout> in)
{
  Refined_offset_nodes<typename Context::Layout> out;
  const auto& graph = ctx.graph();
  for(auto& entry : in.of_corner)
  {
    const std::size_t n = entry.first.first, r = entry.first.second;
    const auto bounding = ctx.bounding_edges(n, r); // (edge, side)
    if(bounding.size() != 2 || bounding[0].first == bounding[1].first) continue;
    // the two edges whose tangency lines make the corner, each with the node it is fitted
    // near: past a tiny edge, the next edge of r at the tiny edge's other node
    std::array<std::tuple<std::size_t, std::size_t, std::size_t>, 2> sides; // (edge, side, node)
    bool found = true;
    for(int k = 0; k < 2; ++k)
    {
      const std::size_t e = bounding[k].first;
      sides[k] = std::make_tuple(e, bounding[k].second, n);
      if(!ctx.is_tiny(e)) continue;
      const std::size_t m = graph.edges[e].source_node == n ? graph.edges[e].target_node : graph.edges[e].source_node;
      std::vector<std::pair<std::size_t, std::size_t>> next;
      for(const auto& b : ctx.bounding_edges(m, r)) if(b.first != e && !ctx.is_tiny(b.first)) next.push_back(b);
      found = found && next.size() == 1;
      if(next.size() == 1) sides[k] = std::make_tuple(next[0].first, next[0].second, m);
    }
    if(!found) continue;
    const std::size_t e1 = std::get<0>(sides[0]), e2 = std::get<0>(sides[1]);
    const std::size_t n1 = std::get<2>(sides[0]), n2 = std::get<2>(sides[1]);
    if(e1 == e2) continue;
    // only at a convex corner: at a reflex one the flat part ends in an arc around the node
    // blend, which the nearest flat vertex already lies on
    if(interior_angle(ctx, in, n, r, e1, n1, e2, n2) > M_PI * max_convex_corner) continue;
    const Vec3 guess = ctx.point(in.nodes[entry.second].location);
    Tangency_line l1, l2;
    if(!tangency_line_near(ctx, e1, std::get<1>(sides[0]), n1, l1, 1.5, 10, &guess) ||
       !tangency_line_near(ctx, e2, std::get<1>(sides[1]), n2, l2, 1.5, 10, &guess)) continue;
    const Vec3 o1 = l1.origin, d1 = l1.direction, o2 = l2.origin, d2 = l2.direction;
    const double c = dot(d1, d2);
    if(std::abs(c) > std::cos(min_corner_angle * M_PI / 180)) continue; // nearly parallel: no clear corner
    // the closest points of the two lines
    const Vec3 w = o1 - o2;
    const double b = c, dd = dot(d1, w), e = dot(d2, w);
    const double den = 1 - b * b;
    const double t1 = (b * e - dd) / den, t2 = (e - b * dd) / den;
    const Vec3 corner = (o1 + d1 * t1 + o2 + d2 * t2) * 0.5;
    auto& node = in.nodes[entry.second];
    if(distance(corner, ctx.point(node.location)) > max_corner_move * ctx.mean_edge()) continue;
    const auto l = ctx.project(corner, node.location.first);
    if(ctx.region_of(l.first) != r) continue;
    node.location = l;
    in.split.erase(entry.first);
    if(l1.tapered || l2.tapered) out.lines.tapered_corners.insert(n);
    if(n1 == n) out.lines.direction[Node_region_edge(n, r, e1)] = d1;
    if(n2 == n) out.lines.direction[Node_region_edge(n, r, e2)] = d2;
  }
  out.nodes = std::move(in);
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
