// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INPUT_CHECKS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INPUT_CHECKS_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <string>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Throws `Invalid_input` unless `tm` is a non-empty triangle mesh with finite coordinates.
// `where` names the calling function in the message.
template <class TriangleMesh, class VertexPointMap>
void check_input_mesh(const TriangleMesh& tm, VertexPointMap vpm, const char* where)
{
  if(faces(tm).empty())
    throw Invalid_input(std::string(where) + ": the mesh has no faces");
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input(std::string(where) + ": the mesh is not a triangle mesh (triangulate it first)");
  for(auto v : vertices(tm))
    if(!is_finite(Vec3::from(get(vpm, v))))
      throw Invalid_input(std::string(where) + ": the mesh has a vertex with a non-finite coordinate");
}

// Mean length of the edges of `tm`: the package's unit of length for scale-aware defaults.
template <class TriangleMesh, class VertexPointMap>
double mean_edge_length(const TriangleMesh& tm, VertexPointMap vpm)
{
  double sum = 0;
  std::size_t n = 0;
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    sum += distance(Vec3::from(get(vpm, source(h, tm))), Vec3::from(get(vpm, target(h, tm))));
    ++n;
  }
  return n > 0 ? sum / double(n) : 0.;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
