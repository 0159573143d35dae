// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PRINCIPAL_DIRECTION_FIELD_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PRINCIPAL_DIRECTION_FIELD_H

#include <CGAL/Surface_mesh_patch_layout/internal/lazy_vertex_values.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The principal directions at a point of the surface.
struct Direction_sample
{
  Vec3 d_min, d_max, normal;
  double cylindricity = 0; // |k_max| - |k_min|: large on fillets, small on spheres and saddles
  double reliability = 0;  // (cylindricity / |k_max|)^2 in [0, 1]: 1 on cylinders, 0 on spheres
};

// The field of principal directions as a continuous function on the surface: each
// vertex holds the sign-free tensor sum_f area (d_min d_min^T - d_max d_max^T) of its
// faces (d and -d give the same tensor, so no sign needs choosing), and a point in a
// face interpolates its vertices' tensors barycentrically; its eigenvector of largest
// eigenvalue in the tangent plane is d_min. A face-constant field would make the
// alignment energy jump whenever a curve vertex crosses an edge.
//
// The smoothing reads the field only near the feature curves, a small part of the mesh:
// each vertex's entry is computed from its own faces the first time it is read.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class FaceIndexMap>
class Principal_direction_field
{
public:
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

  Principal_direction_field(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                            std::vector<Stored_frame> face_curvature)
    : tm_(tm), vpm_(vpm), vim_(vim), fim_(fim), face_curvature_(std::move(face_curvature)), vertex_(num_vertices(tm))
  {}

  template <class FT>
  Direction_sample at(const CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>& loc) const
  {
    const halfedge_descriptor h = halfedge(loc.first, tm_);
    const vertex_descriptor corner[3] = {source(h, tm_), target(h, tm_), target(next(h, tm_), tm_)};
    Sym3 T;
    Vec3 n;
    double curvature = 0;
    Direction_sample s;
    for(int k = 0; k < 3; ++k)
    {
      const double w = CGAL::to_double(loc.second[k]);
      const Vertex x = vertex(corner[k]);
      Sym3 t;
      t.xx = x.tensor[0]; t.xy = x.tensor[1]; t.xz = x.tensor[2]; t.yy = x.tensor[3]; t.yz = x.tensor[4]; t.zz = x.tensor[5];
      T.add(t, w);
      n += Vec3(x.normal[0], x.normal[1], x.normal[2]) * w;
      s.cylindricity += w * x.cylindricity;
      curvature += w * x.curvature;
    }
    if(curvature > 0)
    {
      const double r = std::max(0., std::min(1., s.cylindricity / curvature));
      s.reliability = r * r;
    }
    s.normal = normalized(n);
    if(squared_norm(s.normal) == 0) s.normal = Vec3(0, 0, 1);
    // largest eigenvector of T in the tangent plane
    const Vec3 t1 = any_orthogonal(s.normal), t2 = cross(s.normal, t1);
    const Vec3 Tt1 = T.apply(t1), Tt2 = T.apply(t2);
    const double a = dot(t1, Tt1), b = dot(t1, Tt2), d = dot(t2, Tt2);
    const double theta = 0.5 * std::atan2(2 * b, a - d);
    s.d_min = t1 * std::cos(theta) + t2 * std::sin(theta);
    s.d_max = cross(s.normal, s.d_min);
    return s;
  }

private:
  // per vertex, in float (44 bytes): the area-weighted means over its faces of the
  // tensor, the cylindricity and |k_max|, and its unit normal
  struct Vertex
  {
    float tensor[6]; // xx, xy, xz, yy, yz, zz
    float normal[3];
    float cylindricity, curvature;
  };
  Vertex vertex(vertex_descriptor v) const { return vertex_.get(get(vim_, v), [&] { return compute(v); }); }

  Vertex compute(vertex_descriptor v) const
  {
    Sym3 t;
    Vec3 normal;
    double cylindricity = 0, curvature = 0, weight = 0;
    for(face_descriptor f : faces_around_target(halfedge(v, tm_), tm_))
    {
      if(f == boost::graph_traits<TriangleMesh>::null_face()) continue;
      const halfedge_descriptor h = halfedge(f, tm_);
      const Vec3 a = Vec3::from(get(vpm_, source(h, tm_))), b = Vec3::from(get(vpm_, target(h, tm_))),
                 c = Vec3::from(get(vpm_, target(next(h, tm_), tm_)));
      const Vec3 n = cross(b - a, c - a); // |n| = 2 area
      const double area = 0.5 * norm(n);
      const Principal_frame k = face_curvature_[get(fim_, f)].frame();
      t.add_outer(normalized(k.d_min), area);
      t.add_outer(normalized(k.d_max), -area);
      normal += n;
      cylindricity += area * (std::abs(k.k_max) - std::abs(k.k_min));
      curvature += area * std::abs(k.k_max);
      weight += area;
    }
    // stored as means over the faces of the vertex, with a unit normal
    const double w = weight > 0 ? 1 / weight : 1.;
    const Vec3 u = normalized(normal);
    Vertex x;
    const double tensor[6] = {t.xx, t.xy, t.xz, t.yy, t.yz, t.zz};
    for(int j = 0; j < 6; ++j) x.tensor[j] = float(tensor[j] * w);
    x.normal[0] = float(u.x); x.normal[1] = float(u.y); x.normal[2] = float(u.z);
    x.cylindricity = float(cylindricity * w);
    x.curvature = float(curvature * w);
    return x;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  FaceIndexMap fim_;
  std::vector<Stored_frame> face_curvature_;
  Lazy_vertex_values<Vertex> vertex_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
