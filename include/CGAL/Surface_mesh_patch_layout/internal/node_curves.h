// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Node curves (paper §4.3) and border curves. Around each node, for each feature edge,
// the two offset nodes of the edge's regions are joined by the cut of the mesh with the
// plane through both and the mean of their normals; a face patch whose edge is not offset
// is closed off the same way; the two halves of a split offset node are joined; the arc of
// a rounded corner is a node curve as it is; where fillets end on the border side by side,
// a seam between two of them. Border edges are kept as border curves.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_NODE_CURVES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_NODE_CURVES_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_curves.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Points of the chord that stands in for a node curve the plane cut could not make.
constexpr int node_chord_intervals = 8;

// The border curves: one per border edge of the graph, on its mesh vertices. Where a
// fillet ends on the border at a node of the edge, the piece from the node to the offset
// node of the edge's region bounds the fillet, and the rest the face patch.
template <class Context>
std::vector<typename Context::Layout::Curve> border_curves(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes,
                                                           const std::vector<typename Context::Layout::Offset_node>& offset_nodes)
{
  typedef typename Context::Layout::Curve Curve;
  const std::size_t none = Context::none;
  std::vector<Curve> out;
  const auto& graph = ctx.graph();
  for(std::size_t e = 0; e < graph.edges.size(); ++e)
  {
    const auto& edge = graph.edges[e];
    if(!edge.is_border()) continue;
    Curve c;
    c.type = Layout_curve_type::BORDER;
    c.edge = e;
    c.region = edge.left_region;
    c.closed = edge.is_closed();
    const auto vs = graph.edge_vertices(e, ctx.mesh());
    for(auto v : vs) c.locations.push_back(ctx.location_of_vertex_in_region(v, edge.left_region));
    if(c.closed)
    {
      if(!c.locations.empty()) c.locations.pop_back();
      out.push_back(c);
      continue;
    }
    // at each end: the offset node at a fillet's end there, and the vertex of the
    // region's offset node (the index into vs), where the fillet's piece ends. That vertex
    // is sought on the half of the edge (by length) at that end: where the edge's two nodes
    // lie close together (the ends of a short fillet between them, the rest of the
    // region's boundary being one crease or border edge), the vertex nearest to one end's
    // offset node can lie near the other end, and the fillet's pieces would take the whole
    // edge from the face patch.
    std::vector<double> along(vs.size(), 0.); // length of the edge from vs[0]
    for(std::size_t k = 1; k < vs.size(); ++k) along[k] = along[k - 1] + std::sqrt(squared_distance(ctx.point(vs[k - 1]), ctx.point(vs[k])));
    const double half = 0.5 * along.back();
    std::size_t split[2] = {0, vs.size() - 1}, fillet[2] = {none, none}, at_node[2] = {none, none}, corner[2] = {none, none};
    for(int end = 0; end < 2; ++end)
    {
      const std::size_t n = end == 0 ? edge.source_node : edge.target_node;
      auto it = nodes.at_border_end.find(n);
      auto o = nodes.of_corner.find(Node_region(n, edge.left_region));
      if(it == nodes.at_border_end.end() || o == nodes.of_corner.end()) continue;
      const Vec3 p = ctx.point(offset_nodes[o->second].location);
      std::size_t best = split[end];
      for(std::size_t k = 0; k < vs.size(); ++k)
        if((end == 0 ? along[k] <= half : along[k] >= half) &&
           squared_distance(ctx.point(vs[k]), p) < squared_distance(ctx.point(vs[best]), p))
          best = k;
      split[end] = best;
      fillet[end] = ctx.fillet_beside_border(n, edge.left_region);
      at_node[end] = it->second;
      corner[end] = o->second;
    }
    if(split[0] > split[1]) { split[0] = split[1] = (split[0] + split[1]) / 2; } // the fillets' pieces meet
    auto piece = [&](std::size_t from, std::size_t to, std::size_t region, std::size_t fillet_edge, std::size_t start, std::size_t end) {
      if(from >= to) return;
      Curve p = c;
      p.region = region;
      p.fillet = fillet_edge;
      p.start = start;
      p.end = end;
      p.locations.assign(c.locations.begin() + std::ptrdiff_t(from), c.locations.begin() + std::ptrdiff_t(to) + 1);
      out.push_back(p);
    };
    piece(0, split[0], none, fillet[0], at_node[0], corner[0]);
    piece(split[0], split[1], edge.left_region, none, corner[0], corner[1]);
    piece(split[1], vs.size() - 1, none, fillet[1], corner[1], at_node[1]);
  }
  return out;
}

// The node curves of a layout whose offset nodes are `offset_nodes` (those of `nodes`
// followed by the split ends of `offset`).
template <class Context>
std::vector<typename Context::Layout::Curve> node_curves(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes,
                                                         const Offset_curves<typename Context::Layout>& offset,
                                                         const std::vector<typename Context::Layout::Offset_node>& offset_nodes)
{
  typedef typename Context::Layout::Curve Curve;
  const std::size_t none = Context::none;
  const auto& graph = ctx.graph();
  std::vector<Curve> out;
  // A node curve around node n from offset node `from` to `to`, crossing edge e (none if
  // it crosses none); `region`: the face patch it closes off, if any (see Patch_layout::Curve);
  // `in_plane`: a direction in the plane of the cut (by default the mean of the normals at
  // both ends).
  auto add = [&](std::size_t n, std::size_t e, std::size_t from, std::size_t to, std::size_t region, const Vec3* in_plane = nullptr) {
    if(from == none || to == none || from == to) return;
    const auto& a = offset_nodes[from].location;
    const auto& b = offset_nodes[to].location;
    Curve c;
    c.type = Layout_curve_type::NODE;
    c.edge = e;
    c.node = n;
    c.region = region;
    c.start = from;
    c.end = to;
    c.locations = in_plane != nullptr ? ctx.cutter().cut_either_way(a, b, *in_plane, *in_plane)
                                      : ctx.cutter().cut_either_way(a, b, ctx.face_normal(a.first), ctx.face_normal(b.first));
    if(c.locations.empty()) // the cut did not reach: the chord, projected
      for(int k = 0; k <= node_chord_intervals; ++k)
        c.locations.push_back(k == 0 ? a : (k == node_chord_intervals ? b : ctx.project(ctx.point(a) + (ctx.point(b) - ctx.point(a)) * (double(k) / node_chord_intervals),
                                                                                  c.locations.back().first)));
    out.push_back(c);
  };
  // Where the face patch of r ends at node n beside edge e when e is not offset in r: the
  // offset node of (n, r), or at a split the end of the offset curve of r's other edge.
  auto face_patch_end = [&](std::size_t n, std::size_t r, std::size_t e) {
    if(!nodes.is_split(n, r)) return nodes.at(n, r, e);
    auto it = offset.split_ends_at.find(Node_region(n, r));
    if(it != offset.split_ends_at.end())
      for(std::size_t o : it->second)
        if(offset_nodes[o].edge != e) return o;
    return none;
  };
  for(std::size_t e = 0; e < graph.edges.size(); ++e)
  {
    const auto& edge = graph.edges[e];
    if(edge.is_border() || edge.is_closed()) continue;
    const auto offset_of = [&](std::size_t side) { return offset.of_edge_side.find(std::make_pair(e, side)); };
    const bool fillet = offset_of(0) != offset.of_edge_side.end() || offset_of(1) != offset.of_edge_side.end();
    // the ends of the fillet on each side: those of its offset curve, or where the face
    // patch ends if not offset on this side (its offset nodes coincide, or the edge is
    // shorter than the blend: then a curve closes the face patch off between them)
    std::size_t ends[2][2]; // [side][at the target]
    for(std::size_t side = 0; side < 2; ++side)
    {
      const std::size_t r = side == 0 ? edge.left_region : edge.right_region;
      auto it = offset_of(side);
      if(it != offset.of_edge_side.end())
      {
        ends[side][0] = offset.curves[it->second].start;
        ends[side][1] = offset.curves[it->second].end;
        continue;
      }
      ends[side][0] = face_patch_end(edge.source_node, r, e);
      ends[side][1] = face_patch_end(edge.target_node, r, e);
      if(edge.source_node != edge.target_node) add(edge.source_node, fillet ? e : none, ends[side][0], ends[side][1], r);
    }
    if(!fillet) continue;
    // from the left offset node to the right one, at both ends; not where the fillet ends
    // on the border, whose pieces close it off there
    if(!nodes.at_border_end.count(edge.source_node)) add(edge.source_node, e, ends[1][0], ends[0][0], none);
    if(!nodes.at_border_end.count(edge.target_node)) add(edge.target_node, e, ends[0][1], ends[1][1], none);
  }
  // Where two fillets end on the border side by side, with a region between them (a crease
  // that runs into the meeting of two fillets, as where two filleted edges meet at a corner
  // above a sharp one): the seam between them, from the node on the border to the region's
  // corner where both their offset curves end, as CAD kernels mitre such fillets; no node
  // patch. Where the two offset curves end apart (the region's corner split or rounded),
  // a curve from the node to each end, and the node patch between them.
  for(const auto& at_border : nodes.at_border_end)
  {
    const std::size_t n = at_border.first;
    for(std::size_t r : graph.nodes[n].regions)
    {
      if(ctx.border_edge_at(n, r) != none) continue;
      std::vector<std::pair<std::size_t, std::size_t>> between; // (edge, side)
      for(const auto& b : ctx.bounding_edges(n, r)) if(!ctx.is_tiny(b.first)) between.push_back(b);
      if(between.size() != 2 || between[0].first == between[1].first) continue;
      std::size_t corner[2] = {none, none};
      for(int k = 0; k < 2; ++k)
      {
        auto it = offset.of_edge_side.find(std::make_pair(between[k].first, between[k].second));
        if(it == offset.of_edge_side.end()) continue;
        const auto& oc = offset.curves[it->second];
        corner[k] = graph.edges[between[k].first].source_node == n ? oc.start : oc.end;
      }
      if(corner[0] == none || corner[1] == none) continue;
      // seen from outside, the region lies counterclockwise after an edge it is on the left
      // of as the edge leaves n
      const std::size_t a = between[0].first, b = between[1].first;
      const bool r_after_a = ctx.region_on_left(a, n, r) == 1;
      if(corner[0] == corner[1])
      {
        // the seam lies in the plane of the crease (or border) it continues: through the
        // node and where the outer side of a fillet leaves the border
        Vec3 along_border;
        const std::size_t on_border = offset_nodes[at_border.second].node;
        for(std::size_t q : graph.nodes[on_border].regions)
        {
          auto o = nodes.of_corner.find(Node_region(on_border, q));
          if(q == r || ctx.border_edge_at(on_border, q) == none || o == nodes.of_corner.end()) continue;
          along_border = ctx.point(offset_nodes[at_border.second].location) - ctx.point(offset_nodes[o->second].location);
          if(squared_norm(along_border) > 0) break;
        }
        const std::size_t size_before = out.size();
        add(n, a, at_border.second, corner[0], none, squared_norm(along_border) > 0 ? &along_border : nullptr);
        if(out.size() == size_before) continue;
        Curve& seam = out.back(); // it runs into r: b lies on its left if r is after a
        seam.edge = r_after_a ? b : a;
        seam.fillet = r_after_a ? a : b;
        continue;
      }
      // each with the node patch on its left, as above
      if(r_after_a) { add(n, a, at_border.second, corner[0], none); add(n, b, corner[1], at_border.second, none); }
      else { add(n, a, corner[0], at_border.second, none); add(n, b, at_border.second, corner[1], none); }
    }
  }
  // at a split offset node, its two halves joined
  for(const auto& s : offset.split_ends_at)
    if(s.second.size() == 2) add(s.first.first, none, s.second[0], s.second[1], s.first.second);
  // at a rounded corner, the arc between its ends
  for(const auto& corner : nodes.arcs)
  {
    Curve c;
    c.type = Layout_curve_type::NODE;
    c.node = corner.node;
    c.region = offset_nodes[corner.start].region;
    c.start = corner.start;
    c.end = corner.end;
    c.locations = corner.locations;
    out.push_back(c);
  }
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
