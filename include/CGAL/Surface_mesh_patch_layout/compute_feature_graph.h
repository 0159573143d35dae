// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Steps 1 to 4 of the pipeline in one call (paper Algorithm 1): face curvatures, initial
// regions, region growing, and the feature graph of the regions.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_COMPUTE_FEATURE_GRAPH_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_COMPUTE_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/detect_creases.h>
#include <CGAL/Surface_mesh_patch_layout/initial_regions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/build_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/crease_cut.h>
#include <CGAL/Surface_mesh_patch_layout/internal/tangent_seams.h>
#include <CGAL/Surface_mesh_patch_layout/region_growing.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Union_find.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Steps 1 and 2 where the regions must not cross the creases `crease` (by edge index):
// the curvatures and the face neighbours of the mesh cut along them.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class NamedParameters>
Flat_parts flat_parts_beside_creases(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim,
                                     const std::vector<char>& crease, const NamedParameters& np)
{
  const auto eim = CGAL::get_initialized_edge_index_map(tm, np);
  const Crease_cut<TriangleMesh> cut = cut_along_creases(tm, vpm, fim, [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
    return crease[get(eim, edge(h, tm))] != 0;
  });
  std::vector<Face_k> curvature;
  if constexpr(!parameters::is_default_parameter<NamedParameters, internal_np::face_curvature_map_t>::value)
    curvature = face_curvatures_of<Face_k>(tm, np);
  else
  {
    std::vector<Stored_frame> frames;
    curvatures_beside_creases(cut, np, frames);
    curvature.assign(frames.begin(), frames.end());
  }
  return flat_parts(tm, vpm, fim, np, std::move(curvature), Face_adjacency(cut.mesh, get(boost::face_index, cut.mesh)));
}

// Degrees and mean edge lengths: two regions whose flat parts are one plane to within
// these (their normals, and each centroid's distance to the other's plane) are one face.
constexpr double coplanar_angle = 2;
constexpr double coplanar_offset = 1;

// Merges the regions that meet across the face neighbours `adjacency` (on a mesh with
// creases: across no crease) and whose initial faces (`initial`, by face index) lie on
// one plane: where noise is most of the curvature there is (a part with few fillets or
// none), the flatness threshold splits planes, and the growing then puts a blend where
// none is. Returns the number of regions; `label` is renumbered from 0.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap>
std::size_t merge_coplanar_regions(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const Face_adjacency& adjacency,
                                   const std::vector<bool>& initial, std::size_t count, std::vector<std::size_t>& label)
{
  // the plane of each region's initial faces: area-weighted normal and centroid
  std::vector<Vec3> normal(count), centroid(count);
  std::vector<double> area(count, 0.);
  double mean_edge = 0;
  for(auto f : faces(tm))
  {
    const auto h = halfedge(f, tm);
    const Vec3 a = Vec3::from(get(vpm, source(h, tm))), b = Vec3::from(get(vpm, target(h, tm))),
               c = Vec3::from(get(vpm, target(next(h, tm), tm)));
    mean_edge += distance(a, b);
    const std::size_t i = get(fim, f);
    if(!initial[i]) continue;
    const Vec3 n = cross(b - a, c - a); // twice the area
    const std::size_t r = label[i];
    normal[r] += n;
    centroid[r] += (a + b + c) * (norm(n) / 3);
    area[r] += norm(n);
  }
  mean_edge /= double((std::max<std::size_t>)(1, num_faces(tm)));
  for(std::size_t r = 0; r < count; ++r)
    if(area[r] > 0) { normal[r] = normalized(normal[r]); centroid[r] = centroid[r] * (1 / area[r]); }
  const double cos_angle = std::cos(coplanar_angle * M_PI / 180), offset = coplanar_offset * mean_edge;
  auto coplanar = [&](std::size_t a, std::size_t b) {
    return area[a] > 0 && area[b] > 0 && dot(normal[a], normal[b]) > cos_angle &&
           std::abs(dot(centroid[b] - centroid[a], normal[a])) < offset && std::abs(dot(centroid[a] - centroid[b], normal[b])) < offset;
  };
  CGAL::Union_find<std::size_t> sets;
  std::vector<typename CGAL::Union_find<std::size_t>::handle> handle;
  handle.reserve(count);
  for(std::size_t r = 0; r < count; ++r) handle.push_back(sets.make_set(r));
  bool merged = false;
  for(std::size_t i = 0; i < adjacency.size(); ++i)
    for(const Face_adjacency::Index j : adjacency[i])
    {
      if(j == Face_adjacency::none || label[i] == label[j] || sets.same_set(handle[label[i]], handle[label[j]])) continue;
      if(coplanar(label[i], label[j])) { sets.unify_sets(handle[label[i]], handle[label[j]]); merged = true; }
    }
  if(!merged) return count;
  std::vector<std::size_t> new_id(count, no_region);
  std::size_t n = 0;
  for(std::size_t r = 0; r < count; ++r)
  {
    std::size_t& id = new_id[*sets.find(handle[r])];
    if(id == no_region) id = n++;
    new_id[r] = id;
  }
  for(std::size_t& l : label) l = new_id[l];
  return n;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Runs steps 1 to 4 of the paper's Algorithm 1 on `tm`: face curvatures (unless given),
initial regions, two-stage region growing, and the feature graph of the regions. Fills
`region` with the region of every face and returns the graph, whose regions know their
initial faces. Takes the named parameters of `estimate_vertex_principal_curvatures()`,
`detect_initial_regions()` and `grow_regions()`; the thresholds used are stored in the
graph.

Creases first: the mesh edges where the part has a sharp (C0) edge, found with
`detect_creases()` at `sharpness_angle`, or given as an `edge_is_feature_map`. No region
grows across a crease, and the curvatures are those of the mesh cut open along the
creases (see `estimate_face_principal_curvatures()`), so that the faces beside a crease
are as flat as the rest of their plane. Where two regions meet at creases, the graph's
edge there is a crease (`Feature_graph::Edge::crease`); where a region boundary changes
from crease to blend, the vertex is a node. A blend narrower than the mesh resolves (one
triangle across) is a crease of the mesh, or two (see `detect_creases()`): its faces
then join the regions on either side, or become a narrow region of their own. A crease
that does not end up between two regions (one that ends inside a face) is not an edge of
the graph. On a mesh with creases, two regions that meet across no crease and whose flat
parts lie on one plane (normals within 2 degrees, each centroid within a mean edge length
of the other's plane) are one region: on a part with few fillets or none, noise is most
of the curvature there is, and the flatness threshold can split a plane.

Where a curved wall (see `detect_initial_regions()`) runs on tangentially into another face
with no blend between them (a plate's half-round end into its flat sides), the two regions'
boundary is a crease edge of the graph too, of angle zero: a tangent seam, where no face
beside the boundary is more than sqrt(2.5) times as curved as the wall (beside a blend
they are at least 2.5 times as curved), along runs of at least three mesh edges that make
at least a third of the edge. Its mesh edges are in `Feature_graph::creases`. Where a
seam runs into a blend that both faces share (a fillet along a plate's outline), the
regions' boundary goes on across the blend's lower half in the plane through the seam and
the normal of the face beside it, where B-rep kernels split such a blend; the layout's
fillets on either side then meet along a seam with no node patch between them.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FaceRegionMap a model of `WritablePropertyMap` from faces to `std::size_t`

\cgalNamedParamsBegin
  \cgalParamNBegin{sharpness_angle}
    \cgalParamDescription{the least angle, in degrees, between the normals of the two faces of a crease (see
      `detect_creases()`); 180 finds none}
    \cgalParamType{`double` in (0, 180]}
    \cgalParamDefault{20}
  \cgalParamNEnd
  \cgalParamNBegin{edge_is_feature_map}
    \cgalParamDescription{the creases, given instead of detected}
    \cgalParamType{a model of `ReadablePropertyMap` from edges to `bool`}
    \cgalParamDefault{those of `detect_creases()` at `sharpness_angle`}
  \cgalParamNEnd
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures (with creases, they should not cross them: see
      `estimate_face_principal_curvatures()`)}
    \cgalParamType{a model of `ReadablePropertyMap` from faces to `Principal_curvatures<GT>`}
    \cgalParamDefault{computed with `estimate_face_principal_curvatures()` on the mesh cut along the creases}
  \cgalParamNEnd
  \cgalParamNBegin{flatness_threshold}
    \cgalParamDescription{`tau`: faces with `|k_max| < tau` are flat and seed the regions (see `detect_initial_regions()`)}
    \cgalParamType{`double`, in (0, 10 / h] (`h` the mean edge length)}
    \cgalParamDefault{`default_flatness_threshold()`}
  \cgalParamNEnd
  \cgalParamNBegin{stability_threshold}
    \cgalParamDescription{`t`: free faces with `|k_max - k_min| < t` are unstable, node blends (see `grow_regions()`)}
    \cgalParamType{`double`, in [0, 10 / h]}
    \cgalParamDefault{half the area-weighted median `|k_max|` of the free faces}
  \cgalParamNEnd
  \cgalParamNBegin{minimum_region_area}
    \cgalParamDescription{flat components of smaller area are noise and seed no region}
    \cgalParamType{`double`, at least 0}
    \cgalParamDefault{4 h^2 (about 10 triangles) on a clean mesh, 25 h^2 (about 60) on a noisy one, or at least 10 (58)
      faces whatever their area (see `detect_initial_regions()`)}
  \cgalParamNEnd
  \cgalParamNBegin{concurrency_tag}
    \cgalParamDescription{runs the passes over the faces (the input checks, the face areas, neighbours and
      curvatures, and the curvature estimate when no `face_curvature_map` is given) in parallel with TBB; the
      growing of the regions and the graph's extraction stay sequential. The result is the same, bit for bit.}
    \cgalParamType{`CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`}
    \cgalParamDefault{`CGAL::Sequential_tag`}
  \cgalParamNEnd
  \cgalParamNBegin{detect_curved_walls}
    \cgalParamDescription{whether cylinders much less curved than the blends that turn at least 150 degrees, or
      less where fillets of their own or creases bound them, and cylinders that turn more than half a turn however
      curved the blends are, are initial regions (see `detect_initial_regions()`), and the tangent seams beside them
      creases}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input for a mesh that is empty, not triangulated or has non-finite coordinates, and for
a parameter outside its range (`sharpness_angle`, `flatness_threshold`, `stability_threshold`,
`minimum_region_area`, `ball_radius`); the message names it and its range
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
  const auto eim = CGAL::get_initialized_edge_index_map(tm, np);
  typedef internal::Concurrency_tag_of<NamedParameters> Concurrency_tag;
  internal::check_input_mesh<Concurrency_tag>(tm, vpm, "compute_feature_graph");
  if constexpr(internal::has_region_parameters<NamedParameters>())
    internal::check_region_parameters(np, internal::mean_edge_length<Concurrency_tag>(tm, vpm), "compute_feature_graph");
  const std::vector<char> crease = internal::crease_flags_of(tm, vpm, np, "compute_feature_graph");
  const bool has_creases = std::find(crease.begin(), crease.end(), char(1)) != crease.end();
  internal::Flat_parts flat = has_creases ? internal::flat_parts_beside_creases(tm, vpm, fim, crease, np)
                                          : internal::flat_parts(tm, vpm, fim, np, internal::face_curvatures_of<internal::Face_k>(tm, np),
                                                                 internal::Face_adjacency(tm, fim, Concurrency_tag()));
  const double tau = flat.tau;
  // growing keeps the labels of the initial faces: one bit tells them apart afterwards
  std::vector<bool> initial(flat.label.size());
  for(std::size_t i = 0; i < initial.size(); ++i) initial[i] = flat.label[i] != no_region;
  std::vector<std::size_t> label = std::move(flat.label);
  const std::size_t n_initial = flat.count;
  std::vector<float> area = flat.wall_face.empty() ? std::vector<float>() : flat.area; // for the tangent seams
  const internal::Grown_regions grown = internal::grow_from_initial_regions(
    tm, vpm, fim, flat.adjacency, flat.curvature, std::move(flat.area), n_initial, np, label);
  // a part with creases may have few fillets or none: see merge_coplanar_regions()
  const std::size_t regions = has_creases ? internal::merge_coplanar_regions(tm, vpm, fim, flat.adjacency, initial, grown.count, label)
                                          : grown.count;
  internal::Face_adjacency().swap(flat.adjacency);

  auto is_crease = [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) { return crease[get(eim, edge(h, tm))] != 0; };
  // the tangent seams beside curved walls (see tangent_seams.h) are creases of the graph too
  std::vector<char> seam;
  Feature_graph<TriangleMesh> graph; // with the seams, or the graph of the creases alone
  if(!flat.wall_face.empty())
  {
    const std::vector<double> region_k = internal::wall_region_curvatures(label, initial, flat.wall_face, flat.curvature, area, regions);
    graph = internal::build_feature_graph(tm, fim, label, regions, is_crease);
    std::vector<internal::Tangent_seam> seams = internal::find_tangent_seams(tm, fim, flat.curvature, region_k, graph);
    if(internal::continue_seams_into_blends(tm, vpm, fim, seams, region_k, graph, initial, is_crease, label))
    {
      graph = internal::build_feature_graph(tm, fim, label, regions, is_crease);
      seams = internal::find_tangent_seams(tm, fim, flat.curvature, region_k, graph);
    }
    if(!seams.empty()) seam = internal::tangent_seam_edges(tm, eim, seams, graph);
  }
  const bool has_seams = !seam.empty();
  if(has_seams)
    graph = internal::build_feature_graph(tm, fim, std::move(label), regions,
                                          [&](typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h) {
                                            return is_crease(h) || seam[get(eim, edge(h, tm))] != 0;
                                          });
  else if(flat.wall_face.empty())
    graph = internal::build_feature_graph(tm, fim, std::move(label), regions, is_crease);
  graph.flatness_threshold = tau;
  graph.stability_threshold = grown.stability_threshold;
  graph.curved_walls = flat.curved_walls;
  for(auto e : edges(tm))
    if(crease[get(eim, e)] || (has_seams && seam[get(eim, e)])) graph.creases.push_back(halfedge(e, tm));
  for(auto f : faces(tm))
  {
    const std::size_t i = get(fim, f), r = graph.face_regions[i];
    if(initial[i]) graph.regions[r].initial_faces.push_back(f);
    put(region, f, r);
  }
  return graph;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
