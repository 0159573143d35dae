// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FACE_GEOMETRY_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FACE_GEOMETRY_H

#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Polygon_mesh_processing/locate.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Points, corners and normals of the faces of a triangle mesh, and of face locations, in
// double precision. The corners are in the order of the barycentric coordinates of a
// `Face_location`: source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f))).
template <class TriangleMesh, class VertexPointMap>
class Face_geometry
{
public:
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

  Face_geometry(const TriangleMesh& tm, VertexPointMap vpm) : tm_(tm), vpm_(vpm) {}

  Vec3 point(vertex_descriptor v) const { return Vec3::from(get(vpm_, v)); }

  std::array<vertex_descriptor, 3> corners(face_descriptor f) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    return {source(h, tm_), target(h, tm_), target(next(h, tm_), tm_)};
  }

  template <class FT>
  Vec3 point(const CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>& l) const
  {
    const auto c = corners(l.first);
    return point(c[0]) * CGAL::to_double(l.second[0]) + point(c[1]) * CGAL::to_double(l.second[1]) +
           point(c[2]) * CGAL::to_double(l.second[2]);
  }

  Vec3 centroid(face_descriptor f) const
  {
    const auto c = corners(f);
    return (point(c[0]) + point(c[1]) + point(c[2])) / 3.;
  }

  Vec3 normal(face_descriptor f) const // unit
  {
    const auto c = corners(f);
    return normalized(cross(point(c[1]) - point(c[0]), point(c[2]) - point(c[0])));
  }

  // whether the point of `l` lies in the closure of face f (its own face, or a face that
  // shares the vertex or the edge it lies on)
  template <class FT>
  bool contains(face_descriptor f, const CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>& l) const
  {
    if(l.first == f) return true;
    const auto cf = corners(f), cl = corners(l.first);
    for(int k = 0; k < 3; ++k)
      if(CGAL::to_double(l.second[k]) > 1e-12 && cl[k] != cf[0] && cl[k] != cf[1] && cl[k] != cf[2]) return false;
    return true;
  }

  const TriangleMesh& mesh() const { return tm_; }
  VertexPointMap vertex_point_map() const { return vpm_; }

private:
  const TriangleMesh& tm_;
  VertexPointMap vpm_;
};

// `value(a, b, c)` of the corners of every face, by face index.
template <class T, class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexPointMap, class FaceIndexMap,
          class Value>
std::vector<T> per_face(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const Value& value)
{
  std::vector<T> out = large_array<T>(num_faces(tm));
  parallel_for_each_in<ConcurrencyTag>(faces(tm), [&](const auto f) {
    const auto h = halfedge(f, tm);
    out[get(fim, f)] = value(Vec3::from(get(vpm, source(h, tm))), Vec3::from(get(vpm, target(h, tm))),
                             Vec3::from(get(vpm, target(next(h, tm), tm))));
  });
  return out;
}

// The area and the centroid of every face, in float (per-face arrays of large meshes).
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexPointMap, class FaceIndexMap>
std::vector<float> face_areas(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim)
{
  return per_face<float, ConcurrencyTag>(tm, vpm, fim, [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return float(0.5 * norm(cross(b - a, c - a)));
  });
}

template <class TriangleMesh, class VertexPointMap, class FaceIndexMap>
std::vector<Vec3f> face_centroids(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim)
{
  return per_face<Vec3f>(tm, vpm, fim, [](const Vec3& a, const Vec3& b, const Vec3& c) {
    return Vec3f((a + b + c) / 3.);
  });
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
