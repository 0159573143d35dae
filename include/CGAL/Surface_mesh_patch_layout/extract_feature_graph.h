// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature graph of a partition the caller gives (paper §3.3, end; §5: any partition of
// the surface can be the input of the patch layout).

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_EXTRACT_FEATURE_GRAPH_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_EXTRACT_FEATURE_GRAPH_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/build_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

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
Feature_graph<TriangleMesh> extract_feature_graph_from_partition(const TriangleMesh& tm, FaceRegionMap region,
                                                  const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::check_input_mesh(tm, choose_parameter(get_parameter(np, internal_np::vertex_point),
                                                  get_const_property_map(CGAL::vertex_point, tm)),
                             "extract_feature_graph_from_partition");
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::vector<std::size_t> label(num_faces(tm));
  std::size_t n = 0;
  for(auto f : faces(tm))
  {
    const std::size_t r = get(region, f);
    if(r == no_region) throw Invalid_input("extract_feature_graph_from_partition: a face has no region");
    label[get(fim, f)] = r;
    n = (std::max)(n, r + 1);
  }
  return internal::build_feature_graph(tm, fim, std::move(label), n);
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef
\deprecated The former name of `extract_feature_graph_from_partition()`, whose name says
that it starts from a partition (where `compute_feature_graph()` starts from the mesh).
*/
template <class TriangleMesh, class FaceRegionMap, class NamedParameters = parameters::Default_named_parameters>
CGAL_DEPRECATED_MSG("use extract_feature_graph_from_partition()")
Feature_graph<TriangleMesh> extract_feature_graph(const TriangleMesh& tm, FaceRegionMap region,
                                                  const NamedParameters& np = parameters::default_values())
{
  return extract_feature_graph_from_partition(tm, region, np);
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
