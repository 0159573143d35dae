// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Steps 1 to 4 of the pipeline in one call (paper Algorithm 1): face curvatures, initial
// regions, region growing, and the feature graph of the regions.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_COMPUTE_FEATURE_GRAPH_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_COMPUTE_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/initial_regions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/build_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/region_growing.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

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
  const double tau = flat.tau;
  // growing keeps the labels of the initial faces: one bit tells them apart afterwards
  std::vector<bool> initial(flat.label.size());
  for(std::size_t i = 0; i < initial.size(); ++i) initial[i] = flat.label[i] != no_region;
  std::vector<std::size_t> label = std::move(flat.label);
  const std::size_t n_initial = flat.count;
  const internal::Grown_regions grown = internal::grow_from_initial_regions(
    tm, vpm, fim, flat.adjacency, flat.curvature, std::move(flat.area), n_initial, np, label);
  internal::Face_adjacency().swap(flat.adjacency);

  Feature_graph<TriangleMesh> graph = internal::build_feature_graph(tm, fim, std::move(label), grown.count);
  graph.flatness_threshold = tau;
  graph.stability_threshold = grown.stability_threshold;
  graph.curved_walls = flat.curved_walls;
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
