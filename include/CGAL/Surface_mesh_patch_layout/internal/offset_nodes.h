// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Offset nodes (paper §4.1): for each node of the feature graph and each region around
// it, the point where the region's face patch begins. This file holds what the phases of
// §4.1 pass on to one another (Offset_nodes), the first guess of each offset node (the
// nearest vertex of the flat part), and the merge of those that coincide. The other
// phases: rounded_corners.h (reflex corners), offset_node_splits.h (splits),
// corner_refinement.h (convex corners), fillet_ends.h (fillets of unequal radii).

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_OFFSET_NODES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_OFFSET_NODES_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

typedef std::pair<std::size_t, std::size_t> Node_region;                   // (node, region)
typedef std::tuple<std::size_t, std::size_t, std::size_t> Node_region_edge; // (node, region, edge)

// The offset nodes of a layout under construction and how the curves end at them.
template <class Layout>
struct Offset_nodes
{
  typedef typename Layout::Offset_node Offset_node;
  typedef typename Layout::Face_location Face_location;
  static constexpr std::size_t none = Layout::none;
  // A rounded corner: the arc between the two offset nodes where its edges' offset curves end.
  struct Corner_arc_curve
  {
    std::size_t node = none, start = none, end = none;
    std::vector<Face_location> locations;
  };

  std::vector<Offset_node> nodes;               // the layout's offset nodes
  std::map<Node_region, std::size_t> of_corner; // the one offset node of (node, region), if it has one
  std::map<Node_region_edge, std::size_t> of_arc_end; // at a rounded corner: where the curve of the edge ends
  std::set<Node_region> rounded;                // (node, region) with an arc instead of an offset node
  std::vector<Corner_arc_curve> arcs;           // the arcs
  std::set<Node_region> split;                  // (node, region) whose offset node is split (§4.3, figure 7)
  // (node, region, edge): where the offset curve of the edge ends at a split corner when
  // not at the first valid value of its distance function (see fillet_ends.h)
  std::map<Node_region_edge, Face_location> section_end;
  // at a node where fillets end on the border (and at the nodes a tiny edge away from it
  // inside, see Layout_context::border_end_nodes()): the offset node at the border node's
  // vertex, where the border pieces of the fillets' outer sides meet and the seams
  // between the fillets begin (see node_curves.h)
  std::map<std::size_t, std::size_t> at_border_end;

  bool is_split(std::size_t n, std::size_t r) const { return split.count(Node_region(n, r)) > 0; }

  // the offset node where the offset curve of edge e in region r ends at node n
  std::size_t at(std::size_t n, std::size_t r, std::size_t e) const
  {
    auto c = of_arc_end.find(Node_region_edge(n, r, e));
    if(c != of_arc_end.end()) return c->second;
    auto it = of_corner.find(Node_region(n, r));
    return it == of_corner.end() ? none : it->second;
  }
  // where the offset curve of edge e in region r ends at node n, when placed at a section
  // (see fillet_ends.h); null if not
  const Face_location* section_end_of(std::size_t n, std::size_t r, std::size_t e) const
  {
    auto it = section_end.find(Node_region_edge(n, r, e));
    return it == section_end.end() ? nullptr : &it->second;
  }

  // Offset nodes that no (node, region) and no corner uses any more are dropped.
  void drop_unused()
  {
    std::vector<char> used(nodes.size(), 0);
    for(const auto& entry : of_corner) used[entry.second] = 1;
    for(const auto& entry : of_arc_end) used[entry.second] = 1;
    for(const auto& entry : at_border_end) used[entry.second] = 1;
    std::vector<std::size_t> new_index(used.size(), none);
    std::vector<Offset_node> kept;
    for(std::size_t i = 0; i < used.size(); ++i)
      if(used[i]) { new_index[i] = kept.size(); kept.push_back(nodes[i]); }
    nodes.swap(kept);
    for(auto& entry : of_corner) entry.second = new_index[entry.second];
    for(auto& entry : of_arc_end) entry.second = new_index[entry.second];
    for(auto& entry : at_border_end) entry.second = new_index[entry.second];
    for(auto& c : arcs) { c.start = new_index[c.start]; c.end = new_index[c.end]; }
  }
};

// The curvature below which region r counts as flat around node `n`: half of the smallest
// blend curvature around there, that of the node blend itself (at the node) or of the
// edges of the node that bound r.
template <class Context>
double flat_threshold(const Context& ctx, std::size_t n, std::size_t r)
{
  const auto& graph = ctx.graph();
  double k = ctx.vertex_k(graph.nodes[n].vertex);
  for(std::size_t e : graph.nodes[n].edges)
  {
    const auto& edge = graph.edges[e];
    if(!edge.is_border() && (edge.left_region == r || edge.right_region == r)) k = (std::min)(k, ctx.kappa(e));
  }
  return std::isfinite(k) ? 0.5 * k : 0.;
}

// Whether vertex v is in the flat part of region r (threshold `flat`): on an initial face
// of r, or below the threshold together with a neighbour. On a noisy mesh the curvature
// of a single vertex in a blend dips below half the blend's, and the offset node would be
// taken there, edges away from the face's corner; the flat part's vertices have flat ones
// beside them.
template <class Context>
bool is_flat_vertex(const Context& ctx, typename Context::vertex_descriptor v, std::size_t r, double flat)
{
  const auto& tm = ctx.mesh();
  bool in_region = false, initial = false;
  for(auto f : faces_around_target(halfedge(v, tm), tm))
  {
    if(f == Context::Graph_traits::null_face() || ctx.region_of(f) != r) continue;
    in_region = true;
    initial = initial || ctx.is_initial(f);
  }
  if(!in_region) return false;
  if(initial) return true;
  if(!(ctx.vertex_k(v) < flat)) return false;
  for(auto h : halfedges_around_target(halfedge(v, tm), tm))
    if(ctx.vertex_k(source(h, tm)) < flat) return true;
  return false;
}

// Dijkstra on the mesh graph from v to the nearest vertex of the flat part of region r,
// within a thousand edge lengths; the null vertex if there is none.
template <class Context>
typename Context::vertex_descriptor nearest_flat_vertex(const Context& ctx, typename Context::vertex_descriptor v, std::size_t r,
                                                        double flat)
{
  typedef typename Context::vertex_descriptor vertex_descriptor;
  const auto& tm = ctx.mesh();
  // by vertex index: the distance so far and the vertex (a hash map: the search covers a
  // fillet radius around the node, thousands of vertices on a fine mesh)
  std::unordered_map<std::size_t, std::pair<double, vertex_descriptor>> reached;
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  reached[ctx.vertex_index(v)] = {0., v};
  queue.emplace(0., ctx.vertex_index(v));
  const double limit = 1e3 * ctx.mean_edge();
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    const auto& at = reached[top.second];
    if(top.first > at.first) continue;
    const vertex_descriptor u = at.second;
    if(is_flat_vertex(ctx, u, r, flat)) return u;
    if(top.first > limit) break;
    for(auto h : halfedges_around_target(halfedge(u, tm), tm))
    {
      const vertex_descriptor w = source(h, tm);
      const double d = top.first + distance(ctx.point(u), ctx.point(w));
      auto it = reached.emplace(ctx.vertex_index(w), std::make_pair(std::numeric_limits<double>::infinity(), w)).first;
      if(d < it->second.first)
      {
        it->second.first = d;
        queue.emplace(d, it->first);
      }
    }
  }
  return Context::Graph_traits::null_vertex();
}

// Where a fillet ends on the border at node n, its side in region r ends where the
// border enters the flat part of r: the first flat vertex along the border edge of r from
// n (the null vertex if that edge has none).
template <class Context>
typename Context::vertex_descriptor first_flat_vertex_along_border(const Context& ctx, std::size_t n, std::size_t r)
{
  const std::size_t b = ctx.border_edge_at(n, r);
  if(b == Context::none) return Context::Graph_traits::null_vertex();
  auto vs = ctx.graph().edge_vertices(b, ctx.mesh());
  if(ctx.graph().edges[b].source_node != n) std::reverse(vs.begin(), vs.end());
  const double flat = flat_threshold(ctx, n, r);
  for(auto v : vs)
    if(is_flat_vertex(ctx, v, r, flat)) return v;
  return Context::Graph_traits::null_vertex();
}

// The first guess of every offset node: for each node and each region around it, the
// vertex of the region's flat part nearest to the node (none where there is none); where
// fillets end on the border, in each region along the border the first flat vertex along
// it, and an offset node at the node itself.
template <class Context>
Offset_nodes<typename Context::Layout> first_offset_nodes(const Context& ctx)
{
  Offset_nodes<typename Context::Layout> out;
  const auto& graph = ctx.graph();
  for(std::size_t n = 0; n < graph.nodes.size(); ++n)
  {
    const bool fillet_end = !ctx.fillets_ending_on_border(n).empty();
    bool on_border = fillet_end;
    for(std::size_t r : graph.nodes[n].regions)
    {
      const bool along_border = fillet_end && ctx.border_edge_at(n, r) != Context::none;
      auto w = along_border ? first_flat_vertex_along_border(ctx, n, r) : Context::Graph_traits::null_vertex();
      if(w == Context::Graph_traits::null_vertex())
      {
        on_border = on_border && !along_border; // a region between two of the fillets has no border there
        w = nearest_flat_vertex(ctx, graph.nodes[n].vertex, r, flat_threshold(ctx, n, r));
      }
      if(w == Context::Graph_traits::null_vertex()) continue;
      typename Context::Layout::Offset_node o;
      o.node = n;
      o.region = r;
      o.location = ctx.location_of_vertex_in_region(w, r);
      out.of_corner[Node_region(n, r)] = out.nodes.size();
      out.nodes.push_back(o);
    }
    if(on_border) // the outer sides of the fillets reach the border
    {
      typename Context::Layout::Offset_node o;
      o.node = n;
      o.location = ctx.location_of_vertex_in_region(graph.nodes[n].vertex, graph.nodes[n].regions.front());
      for(std::size_t m : ctx.border_end_nodes(n)) out.at_border_end[m] = out.nodes.size();
      out.nodes.push_back(o);
    }
  }
  return out;
}

// Offset nodes of one region closer than this many mean edge lengths (of two nodes joined
// by an edge) are one: the face corners are placed to half an edge.
constexpr double coinciding_offset_nodes = 1.0;

// Offset nodes of one region that lie at the same point at the resolution of the mesh are
// one (paper §4.1, the nearby nodes of figure 9): those at the same point, and those of
// two nodes joined by an edge within `coinciding_offset_nodes` edge lengths of each other
// or by a tiny edge. Done once every offset node sits where its own tangency lines put it:
// the first guesses of the two nodes of an edge shorter than the blends meet halfway,
// though the face's corners there are the edge's length apart.
template <class Context>
Offset_nodes<typename Context::Layout> merge_coinciding_offset_nodes(const Context& ctx, Offset_nodes<typename Context::Layout> in)
{
  const auto& graph = ctx.graph();
  std::map<std::pair<std::size_t, std::array<double, 3>>, std::size_t> at_point; // (region, position): offset node
  for(auto& entry : in.of_corner) // by node: the nodes before n are done
  {
    const std::size_t n = entry.first.first, r = entry.first.second;
    if(in.is_split(n, r)) continue;
    const Vec3 p = ctx.point(in.nodes[entry.second].location);
    const auto same = at_point.find(std::make_pair(r, std::array<double, 3>{p.x, p.y, p.z}));
    if(same != at_point.end()) { entry.second = same->second; continue; }
    bool merged = false;
    for(std::size_t e : graph.nodes[n].edges)
    {
      const auto& edge = graph.edges[e];
      if(edge.is_closed()) continue;
      const std::size_t m = edge.source_node == n ? edge.target_node : edge.source_node;
      const auto other = in.of_corner.find(Node_region(m, r));
      if(m >= n || other == in.of_corner.end() || in.is_split(m, r)) continue;
      merged = ctx.is_tiny(e) || distance(p, ctx.point(in.nodes[other->second].location)) < coinciding_offset_nodes * ctx.mean_edge();
      if(merged) { entry.second = other->second; break; }
    }
    if(!merged) at_point.emplace(std::make_pair(r, std::array<double, 3>{p.x, p.y, p.z}), entry.second);
  }
  in.drop_unused();
  return in;
}

// The angle of region r at node n between its edges e1 and e2, measured inside the region
// (0 to 2 pi): about 90 degrees at the corner of a box face, 180 where the edges run
// straight on, 270 at the inner corner of an L- or U-shaped face. Past a tiny edge an edge
// leaves another node: e1 leaves n1, e2 leaves n2. The offset node of (n, r) gives the
// plane the angle is measured in.
template <class Context>
double interior_angle(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes, std::size_t n, std::size_t r,
                      std::size_t e1, std::size_t n1, std::size_t e2, std::size_t n2)
{
  const Vec3 t1 = ctx.tangent_at_node(e1, n1), t2 = ctx.tangent_at_node(e2, n2);
  const double unsigned_angle = std::acos((std::max)(-1., (std::min)(1., dot(t1, t2))));
  auto it = nodes.of_corner.find(Node_region(n, r));
  if(it == nodes.of_corner.end()) return unsigned_angle;
  const auto& o = nodes.nodes[it->second].location;
  const Vec3 normal = ctx.face_normal(o.first);
  auto ccw = [&](const Vec3& a, const Vec3& b) { // from a to b around the normal, in [0, 2 pi)
    const Vec3 pa = normalized(tangential(a, normal)), pb = normalized(tangential(b, normal));
    const double x = std::atan2(dot(cross(pa, pb), normal), dot(pa, pb));
    return x < 0 ? x + 2 * M_PI : x;
  };
  const double sector = ccw(t1, t2);
  // Which of the two sectors is r's: the edges know their sides. Going around the node
  // counterclockwise (seen from outside) r lies after e1 and before e2, or after e2 and
  // before e1. (The offset node's side of the node is no guide: on a noisy mesh it can be
  // a flat vertex inside the node blend, off to the other side.)
  const int left1 = ctx.region_on_left(e1, n1, r), left2 = ctx.region_on_left(e2, n2, r);
  if(left1 == 1 && left2 == 0) return sector;
  if(left1 == 0 && left2 == 1) return 2 * M_PI - sector;
  // a loop edge, or the region on both sides: the side the offset node lies on
  const Vec3 inside = tangential(ctx.point(o) - ctx.point(ctx.graph().nodes[n].vertex), normal); // towards the region
  if(squared_norm(inside) == 0) return unsigned_angle;
  return ccw(t1, inside) < sector ? sector : 2 * M_PI - sector;
}
template <class Context>
double interior_angle(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes, std::size_t n, std::size_t r,
                      std::size_t e1, std::size_t e2)
{
  return interior_angle(ctx, nodes, n, r, e1, n, e2, n);
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
