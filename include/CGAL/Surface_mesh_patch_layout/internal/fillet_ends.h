// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fillet ends at a corner of fillets of unequal radii (paper §4.3, made precise). A node
// curve is a cross-section of its fillet, through the two offset nodes. When the fillets
// of a corner have different radii (or one tapers), the corners of the two faces of a
// fillet lie at different places along it. The blend is then bounded by the cross-section
// through the one further from the node (as CAD kernels build it), and in the other face
// the fillet runs on along its tangency line up to that cross-section. That face's corner
// is split (as at a corner above the split angle): the fillet's half lies where its
// tangency line meets the cross-section, the other half at the face's corner, or where its
// own other fillet ends; the node patch gets a side between them.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FILLET_ENDS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FILLET_ENDS_H

#include <CGAL/Surface_mesh_patch_layout/internal/corner_refinement.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Mean edge lengths: a smaller shift between the corners of a fillet's two faces is noise.
constexpr double section_shift = 0.25;
// Radians: the faces of a corner whose fillets end at sections meet it at a clear angle.
constexpr double max_section_corner_angle = 2 * M_PI / 3;
// Relative: two radii estimated from the mean curvature of their edges differ by more than
// this only if the fillets do (the estimates are within 6 %).
constexpr double different_radii = 0.15;

// Whether edge e bends outwards at node n (each face's offset node below the other face's
// plane), +1, or inwards, -1; 0 if it cannot tell.
template <class Context>
int bend_at(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes, std::size_t e, std::size_t n)
{
  const auto& edge = ctx.graph().edges[e];
  auto a = nodes.of_corner.find(Node_region(n, edge.left_region)), b = nodes.of_corner.find(Node_region(n, edge.right_region));
  if(a == nodes.of_corner.end() || b == nodes.of_corner.end()) return 0;
  const auto& la = nodes.nodes[a->second].location;
  const auto& lb = nodes.nodes[b->second].location;
  const double sa = dot(ctx.point(lb) - ctx.point(la), ctx.face_normal(la.first));
  const double sb = dot(ctx.point(la) - ctx.point(lb), ctx.face_normal(lb.first));
  return sa < 0 && sb < 0 ? 1 : sa > 0 && sb > 0 ? -1 : 0;
}

// A corner of three faces with fillets all convex (or all concave), each face meeting
// node n at a clear angle (not a split): there the corners of fillets of one radius lie at
// the same place along them, and a shift is a change of radius. Where a convex fillet
// meets concave ones they do not, and the blend is bounded otherwise.
template <class Context>
bool is_box_corner(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes, std::size_t n)
{
  const auto& node = ctx.graph().nodes[n];
  if(node.regions.size() != 3 || node.edges.size() != 3) return false;
  for(std::size_t r : node.regions)
  {
    const auto b = ctx.bounding_edges(n, r);
    if(b.size() != 2 || ctx.is_tiny(b[0].first) || ctx.is_tiny(b[1].first) ||
       interior_angle(ctx, nodes, n, r, b[0].first, b[1].first) > max_section_corner_angle) return false;
  }
  const int first = bend_at(ctx, nodes, node.edges[0], n);
  for(std::size_t e : node.edges) if(first == 0 || bend_at(ctx, nodes, e, n) != first) return false;
  return true;
}

// The offset nodes with the fillet ends placed at sections where the radii differ (see
// above): `section_end` gains those ends and `split` the corners that get them. Only on a
// clean mesh: on a noisy one the corners scatter by a third of an edge, and a shift is not
// told from noise.
template <class Context>
Offset_nodes<typename Context::Layout> place_fillet_ends(const Context& ctx, Offset_nodes<typename Context::Layout> in,
                                                         const Corner_lines& lines)
{
  const std::size_t none = Context::none;
  in.section_end.clear();
  if(!(ctx.flat_normal_angle() > 0)) return in;
  const auto& graph = ctx.graph();
  const double mean_edge = ctx.mean_edge();
  std::map<std::size_t, std::size_t> uses; // how many (node, region) share an offset node
  for(const auto& entry : in.of_corner) ++uses[entry.second];
  auto plain = [&](std::size_t n, std::size_t r) { // the offset node of n in r, if only its own, one point
    auto it = in.of_corner.find(Node_region(n, r));
    if(it == in.of_corner.end() || uses[it->second] != 1 || in.is_split(n, r) || in.rounded.count(Node_region(n, r))) return none;
    return it->second;
  };
  for(std::size_t e = 0; e < graph.edges.size(); ++e)
  {
    const auto& edge = graph.edges[e];
    if(edge.is_border() || edge.is_closed() || ctx.is_tiny(e)) continue;
    for(std::size_t n : {edge.source_node, edge.target_node})
    {
      if(!is_box_corner(ctx, in, n)) continue;
      const std::size_t regions[2] = {edge.left_region, edge.right_region};
      const std::size_t o[2] = {plain(n, regions[0]), plain(n, regions[1])};
      if(o[0] == none || o[1] == none || o[0] == o[1]) continue;
      const Vec3 p[2] = {ctx.point(in.nodes[o[0]].location), ctx.point(in.nodes[o[1]].location)};
      // along the fillet: the feature curve itself bends into the node
      const Vec3 along = ctx.tangent_at_node(e, n);
      const double t[2] = {dot(p[0], along), dot(p[1], along)};
      if(std::abs(t[0] - t[1]) < section_shift * mean_edge) continue;
      const std::size_t near = t[0] < t[1] ? 0 : 1, r = regions[near];
      if(ctx.bounding_edges(n, r).size() != 2) continue;
      // The shift must come from the radii: in each face the corner lies a radius of the
      // face's other fillet along e, so the near face's other fillet is the narrower,
      // clearly (by more than the estimates scatter). Else it is the corners' error. Where
      // a fillet tapers its radius near the corner is not that of the whole edge: the shift
      // must not be larger than the difference of the radii there, at the corners, by more
      // than half an edge (a tapered fillet's small-end corner can be off by an edge).
      const std::size_t other_near = ctx.other_edge(n, r, e), other_far = ctx.other_edge(n, regions[1 - near], e);
      if(other_near == none || other_far == none) continue;
      if(!lines.tapered_corners.count(n))
      {
        const double r_near = 1 / ctx.kappa(other_near), r_far = 1 / ctx.kappa(other_far);
        if(!(r_far - r_near > different_radii * r_far)) continue;
      }
      else
      {
        const double r_near = ctx.radius_near(other_near, p[near]), r_far = ctx.radius_near(other_far, p[1 - near]);
        if(!(std::abs(t[0] - t[1]) <= (std::max)(0., r_far - r_near) + 0.5 * mean_edge)) continue;
      }
      auto line = lines.direction.find(Node_region_edge(n, r, e));
      if(line == lines.direction.end()) continue;
      // along the tangency line from the near corner to the far corner's cross-section
      Vec3 d = line->second;
      if(dot(d, along) < 0) d = -d;
      if(!(dot(d, along) > 0.5)) continue;
      const Vec3 end = p[near] + d * (dot(p[1 - near] - p[near], along) / dot(d, along));
      const auto l = ctx.project(end, in.nodes[o[near]].location.first);
      if(ctx.region_of(l.first) != r || distance(ctx.point(l), end) > 0.5 * mean_edge) continue;
      in.section_end[Node_region_edge(n, r, e)] = l;
    }
  }
  // each face corner with a fillet end moved is split: its other fillet ends at the corner
  // itself, unless moved too
  std::vector<Node_region_edge> moved;
  for(const auto& entry : in.section_end) moved.push_back(entry.first);
  for(const auto& key : moved)
  {
    const std::size_t n = std::get<0>(key), r = std::get<1>(key);
    in.split.insert(Node_region(n, r));
    for(const auto& b : ctx.bounding_edges(n, r))
      in.section_end.emplace(Node_region_edge(n, r, b.first), in.nodes[in.of_corner.at(Node_region(n, r))].location);
  }
  return in;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
