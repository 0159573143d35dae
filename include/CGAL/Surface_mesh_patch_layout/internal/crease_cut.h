// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh cut open along its creases. Every stage that walks over the surface (the
// curvature diffusion, the rays, the geodesics, the plane cuts, the searches for flat
// vertices) then stops at a crease as it stops at the mesh border, without a test of its
// own: a crease of the part is a border of the cut mesh.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CREASE_CUT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CREASE_CUT_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Union_find.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The cut mesh of `tm`: face i of `mesh` is the face of index i of `tm`, with the same
// corners in the same order (its barycentric coordinates are those of `tm`); a vertex of
// `tm` on a crease has one copy per side of it (more where creases meet).
template <class TriangleMesh>
struct Crease_cut
{
  typedef boost::graph_traits<TriangleMesh> Input_traits;
  typedef typename Input_traits::vertex_descriptor input_vertex;
  typedef typename Input_traits::halfedge_descriptor input_halfedge;
  typedef typename Input_traits::face_descriptor input_face;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;
  typedef typename Mesh::Face_index face_descriptor;

  Mesh mesh;
  std::vector<input_vertex> input_vertex_of; // by vertex of `mesh`
  std::vector<input_face> input_face_of;     // by face of `mesh`
  // by face of `mesh` and corner (0: halfedge(f), 1: next, 2: next of next): the input halfedge
  std::vector<std::array<input_halfedge, 3>> input_halfedges_of;

  // The input halfedge of halfedge h of the cut mesh: on a crease, the border halfedge
  // of one side is the input halfedge of the face on the other side.
  input_halfedge input_halfedge_of(halfedge_descriptor h, const TriangleMesh& tm) const
  {
    if(mesh.is_border(h))
      return opposite(input_halfedge_of(mesh.opposite(h), tm), tm);
    const face_descriptor f = mesh.face(h);
    const halfedge_descriptor h0 = mesh.halfedge(f);
    const int k = h == h0 ? 0 : (h == mesh.next(h0) ? 1 : 2);
    return input_halfedges_of[std::size_t(f)][k];
  }
};

// Cuts `tm` open along the mesh edges whose halfedge `is_crease` holds. `fim`: the face
// indices, from 0.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class IsCrease>
Crease_cut<TriangleMesh> cut_along_creases(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const IsCrease& is_crease)
{
  typedef Crease_cut<TriangleMesh> Cut;
  typedef typename Cut::input_halfedge input_halfedge;
  typedef typename Cut::input_face input_face;
  typedef CGAL::Union_find<std::size_t> Corners;
  Cut cut;
  const std::size_t n = num_faces(tm);
  cut.input_face_of.resize(n);
  cut.input_halfedges_of.resize(n);
  for(input_face f : faces(tm))
  {
    const std::size_t i = get(fim, f);
    cut.input_face_of[i] = f;
    const input_halfedge h = halfedge(f, tm);
    cut.input_halfedges_of[i] = {h, next(h, tm), next(next(h, tm), tm)};
  }
  // the corner (face i, k) stands for the target of input_halfedges_of[i][k] in face i;
  // corners around a vertex joined across an edge that is not a crease are one vertex
  Corners corners;
  std::vector<typename Corners::handle> handle;
  handle.reserve(3 * n);
  for(std::size_t c = 0; c < 3 * n; ++c) handle.push_back(corners.make_set(c));
  auto corner_of = [&](input_halfedge h) { // the corner at the target of h, in face(h)
    const std::size_t i = get(fim, face(h, tm));
    const auto& hs = cut.input_halfedges_of[i];
    return 3 * i + (h == hs[0] ? 0 : (h == hs[1] ? 1 : 2));
  };
  for(std::size_t i = 0; i < n; ++i)
    for(int k = 0; k < 3; ++k)
    {
      const input_halfedge h = cut.input_halfedges_of[i][k];
      // the corner before this one around target(h): across the edge of next(h)
      const input_halfedge across = opposite(next(h, tm), tm);
      if(is_border(across, tm) || is_crease(across)) continue;
      corners.unify_sets(handle[3 * i + k], handle[corner_of(across)]);
    }
  std::vector<std::size_t> vertex_of_corner(3 * n, std::size_t(-1));
  cut.mesh.reserve(typename Cut::Mesh::size_type(num_vertices(tm)), typename Cut::Mesh::size_type(num_edges(tm)),
                   typename Cut::Mesh::size_type(n));
  for(std::size_t i = 0; i < n; ++i)
  {
    std::array<typename Cut::vertex_descriptor, 3> vs;
    for(int k = 0; k < 3; ++k)
    {
      std::size_t& v = vertex_of_corner[*corners.find(handle[3 * i + k])];
      if(v == std::size_t(-1))
      {
        const auto input = target(cut.input_halfedges_of[i][k], tm);
        const Vec3 p = Vec3::from(get(vpm, input));
        v = std::size_t(cut.mesh.add_vertex(typename Cut::Kernel::Point_3(p.x, p.y, p.z)));
        cut.input_vertex_of.push_back(input);
      }
      vs[k] = typename Cut::vertex_descriptor(typename Cut::Mesh::size_type(v));
    }
    const auto f = cut.mesh.add_face(vs[0], vs[1], vs[2]);
    if(f == Cut::Mesh::null_face() || std::size_t(f) != i)
      throw Invalid_input("creases: the mesh cut along its creases is not a valid surface");
    // halfedge(f) ends at vs[0], as in the input, so that the barycentric coordinates agree
    for(auto h : halfedges_around_face(cut.mesh.halfedge(f), cut.mesh))
      if(cut.mesh.target(h) == vs[0]) { cut.mesh.set_halfedge(f, h); break; }
  }
  return cut;
}

// A location on the cut mesh as a location on the input (the same face and coordinates).
template <class TriangleMesh, class FT>
CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>
input_location(const Crease_cut<TriangleMesh>& cut,
               const CGAL::Polygon_mesh_processing::Face_location<typename Crease_cut<TriangleMesh>::Mesh, FT>& l)
{
  return {cut.input_face_of[std::size_t(l.first)], l.second};
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
