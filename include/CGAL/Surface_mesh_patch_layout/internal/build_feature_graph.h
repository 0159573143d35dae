// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature graph of a complete face labelling: its nodes, edges and boundary cycles.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BUILD_FEATURE_GRAPH_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_BUILD_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

namespace internal {

// Builds the graph from a complete face labelling `labels` (indexed by face index), which
// the graph keeps as its `face_regions`. `is_crease(h)` tells whether the mesh edge of
// halfedge h is a crease: the edges of the graph are then split where the boundary
// between two regions changes from crease to blend, and know their kind.
template <class TriangleMesh, class FaceIndexMap, class IsCrease>
Feature_graph<TriangleMesh> build_feature_graph(const TriangleMesh& tm, FaceIndexMap fim,
                                                std::vector<std::size_t> labels, std::size_t n_regions,
                                                const IsCrease& is_crease)
{
  const std::vector<std::size_t>& region = labels;
  typedef Feature_graph<TriangleMesh> Graph;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  const std::size_t none = Graph::none;

  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm);

  auto region_of_face = [&](typename GT::face_descriptor f) { return f == GT::null_face() ? none : region[get(fim, f)]; };
  auto left = [&](halfedge_descriptor h) { return region_of_face(face(h, tm)); };
  auto right = [&](halfedge_descriptor h) { return region_of_face(face(opposite(h, tm), tm)); };
  // One pass over the edges, in memory order, finds the boundary halfedges (those on the
  // boundary of the region of their face) and, per vertex, the boundary edges and border
  // edges at it; the passes below then test a bit instead of looking up two regions.
  std::vector<bool> boundary(num_halfedges(tm), false);
  std::vector<unsigned char> boundary_edges_at(num_vertices(tm), 0); // saturates at 3: enough to tell
  std::vector<unsigned char> kinds_at(num_vertices(tm), 0); // bit 0: a blend boundary edge, bit 1: a crease
  std::vector<bool> on_border(num_vertices(tm), false);
  for(auto e : edges(tm))
  {
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    const std::size_t ends[2] = {get(vim, source(h, tm)), get(vim, target(h, tm))};
    if(face(h, tm) == GT::null_face() || face(o, tm) == GT::null_face())
    {
      on_border[ends[0]] = on_border[ends[1]] = true;
      boundary[get(him, h)] = face(h, tm) != GT::null_face();
      boundary[get(him, o)] = face(o, tm) != GT::null_face();
      continue;
    }
    if(left(h) == left(o)) continue;
    boundary[get(him, h)] = boundary[get(him, o)] = true;
    const unsigned char kind = is_crease(h) ? 2 : 1;
    for(std::size_t v : ends)
    {
      if(boundary_edges_at[v] < 3) ++boundary_edges_at[v];
      kinds_at[v] |= kind;
    }
  }
  auto is_boundary = [&](halfedge_descriptor h) { return bool(boundary[get(him, h)]); };
  // the one of the two halfedges of a boundary edge that the graph stores
  auto is_canonical = [&](halfedge_descriptor h) { return is_boundary(h) && (right(h) == none || left(h) < right(h)); };
  // the boundary halfedge of the same region after h, around target(h)
  auto next_boundary = [&](halfedge_descriptor h)
  {
    const std::size_t r = left(h);
    halfedge_descriptor g = next(h, tm);
    while(right(g) == r) g = next(opposite(g, tm), tm);
    return g;
  };

  Graph graph;
  graph.regions.resize(n_regions);
  for(auto f : faces(tm)) ++graph.regions[region[get(fim, f)]].number_of_faces;

  // nodes: where three boundary edges meet, one meets the border, or a crease meets a blend
  std::vector<std::size_t> node_of = large_array<std::size_t>(num_vertices(tm), none);
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t i = get(vim, v);
    if(boundary_edges_at[i] < (on_border[i] ? 1 : 3) && kinds_at[i] != 3) continue;
    std::vector<std::size_t> around;
    for(halfedge_descriptor h : halfedges_around_target(v, tm))
      if(face(h, tm) != GT::null_face()) around.push_back(left(h));
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    node_of[i] = graph.nodes.size();
    typename Graph::Node node;
    node.vertex = v;
    node.on_border = on_border[i];
    node.regions = around;
    graph.nodes.push_back(node);
  }
  std::vector<bool>().swap(on_border);
  std::vector<unsigned char>().swap(boundary_edges_at);
  std::vector<unsigned char>().swap(kinds_at);
  auto node_at = [&](vertex_descriptor v) { return node_of[get(vim, v)]; };

  // edges: chains of canonical boundary halfedges, from node to node, then the loops
  std::vector<std::size_t> edge_of = large_array<std::size_t>(num_halfedges(tm), none);
  auto walk = [&](halfedge_descriptor start, bool closed)
  {
    typename Graph::Edge edge;
    edge.left_region = left(start);
    edge.right_region = right(start);
    edge.crease = edge.right_region != none && is_crease(start);
    const std::size_t id = graph.edges.size();
    halfedge_descriptor h = start;
    for(;;)
    {
      edge.halfedges.push_back(h);
      edge_of[get(him, h)] = id;
      if(!closed && node_at(target(h, tm)) != none) break;
      h = next_boundary(h);
      if(closed && h == start) break;
      if(edge.halfedges.size() > num_halfedges(tm)) // cannot happen on a valid mesh
        throw Invalid_input("feature graph: region boundary does not close; is the mesh manifold?");
    }
    if(!closed)
    {
      edge.source_node = node_at(source(start, tm));
      edge.target_node = node_at(target(h, tm));
      graph.nodes[edge.source_node].edges.push_back(id);
      graph.nodes[edge.target_node].edges.push_back(id);
    }
    graph.edges.push_back(edge);
  };
  for(halfedge_descriptor h : halfedges(tm))
    if(is_canonical(h) && edge_of[get(him, h)] == none && node_at(source(h, tm)) != none)
      walk(h, false);
  for(halfedge_descriptor h : halfedges(tm))
    if(is_canonical(h) && edge_of[get(him, h)] == none)
      walk(h, true);

  // boundary cycles of the regions
  std::vector<char> seen = large_array<char>(num_halfedges(tm), 0);
  auto use_of = [&](halfedge_descriptor h) -> typename Graph::Edge_use
  {
    if(is_canonical(h)) return {edge_of[get(him, h)], false};
    return {edge_of[get(him, opposite(h, tm))], true};
  };
  for(halfedge_descriptor h0 : halfedges(tm))
  {
    if(!is_boundary(h0) || seen[get(him, h0)]) continue;
    // collect the cycle, then start it where an edge starts (at a node) if there is one
    std::vector<halfedge_descriptor> cycle;
    halfedge_descriptor h = h0;
    do { seen[get(him, h)] = 1; cycle.push_back(h); h = next_boundary(h); } while(h != h0);
    const auto start = std::find_if(cycle.begin(), cycle.end(),
                                    [&](halfedge_descriptor g) { return node_at(source(g, tm)) != none; });
    if(start != cycle.end()) std::rotate(cycle.begin(), start, cycle.end());
    std::vector<typename Graph::Edge_use> uses;
    for(halfedge_descriptor g : cycle)
    {
      const typename Graph::Edge_use u = use_of(g);
      if(uses.empty() || uses.back().edge != u.edge || node_at(source(g, tm)) != none)
        uses.push_back(u);
    }
    graph.regions[left(h0)].boundary_cycles.push_back(uses);
  }
  graph.face_regions = std::move(labels);
  return graph;
}

// The graph of a labelling with no creases.
template <class TriangleMesh, class FaceIndexMap>
Feature_graph<TriangleMesh> build_feature_graph(const TriangleMesh& tm, FaceIndexMap fim,
                                                std::vector<std::size_t> labels, std::size_t n_regions)
{
  return build_feature_graph(tm, fim, std::move(labels), n_regions,
                             [](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor) { return false; });
}

} // namespace internal

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
