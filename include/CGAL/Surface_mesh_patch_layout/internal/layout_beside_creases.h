// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The patch layout of a feature graph with creases: built on the mesh cut open along the
// creases (crease_cut.h), where each crease is a border, then told in terms of the input
// mesh and its graph. A crease gets no fillet and no offset curve: each of its two sides
// is a curve of type CREASE on the crease's own mesh edges, which bounds the cells of its
// side. A fillet that ends at a crease ends at the border of the cut mesh, as a fillet
// ends at the border of an open mesh.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_BESIDE_CREASES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_BESIDE_CREASES_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/build_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/crease_cut.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The graph of the input mesh and the one of the cut mesh, with the same regions, and
// how the edges and nodes of the second are those of the first.
template <class TriangleMesh>
struct Graph_beside_creases
{
  typedef Crease_cut<TriangleMesh> Cut;
  typedef typename Cut::Mesh Cut_mesh;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor input_halfedge;
  static constexpr std::size_t none = no_region;

  Cut cut;
  Feature_graph<Cut_mesh> graph;            // on cut.mesh: every crease is a border edge
  std::vector<std::size_t> input_node_of;   // by node of `graph`: the node of the input graph
  std::vector<std::size_t> input_node_at;   // by vertex of `cut.mesh`: the node of the input graph there, or none
  // by edge of `graph`, for an edge between two regions: the input edge and whether it runs
  // the other way
  std::vector<std::pair<std::size_t, bool>> input_edge_of;
  // by input halfedge index: the input edge its halfedge (or the opposite) belongs to
  std::unordered_map<std::size_t, std::size_t> input_edge_of_halfedge;
};

// The crease edges of `graph`, by halfedge index. (Creases inside one region, which
// `Feature_graph::creases` lists too, are not cut: no layout curve runs there.)
template <class TriangleMesh, class HalfedgeIndexMap>
std::vector<char> creases_of_graph(const TriangleMesh& tm, HalfedgeIndexMap him, const Feature_graph<TriangleMesh>& graph)
{
  std::vector<char> crease(num_halfedges(tm), 0);
  for(const auto& e : graph.edges)
    if(e.crease)
      for(auto h : e.halfedges) crease[get(him, h)] = crease[get(him, opposite(h, tm))] = 1;
  return crease;
}

// Cuts `tm` along the creases of `graph` and builds the graph of the cut mesh from the
// same regions.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap, class HalfedgeIndexMap>
Graph_beside_creases<TriangleMesh> graph_beside_creases(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                                                        FaceIndexMap fim, HalfedgeIndexMap him,
                                                        const Feature_graph<TriangleMesh>& graph)
{
  typedef Graph_beside_creases<TriangleMesh> Out;
  typedef typename Out::input_halfedge input_halfedge;
  const std::size_t none = Out::none;
  if(graph.face_regions.size() != num_faces(tm))
    throw Invalid_input("compute_patch_layout: a graph with creases must have its face_regions");
  Out out;
  const std::vector<char> crease = creases_of_graph(tm, him, graph);
  for(std::size_t e = 0; e < graph.edges.size(); ++e)
    for(input_halfedge h : graph.edges[e].halfedges)
    {
      out.input_edge_of_halfedge[get(him, h)] = e;
      out.input_edge_of_halfedge[get(him, opposite(h, tm))] = e;
    }
  out.cut = cut_along_creases(tm, vpm, fim, [&](input_halfedge h) { return crease[get(him, h)] != 0; });
  const auto& cut_mesh = out.cut.mesh;
  out.graph = build_feature_graph(cut_mesh, get(boost::face_index, cut_mesh), graph.face_regions, graph.regions.size());
  out.graph.flatness_threshold = graph.flatness_threshold;
  out.graph.stability_threshold = graph.stability_threshold;
  out.graph.curved_walls = graph.curved_walls;
  for(std::size_t r = 0; r < graph.regions.size(); ++r)
    for(auto f : graph.regions[r].initial_faces)
      out.graph.regions[r].initial_faces.push_back(typename Out::Cut_mesh::Face_index(typename Out::Cut_mesh::size_type(get(fim, f))));

  std::vector<std::size_t> node_at(num_vertices(tm), none);
  for(std::size_t n = 0; n < graph.nodes.size(); ++n) node_at[get(vim, graph.nodes[n].vertex)] = n;
  out.input_node_at.reserve(out.cut.input_vertex_of.size());
  for(const auto v : out.cut.input_vertex_of) out.input_node_at.push_back(node_at[get(vim, v)]);
  for(const auto& node : out.graph.nodes) out.input_node_of.push_back(out.input_node_at[std::size_t(node.vertex)]);
  for(const auto& edge : out.graph.edges)
  {
    std::pair<std::size_t, bool> input(none, false);
    if(!edge.is_border())
    {
      const input_halfedge h = out.cut.input_halfedge_of(edge.halfedges.front(), tm);
      auto it = out.input_edge_of_halfedge.find(get(him, h));
      if(it != out.input_edge_of_halfedge.end())
        input = std::make_pair(it->second, std::find(graph.edges[it->second].halfedges.begin(), graph.edges[it->second].halfedges.end(), h) ==
                                                graph.edges[it->second].halfedges.end());
    }
    out.input_edge_of.push_back(input);
  }
  return out;
}

// The feature curves of the cut graph: those of the input graph where an edge is the same
// (the blends), the edge-based curves elsewhere (the border edges, creases among them).
template <class TriangleMesh, class FT, class FaceIndexMap>
std::vector<Feature_curve<typename Crease_cut<TriangleMesh>::Mesh, FT>>
feature_curves_beside_creases(const Graph_beside_creases<TriangleMesh>& beside, const Feature_graph<TriangleMesh>& graph,
                              const std::vector<Feature_curve<TriangleMesh, FT>>& input_curves, FaceIndexMap fim)
{
  typedef typename Crease_cut<TriangleMesh>::Mesh Cut_mesh;
  std::vector<Feature_curve<Cut_mesh, FT>> curves;
  const Cut_mesh& mesh = beside.cut.mesh;
  for(std::size_t e = 0; e < beside.graph.edges.size(); ++e)
  {
    const auto input = beside.input_edge_of[e];
    const bool same = input.first != Graph_beside_creases<TriangleMesh>::none &&
                      graph.edges[input.first].halfedges.size() == beside.graph.edges[e].halfedges.size() &&
                      graph.edges[input.first].is_closed() == beside.graph.edges[e].is_closed();
    if(!same) { curves.push_back(edge_based_feature_curve(mesh, beside.graph, e)); continue; }
    Feature_curve<Cut_mesh, FT> c;
    const auto& from = input_curves[input.first];
    c.edge = e;
    c.closed = from.closed;
    c.energy = from.energy;
    for(const auto& l : from.locations)
      c.locations.emplace_back(typename Cut_mesh::Face_index(typename Cut_mesh::size_type(get(fim, l.first))), l.second);
    if(input.second) std::reverse(c.locations.begin(), c.locations.end());
    curves.push_back(std::move(c));
  }
  return curves;
}

// The layout `cut_layout` of the cut mesh, told on the input mesh `tm` and its graph: the
// same offset nodes and cells; the border curves of the cut mesh split where they pass
// from one input edge to the next, each piece a BORDER or a CREASE curve of that edge.
template <class TriangleMesh, class FT, class HalfedgeIndexMap>
Patch_layout<TriangleMesh, FT> layout_on_input(const TriangleMesh& tm, HalfedgeIndexMap him, const Feature_graph<TriangleMesh>& graph,
                                               const Graph_beside_creases<TriangleMesh>& beside,
                                               const Patch_layout<typename Crease_cut<TriangleMesh>::Mesh, FT>& cut_layout)
{
  typedef Patch_layout<TriangleMesh, FT> Layout;
  typedef typename Crease_cut<TriangleMesh>::Mesh Cut_mesh;
  typedef Patch_layout<Cut_mesh, FT> Cut_layout;
  const std::size_t none = Layout::none;
  const Cut_mesh& mesh = beside.cut.mesh;
  auto location = [&](const auto& l) { return input_location(beside.cut, l); };
  auto node = [&](std::size_t n) { return n == none ? none : beside.input_node_of[n]; };
  auto edge = [&](std::size_t e) { return e == none ? none : beside.input_edge_of[e].first; };
  // the input edge of a halfedge of the cut mesh
  auto input_edge_of = [&](typename Cut_mesh::Halfedge_index h) {
    auto it = beside.input_edge_of_halfedge.find(get(him, beside.cut.input_halfedge_of(h, tm)));
    return it == beside.input_edge_of_halfedge.end() ? none : it->second;
  };


  Layout out;
  for(const auto& o : cut_layout.offset_nodes)
  {
    typename Layout::Offset_node io;
    io.node = node(o.node);
    io.region = o.region;
    io.edge = edge(o.edge);
    io.location = location(o.location);
    out.offset_nodes.push_back(io);
  }
  // the offset node at an input node where pieces of crease or border meet and the cut
  // layout has none (a corner where only creases meet): made when first needed
  std::unordered_map<std::size_t, std::size_t> offset_node_of_corner;
  auto offset_node_at = [&](const typename Cut_layout::Face_location& l) {
    const std::size_t n = beside.input_node_at[std::size_t(vertex_of_location(l, mesh))];
    if(n == none) return none;
    auto it = offset_node_of_corner.find(n);
    if(it != offset_node_of_corner.end()) return it->second;
    typename Layout::Offset_node o;
    o.node = n;
    o.location = location(l);
    offset_node_of_corner.emplace(n, out.offset_nodes.size());
    out.offset_nodes.push_back(o);
    return out.offset_nodes.size() - 1;
  };
  std::vector<std::vector<std::size_t>> curves_of(cut_layout.curves.size()); // the input curves of each curve
  for(std::size_t i = 0; i < cut_layout.curves.size(); ++i)
  {
    const auto& c = cut_layout.curves[i];
    typename Layout::Curve ic;
    ic.type = c.type;
    ic.side = c.side;
    ic.region = c.region;
    ic.node = node(c.node);
    ic.fillet = edge(c.fillet);
    ic.start = c.start;
    ic.end = c.end;
    ic.closed = c.closed;
    ic.raw_distance = c.raw_distance;
    ic.distance = c.distance;
    if(c.type != Layout_curve_type::BORDER)
    {
      ic.edge = edge(c.edge);
      if(c.type == Layout_curve_type::OFFSET && c.edge != none && beside.input_edge_of[c.edge].second) ic.side = 1 - c.side;
      for(const auto& l : c.locations) ic.locations.push_back(location(l));
      curves_of[i].push_back(out.curves.size());
      out.curves.push_back(std::move(ic));
      continue;
    }
    // a border curve (or a piece of one) of the cut mesh: on the vertices of its border
    // edge (see border_curves()); split where it passes from one input edge to the next
    const std::size_t n_points = c.locations.size(), n_segments = c.closed ? n_points : n_points - 1;
    std::vector<std::size_t> owner(n_segments, none); // the input edge of each segment
    for(std::size_t k = 0; k < n_segments; ++k)
    {
      const auto h = halfedge(vertex_of_location(c.locations[k], mesh), vertex_of_location(c.locations[(k + 1) % n_points], mesh), mesh);
      if(h.second) owner[k] = input_edge_of(h.first);
    }
    std::size_t first = 0; // a closed curve starts where its input edge changes, if it does
    if(c.closed)
      for(std::size_t k = 0; k < n_segments; ++k)
        if(owner[k] != owner[(k + n_segments - 1) % n_segments]) { first = k; break; }
    const bool one_piece = std::all_of(owner.begin(), owner.end(), [&](std::size_t o) { return o == owner.front(); });
    std::size_t k = 0;
    while(k < n_segments)
    {
      const std::size_t e = owner[(first + k) % n_segments];
      typename Layout::Curve piece = ic;
      piece.edge = e;
      piece.type = e != none && graph.edges[e].crease ? Layout_curve_type::CREASE : Layout_curve_type::BORDER;
      if(e != none && graph.edges[e].crease) piece.side = graph.edges[e].left_region == c.region ? 0 : 1;
      piece.closed = c.closed && one_piece;
      std::size_t j = k;
      for(; j < n_segments && owner[(first + j) % n_segments] == e; ++j)
        piece.locations.push_back(location(c.locations[(first + j) % n_points]));
      if(!piece.closed) piece.locations.push_back(location(c.locations[(first + j) % n_points]));
      // pieces meet at an offset node at the input node between them
      if(k > 0 || c.closed) piece.start = offset_node_at(c.locations[(first + k) % n_points]);
      if(j < n_segments || c.closed) piece.end = offset_node_at(c.locations[(first + j) % n_points]);
      if(piece.closed) piece.start = piece.end = none;
      curves_of[i].push_back(out.curves.size());
      out.curves.push_back(std::move(piece));
      k = j;
    }
  }
  for(const auto& cell : cut_layout.cells)
  {
    typename Layout::Cell ic;
    ic.type = cell.type;
    ic.source = cell.type == Cell_type::FACE_PATCH ? cell.source : (cell.type == Cell_type::FILLET ? edge(cell.source) : node(cell.source));
    for(const auto& cycle : cell.boundary)
    {
      std::vector<typename Layout::Curve_use> uses;
      for(const auto& u : cycle)
      {
        const auto& pieces = curves_of[u.curve];
        if(u.reversed) for(auto it = pieces.rbegin(); it != pieces.rend(); ++it) uses.push_back({*it, true});
        else for(std::size_t p : pieces) uses.push_back({p, false});
      }
      ic.boundary.push_back(std::move(uses));
    }
    out.cells.push_back(std::move(ic));
  }
  for(std::size_t e : cut_layout.edges_not_offset) out.edges_not_offset.push_back(edge(e));
  return out;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
