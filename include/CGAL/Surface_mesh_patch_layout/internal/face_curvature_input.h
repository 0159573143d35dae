// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FACE_CURVATURE_INPUT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FACE_CURVATURE_INPUT_H

#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The face curvatures a stage works on, in float, by face index: read from the caller's
// `face_curvature_map` when given, computed on the fly otherwise (with the curvature
// named parameters of `np`). `Value` is what the stage keeps of each face: the frame
// (`Stored_frame`, half the memory of the caller's map), or `Face_k` when it needs the
// curvatures only.
template <class Value = Stored_frame, class TriangleMesh, class NamedParameters>
std::vector<Value> face_curvatures_of(const TriangleMesh& tm, const NamedParameters& np)
{
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;

  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::vector<Value> frames = large_array<Value>(num_faces(tm));
  if constexpr(!is_default_parameter<NamedParameters, internal_np::face_curvature_map_t>::value)
  {
    const auto fcm = get_parameter(np, internal_np::face_curvature_map);
    parallel_for_each_in<Concurrency_tag_of<NamedParameters>>(faces(tm), [&](const auto f) {
      frames[get(fim, f)] = Stored_frame(to_principal_frame(get(fcm, f)));
    });
  }
  else
  {
    std::vector<Stored_frame> computed = large_array<Stored_frame>(num_faces(tm));
    estimate_face_principal_curvatures(tm, Stored_frame_map<GT, std::decay_t<decltype(fim)>>{&computed, fim}, np);
    if constexpr(std::is_same<Value, Stored_frame>::value) frames.swap(computed);
    else std::copy(computed.begin(), computed.end(), frames.begin());
  }
  for(const Value& c : frames)
    if(!std::isfinite(c.k_max) || !std::isfinite(c.k_min))
      throw Invalid_input("feature graph: a face curvature is not finite");
  return frames;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
