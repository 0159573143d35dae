// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the pipeline (paper §3.3, end): the feature graph of a partition of the
// mesh into regions, its nodes, its feature edges and its regions' boundary cycles; and
// the one call that runs steps 1 to 4.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_FEATURE_GRAPH_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/initial_regions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/region_growing.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The feature graph of a partition of a triangle mesh into regions (paper §2, §3.3): its
nodes, its edges and its regions (the faces of the graph).

- A *node* is a mesh vertex where more than two regions meet, or where a region
  boundary reaches the mesh border (more precisely: a vertex with three or more incident
  region-boundary mesh edges, or a border vertex with at least one).
- An *edge* is a maximal chain of mesh halfedges between two regions, from node to node;
  a boundary with no node on it is a closed edge (a loop). Two regions may share several
  edges. Chains along the mesh border are *border edges*, with no right region.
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

  /// The flatness threshold `tau` the regions were made with (0 if the partition was given).
  double flatness_threshold = 0;
  /// The stability threshold `t` the regions were grown with (0 if the partition was given).
  double stability_threshold = 0;
  /// The number of regions grown from a curved wall (see `detect_initial_regions()`).
  std::size_t curved_walls = 0;

  /// The number of edges between two regions (border edges not counted).
  std::size_t number_of_feature_edges() const
  {
    return std::size_t(std::count_if(edges.begin(), edges.end(), [](const Edge& e) { return !e.is_border(); }));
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

namespace internal {

// Builds the graph from a complete face labelling `region` (indexed by face index).
template <class TriangleMesh, class FaceIndexMap>
Feature_graph<TriangleMesh> build_feature_graph(const TriangleMesh& tm, FaceIndexMap fim,
                                                const std::vector<std::size_t>& region, std::size_t n_regions)
{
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
    for(std::size_t v : ends)
      if(boundary_edges_at[v] < 3) ++boundary_edges_at[v];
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

  // nodes: where three boundary edges meet, or one meets the border
  std::vector<std::size_t> node_of(num_vertices(tm), none);
  for(vertex_descriptor v : vertices(tm))
  {
    const std::size_t i = get(vim, v);
    if(boundary_edges_at[i] < (on_border[i] ? 1 : 3)) continue;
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
  auto node_at = [&](vertex_descriptor v) { return node_of[get(vim, v)]; };

  // edges: chains of canonical boundary halfedges, from node to node, then the loops
  std::vector<std::size_t> edge_of(num_halfedges(tm), none);
  auto walk = [&](halfedge_descriptor start, bool closed)
  {
    typename Graph::Edge edge;
    edge.left_region = left(start);
    edge.right_region = right(start);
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
  std::vector<char> seen(num_halfedges(tm), 0);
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
  return graph;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Builds the feature graph of a partition of `tm` into regions, given as a face-to-region
map with ids in `[0, n)` for every face. The partition may come from
`grow_regions()` or from anywhere else (the paper's conclusion: any graph partitioning
the surface can be the input of the patch layout).

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FaceRegionMap a model of `ReadablePropertyMap` from faces to `std::size_t`

\param tm the triangle mesh, manifold
\param region the region of every face
\param np optional `vertex_point_map`, `face_index_map`

\throws Invalid_input if a face has no region (`no_region`), or for a mesh that
        `compute_feature_graph()` refuses (empty, not triangulated, non-manifold, ...)
*/
template <class TriangleMesh, class FaceRegionMap, class NamedParameters = parameters::Default_named_parameters>
Feature_graph<TriangleMesh> extract_feature_graph(const TriangleMesh& tm, FaceRegionMap region,
                                                  const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::check_input_mesh(tm, choose_parameter(get_parameter(np, internal_np::vertex_point),
                                                  get_const_property_map(CGAL::vertex_point, tm)),
                             "extract_feature_graph");
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::vector<std::size_t> label(num_faces(tm));
  std::size_t n = 0;
  for(auto f : faces(tm))
  {
    const std::size_t r = get(region, f);
    if(r == no_region) throw Invalid_input("extract_feature_graph: a face has no region");
    label[get(fim, f)] = r;
    n = (std::max)(n, r + 1);
  }
  return internal::build_feature_graph(tm, fim, label, n);
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Runs steps 1 to 4 of the paper's Algorithm 1 on `tm`: face curvatures (unless given),
initial regions, two-stage region growing, and the feature graph of the regions. Fills
`region` with the region of every face and returns the graph, whose regions know their
initial faces. Takes the named parameters of `estimate_vertex_principal_curvatures()`,
`detect_initial_regions()` and `grow_regions()`; the thresholds used are stored in the
graph.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FaceRegionMap a model of `WritablePropertyMap` from faces to `std::size_t`

\cgalNamedParamsBegin
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures}
    \cgalParamDefault{computed with `estimate_face_principal_curvatures()`}
  \cgalParamNEnd
  \cgalParamNBegin{flatness_threshold}
    \cgalParamDescription{`tau`, see `detect_initial_regions()`}
    \cgalParamDefault{`default_flatness_threshold()`}
  \cgalParamNEnd
  \cgalParamNBegin{stability_threshold}
    \cgalParamDescription{`t`, see `grow_regions()`}
    \cgalParamDefault{half the typical curvature of the free faces}
  \cgalParamNEnd
  \cgalParamNBegin{minimum_region_area}
    \cgalParamDescription{see `detect_initial_regions()`}
  \cgalParamNEnd
  \cgalParamNBegin{detect_curved_walls}
    \cgalParamDescription{see `detect_initial_regions()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input for a mesh that is empty, not triangulated or has non-finite coordinates
*/
template <class TriangleMesh, class FaceRegionMap, class NamedParameters = parameters::Default_named_parameters>
Feature_graph<TriangleMesh> compute_feature_graph(const TriangleMesh& tm, FaceRegionMap region,
                                                  const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  internal::Flat_parts flat = internal::flat_parts(tm, vpm, fim, np, "compute_feature_graph");
  const std::vector<internal::Face_k>& curv = flat.curvature;
  const std::vector<float>& area = flat.area;
  const double tau = flat.tau;
  // growing keeps the labels of the initial faces: one bit tells them apart afterwards
  std::vector<bool> initial(flat.label.size());
  for(std::size_t i = 0; i < initial.size(); ++i) initial[i] = flat.label[i] != no_region;
  std::vector<std::size_t> label = std::move(flat.label);
  const std::size_t n_initial = flat.count;
  const double half_typical = internal::median_stability_threshold(curv, area, label);
  const double t = choose_parameter(get_parameter(np, internal_np::stability_threshold), half_typical);
  const double typical = 2 * half_typical;
  std::vector<float>().swap(flat.area); // not needed any more: the growing's memory peak is lower without it
  const std::size_t n = internal::grow_regions_impl(flat.adjacency, curv, typical, internal::face_centroids(tm, vpm, fim),
                                                    n_initial, t, label);
  internal::Face_adjacency().swap(flat.adjacency);

  Feature_graph<TriangleMesh> graph = internal::build_feature_graph(tm, fim, label, n);
  graph.flatness_threshold = tau;
  graph.stability_threshold = t;
  graph.curved_walls = flat.curved_walls;
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    if(initial[i]) graph.regions[label[i]].initial_faces.push_back(f);
    put(region, f, label[i]);
  }
  return graph;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
