// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of the pipeline (paper §3.2): the flat initial regions I_i, connected sets of
// faces with |k_max| < tau, and the default of tau.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INITIAL_REGIONS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INITIAL_REGIONS_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curvature_classes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_adjacency.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_curvature_input.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/input_checks.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The region id of a face that belongs to no region.
constexpr std::size_t no_region = (std::numeric_limits<std::size_t>::max)();

namespace internal {

// The flatness threshold: between the two classes of split_curvature_classes(), planes
// and blends, whatever the scale of the part, its sampling or its noise. Returns 0
// (nothing is flat) when the curvature does not split into two classes far apart, a
// factor of at least 4 between their means (a sphere, a torus), and a threshold above
// every curvature when the part is flat everywhere.
inline double otsu_flatness_threshold(const std::vector<Face_k>& curv, const std::vector<float>& area,
                                      double mean_edge)
{
  std::vector<float> abs_k(curv.size());
  for(std::size_t i = 0; i < curv.size(); ++i) abs_k[i] = std::abs(curv[i].k_max);
  const Curvature_classes classes = split_curvature_classes(abs_k, area, mean_edge);
  if(classes.flat_everywhere) return std::numeric_limits<double>::infinity();
  if(!classes.split || classes.separation() < 4) return 0;
  return classes.threshold;
}

// Labels the connected components of the flat faces (|k_max| < tau, adjacent across
// edges); components of area below `min_area` are noise and get `no_region`.
inline std::size_t label_flat_components(const Face_adjacency& adjacency, const std::vector<Face_k>& curv,
                                         const std::vector<float>& area, double tau, double min_area,
                                         std::vector<std::size_t>& label)
{
  label.assign(adjacency.size(), no_region);
  std::vector<char> visited(adjacency.size(), 0);
  std::vector<std::size_t> component, stack;
  std::size_t count = 0;
  for(std::size_t seed = 0; seed < adjacency.size(); ++seed)
  {
    if(visited[seed] || !(std::abs(curv[seed].k_max) < tau)) continue;
    component.clear();
    stack.assign(1, seed);
    visited[seed] = 1;
    double component_area = 0;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      component.push_back(i);
      component_area += area[i];
      for(const Face_adjacency::Index j : adjacency[i])
        if(j != Face_adjacency::none && !visited[j] && std::abs(curv[j].k_max) < tau) { visited[j] = 1; stack.push_back(j); }
    }
    if(component_area < min_area) continue;
    for(std::size_t i : component) label[i] = count;
    ++count;
  }
  return count;
}

// What step 2 gives the later steps: the face curvatures and areas it worked on, the
// thresholds it used, and the initial region of every face (by face index).
struct Flat_parts
{
  std::vector<Face_k> curvature;
  std::vector<float> area;
  double mean_edge = 0, tau = 0, min_area = 0;
  std::vector<std::size_t> label;
  std::size_t count = 0;
  Face_adjacency adjacency; // the face neighbours the growing walks next
};

// Step 2 with the named parameters of detect_initial_regions(); `where` names the caller.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class NamedParameters>
Flat_parts flat_parts(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const NamedParameters& np,
                      const char* where)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  check_input_mesh(tm, vpm, where);
  Flat_parts fp;
  fp.curvature = face_curvatures_of<Face_k>(tm, np);
  fp.adjacency = Face_adjacency(tm, fim);
  fp.area = face_areas(tm, vpm, fim);
  fp.mean_edge = mean_edge_length(tm, vpm);
  fp.tau = choose_parameter(get_parameter(np, internal_np::flatness_threshold),
                            otsu_flatness_threshold(fp.curvature, fp.area, fp.mean_edge));
  fp.min_area = choose_parameter(get_parameter(np, internal_np::minimum_region_area), 25 * fp.mean_edge * fp.mean_edge);
  fp.count = label_flat_components(fp.adjacency, fp.curvature, fp.area, fp.tau, fp.min_area, fp.label);
  return fp;
}

} // namespace internal

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Returns the default flatness threshold `tau` of `detect_initial_regions()`.

It is derived from the data, so that it needs no tuning and is independent of the scale
of the part: the area-weighted distribution of `log |k_max|` over the faces is split into
two classes by Otsu's method (the split that maximises the variance between the classes).
On a CAD part these are the planes, whose curvature is zero up to noise, and the blends,
whose curvature is about the inverse of their radius; the split falls in the gap between
them, wherever noise puts the planes. Scaling the part by `s` divides the threshold by
`s`. Returns 0 when the faces do not form two well separated classes (a part with no flat
face, e.g. a sphere), and infinity when the part is flat everywhere.

A user choosing `tau` by hand should take it well above the curvature noise on the
planes and well below the curvature `1/r` of the sharpest blend to be detected, e.g.
`0.3 / r`: a higher value ignores more noise but merges weakly curved blends into faces.

\tparam TriangleMesh a model of `FaceListGraph`
\param tm the mesh
\param np the named parameters of `detect_initial_regions()`: `face_curvature_map`, or the
          curvature parameters of `estimate_vertex_principal_curvatures()`
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
double default_flatness_threshold(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  internal::check_input_mesh(tm, vpm, "default_flatness_threshold");
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  return internal::otsu_flatness_threshold(internal::face_curvatures_of<internal::Face_k>(tm, np), internal::face_areas(tm, vpm, fim),
                                           internal::mean_edge_length(tm, vpm));
}

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Detects the initial regions `I_i` of the paper's §3.2: the connected components (faces
adjacent across an edge) of the flat faces, those with `|k_max| < tau`. Components of area
below `minimum_region_area` are noise, not faces of the part: their faces get `no_region`.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FaceRegionMap a model of `WritablePropertyMap` from faces to `std::size_t`

\param tm the triangle mesh
\param initial_region receives, for each face, the index of its initial region in
       `[0, n)`, or `no_region` for a face in none
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{face_curvature_map}
    \cgalParamDescription{the face curvatures, e.g. from `estimate_face_principal_curvatures()`}
    \cgalParamType{a model of `ReadablePropertyMap` from faces to `Principal_curvatures<GT>`}
    \cgalParamDefault{computed on the fly with the named parameters of `estimate_vertex_principal_curvatures()`}
  \cgalParamNEnd
  \cgalParamNBegin{flatness_threshold}
    \cgalParamDescription{`tau`: faces with `|k_max| < tau` are flat}
    \cgalParamType{`double`}
    \cgalParamDefault{`default_flatness_threshold(tm, np)`}
  \cgalParamNEnd
  \cgalParamNBegin{minimum_region_area}
    \cgalParamDescription{flat components of smaller area are noise and form no region}
    \cgalParamType{`double`}
    \cgalParamDefault{25 times the squared mean edge length (about 60 triangles)}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_point_map, face_index_map}
    \cgalParamDescription{as in `estimate_vertex_principal_curvatures()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number `n` of initial regions
\throws Invalid_input for a mesh that is empty, not triangulated or has non-finite coordinates
*/
template <class TriangleMesh, class FaceRegionMap, class NamedParameters = parameters::Default_named_parameters>
std::size_t detect_initial_regions(const TriangleMesh& tm, FaceRegionMap initial_region,
                                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const internal::Flat_parts flat = internal::flat_parts(tm, vpm, fim, np, "detect_initial_regions");
  std::vector<std::size_t> label = flat.label;
  const std::size_t n = flat.count;
  for(auto f : faces(tm)) put(initial_region, f, label[get(fim, f)]);
  return n;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
