// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PRINCIPAL_DIRECTION_FIELD_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PRINCIPAL_DIRECTION_FIELD_H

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
template <class TriangleMesh, class VertexIndexMap>
class Principal_direction_field
{
public:
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  template <class VertexPointMap, class FaceIndexMap>
  Principal_direction_field(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, FaceIndexMap fim,
                            const std::vector<Stored_frame>& face_curvature)
    : tm_(tm), vim_(vim), vertex_(num_vertices(tm))
  {
    std::vector<float> weight(num_vertices(tm), 0.f);
    for(auto f : faces(tm))
    {
      const halfedge_descriptor h = halfedge(f, tm);
      const Vec3 a = Vec3::from(get(vpm, source(h, tm))), b = Vec3::from(get(vpm, target(h, tm))),
                 c = Vec3::from(get(vpm, target(next(h, tm), tm)));
      const Vec3 n = cross(b - a, c - a); // |n| = 2 area
      const double area = 0.5 * norm(n);
      const Principal_frame k = face_curvature[get(fim, f)].frame();
      const Vec3 d_min = normalized(k.d_min), d_max = normalized(k.d_max);
      Sym3 t;
      t.add_outer(d_min, area);
      t.add_outer(d_max, -area);
      for(auto v : vertices_around_face(h, tm))
      {
        const std::size_t i = get(vim, v);
        Vertex& x = vertex_[i];
        const double add[6] = {t.xx, t.xy, t.xz, t.yy, t.yz, t.zz};
        for(int j = 0; j < 6; ++j) x.tensor[j] += float(add[j]);
        x.normal = Vec3(x.normal) + n;
        x.cylindricity += float(area * (std::abs(k.k_max) - std::abs(k.k_min)));
        x.curvature += float(area * std::abs(k.k_max));
        weight[i] += float(area);
      }
    }
    // stored as means over the faces of each vertex, with a unit normal
    for(std::size_t i = 0; i < vertex_.size(); ++i)
    {
      Vertex& x = vertex_[i];
      x.normal = normalized(Vec3(x.normal));
      if(!(weight[i] > 0)) continue;
      for(float& c : x.tensor) c /= weight[i];
      x.cylindricity /= weight[i];
      x.curvature /= weight[i];
    }
  }

  template <class FT>
  Direction_sample at(const CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>& loc) const
  {
    const halfedge_descriptor h = halfedge(loc.first, tm_);
    const std::size_t i[3] = {get(vim_, source(h, tm_)), get(vim_, target(h, tm_)), get(vim_, target(next(h, tm_), tm_))};
    Sym3 T;
    Vec3 n;
    double curvature = 0;
    Direction_sample s;
    for(int k = 0; k < 3; ++k)
    {
      const double w = CGAL::to_double(loc.second[k]);
      const Vertex& x = vertex_[i[k]];
      Sym3 t;
      t.xx = x.tensor[0]; t.xy = x.tensor[1]; t.xz = x.tensor[2]; t.yy = x.tensor[3]; t.yz = x.tensor[4]; t.zz = x.tensor[5];
      T.add(t, w);
      n += Vec3(x.normal) * w;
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
    float tensor[6] = {0, 0, 0, 0, 0, 0}; // xx, xy, xz, yy, yz, zz
    Vec3f normal;
    float cylindricity = 0, curvature = 0;
  };
  const TriangleMesh& tm_;
  VertexIndexMap vim_;
  std::vector<Vertex> vertex_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
