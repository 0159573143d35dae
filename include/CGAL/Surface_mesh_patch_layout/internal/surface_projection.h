// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_SURFACE_PROJECTION_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_SURFACE_PROJECTION_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <array>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Closest points on a triangle mesh as `Face_location`s: one AABB tree for many queries.
// Queries are const and may run concurrently.
template <class TriangleMesh, class VertexPointMap, class GeomTraits>
class Surface_projection
{
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;

  Surface_projection(const TriangleMesh& tm, VertexPointMap vpm)
    : tm_(tm), vpm_(vpm), tree_(faces(tm).first, faces(tm).second, tm, vpm)
  {
    tree_.build();
    tree_.accelerate_distance_queries();
  }

  Face_location project(const Vec3& p) const
  {
    const Point_3 q(p.x, p.y, p.z);
    const auto hit = tree_.closest_point_and_primitive(q);
    return CGAL::Polygon_mesh_processing::locate_in_face(hit.first, hit.second, tm_,
                                                         CGAL::parameters::vertex_point_map(vpm_));
  }

  Face_location at_vertex(vertex_descriptor v) const
  {
    return CGAL::Polygon_mesh_processing::locate_vertex<FT>(v, tm_);
  }

  Vec3 point(const Face_location& loc) const
  {
    return Vec3::from(CGAL::Polygon_mesh_processing::construct_point(loc, tm_, CGAL::parameters::vertex_point_map(vpm_)));
  }

  const TriangleMesh& mesh() const { return tm_; }
  VertexPointMap vertex_point_map() const { return vpm_; }

private:
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VertexPointMap> Primitive;
  typedef CGAL::AABB_traits<GeomTraits, Primitive> Traits;

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  CGAL::AABB_tree<Traits> tree_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
