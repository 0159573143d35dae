// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature graph of a partition of a mesh into regions (paper §2, §3.3): nodes,
// feature edges, regions with their boundary cycles, and the region of every face.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_FEATURE_GRAPH_CLASS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_FEATURE_GRAPH_CLASS_H

#include <CGAL/Surface_mesh_patch_layout/identifiers.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The feature graph of a partition of a triangle mesh into regions (paper §2, §3.3): its
nodes, its edges and its regions (the faces of the graph).

- A *node* is a mesh vertex where more than two regions meet, or where a region
  boundary reaches the mesh border (more precisely: a vertex with three or more incident
  region-boundary mesh edges, a border vertex with at least one, or a vertex where a
  crease boundary edge meets a blend one).
- An *edge* is a maximal chain of mesh halfedges between two regions, from node to node;
  a boundary with no node on it is a closed edge (a loop). Two regions may share several
  edges. Chains along the mesh border are *border edges*, with no right region. An edge
  is a *crease* where the two regions meet at a sharp (C0) edge of the part, a *blend*
  where a fillet lies between them; where one region boundary changes from one kind to
  the other, the vertex is a node.
- A *region* knows its initial (flat) faces and its boundary cycles, one per boundary
  component (a region with holes has several), as sequences of edge uses.

Indices into `nodes`, `edges` and `regions` identify the elements; `Feature_graph::none`
stands for a missing one. Region indices are those of the face-to-region map filled
along with the graph.

\tparam TriangleMesh a model of `FaceListGraph`
*/
template <class TriangleMesh>
class Feature_graph
{
public:
  typedef boost::graph_traits<TriangleMesh> Graph_traits;                   ///< graph traits of the mesh
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;       ///< vertex of the mesh
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;   ///< halfedge of the mesh
  typedef typename Graph_traits::face_descriptor face_descriptor;           ///< face of the mesh

  /// Stands for no node, no region.
  static constexpr std::size_t none = no_region;

  /// A node of the graph.
  struct Node
  {
    vertex_descriptor vertex;           ///< the mesh vertex
    bool on_border = false;             ///< whether it is on the mesh border
    std::vector<std::size_t> edges;     ///< incident edges (a loop at the node appears twice)
    std::vector<std::size_t> regions;   ///< regions around it, sorted
  };

  /// An edge of the graph: a chain of mesh halfedges.
  struct Edge
  {
    /// The chain, in order; `face(h)` is in `left_region` for each halfedge `h`, and
    /// `face(opposite(h))` in `right_region` (the null face for a border edge).
    std::vector<halfedge_descriptor> halfedges;
    std::size_t left_region = none;     ///< the region on the left of the chain
    std::size_t right_region = none;    ///< `none` for a border edge
    std::size_t source_node = none;     ///< node at the source of the first halfedge, `none` if closed
    std::size_t target_node = none;     ///< node at the target of the last halfedge, `none` if closed
    /// The two regions meet at a crease (a C0 edge of the part: every mesh edge of the
    /// chain is a crease) rather than at a blend between them, or along a tangent seam (a
    /// curved face running on into the other with no blend between them, see
    /// `compute_feature_graph()`), a crease of angle zero.
    bool crease = false;

    bool is_closed() const { return source_node == none; } ///< a loop without nodes
    bool is_border() const { return right_region == none; } ///< on the mesh border
  };

  /// An edge as part of a region's boundary cycle.
  struct Edge_use
  {
    std::size_t edge; ///< index into `edges`
    bool reversed; ///< traversed against the orientation of `Edge::halfedges` (the region is on its right)
  };

  /// A region of the graph (a face of the graph, `F_i` in the paper).
  struct Region
  {
    std::vector<face_descriptor> initial_faces;          ///< its flat part `I_i` (empty if it has none)
    std::size_t number_of_faces = 0;                      ///< faces of the mesh in the region
    std::vector<std::vector<Edge_use>> boundary_cycles;   ///< with the region on their left
  };

  std::vector<Node> nodes;     ///< the nodes
  std::vector<Edge> edges;     ///< the feature edges, border edges included
  std::vector<Region> regions; ///< the regions, indexed by the labels of the region map
  /// The region of every face, by the face index of the `face_index_map` the graph was made
  /// with (`get_initialized_face_index_map()` of the named parameters). Filled by
  /// `compute_feature_graph()` and `extract_feature_graph_from_partition()`; a graph assembled by hand may
  /// leave it empty, and `compute_patch_layout()` then recovers the regions from the edges
  /// and the initial faces.
  std::vector<std::size_t> face_regions;

  /// The creases the regions were made with: one halfedge of every mesh edge that is a
  /// crease. Those between two regions are the halfedges of the crease edges; the others
  /// lie inside a region (where two fillets meet at a sharp edge, or a sharp edge fades
  /// out into a smooth one). Filled by `compute_feature_graph()`. The layout is built on
  /// the mesh cut along the crease edges.
  std::vector<halfedge_descriptor> creases;
  /// The flatness threshold `tau` the regions were made with (0 if the partition was given).
  double flatness_threshold = 0;
  /// The stability threshold `t` the regions were grown with (0 if the partition was given).
  double stability_threshold = 0;
  /// The number of regions grown from a curved wall (see `detect_initial_regions()`).
  std::size_t curved_walls = 0;

  /// The number of edges between two regions (border edges not counted), creases included.
  std::size_t number_of_feature_edges() const
  {
    return std::size_t(std::count_if(edges.begin(), edges.end(), [](const Edge& e) { return !e.is_border(); }));
  }
  /// The number of corners: nodes where creases meet and no blend (mesh border edges
  /// aside). A corner is a point of the layout, with no node patch.
  std::size_t number_of_corners() const
  {
    std::size_t corners = 0;
    for(const Node& n : nodes)
    {
      bool crease = false, blend = false;
      for(std::size_t e : n.edges)
        if(!edges[e].is_border()) (edges[e].crease ? crease : blend) = true;
      corners += crease && !blend;
    }
    return corners;
  }
  /// The number of edges that are creases.
  std::size_t number_of_creases() const
  {
    return std::size_t(std::count_if(edges.begin(), edges.end(), [](const Edge& e) { return e.crease; }));
  }

  /// The mesh vertices along edge `e`, from its source node to its target node (for a
  /// closed edge, the first vertex is repeated at the end).
  std::vector<vertex_descriptor> edge_vertices(std::size_t e, const TriangleMesh& tm) const
  {
    std::vector<vertex_descriptor> vs;
    const Edge& edge = edges[e];
    if(edge.halfedges.empty()) return vs;
    vs.push_back(source(edge.halfedges.front(), tm));
    for(halfedge_descriptor h : edge.halfedges) vs.push_back(target(h, tm));
    return vs;
  }
};

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
