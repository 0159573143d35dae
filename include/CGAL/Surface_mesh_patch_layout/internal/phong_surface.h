// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smooth surface a coarse tessellation stands for, as Phong tessellation (Boubekeur
// and Alexa, "Phong Tessellation", SIGGRAPH Asia 2008) over its triangles with a normal
// per corner, and the same construction along its creases with a tangent per vertex.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PHONG_SURFACE_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PHONG_SURFACE_H

#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Union_find.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The shape factor of the tessellation: with 1/2, a point halfway along a chord of a
// circle lands on the circle up to the fourth order in the chord's angle (1 overshoots
// by as much as the chord falls short).
constexpr double phong_shape_factor = 0.5;
// Degrees: faces whose normals differ by less than this are one plane of the tessellation.
constexpr double tessellation_plane_angle = 0.5;
// A plane of the tessellation whose area is this many times that of every other one
// around a vertex gives the vertex its normal on its side of the creases: a plane tangent
// to a curved face along the curve where they meet (a fillet's tangency line) keeps its
// own normal there.
constexpr double dominant_plane_ratio = 4;

// The normals of the corners of a tessellation's faces, by halfedge index (the corner at
// the target of the halfedge, in its face), and the tangents of its creases at their
// vertices. Around a vertex, the faces between two creases (or all its faces) share a
// normal: the normal of a plane of the tessellation there that dominates by area, or else
// the mean of the face normals weighted by their angles at the vertex. Along a chain of
// creases, a vertex where exactly two creases meet within `straight_angle` of a straight
// line has the tangent of the chain; any other has none (a corner).
template <class TriangleMesh, class VertexPointMap, class HalfedgeIndexMap, class IsCrease>
class Phong_surface
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;

public:
  Phong_surface(const TriangleMesh& tm, VertexPointMap vpm, HalfedgeIndexMap him, const IsCrease& is_crease,
                double straight_angle)
    : tm_(tm), geometry_(tm, vpm), him_(him), is_crease_(is_crease)
  {
    corner_normal_.assign(num_halfedges(tm), Vec3());
    crease_tangent_.assign(num_halfedges(tm), Vec3());
    // the planes of the tessellation (faces joined across nearly flat edges, by the index
    // of one of their faces) and their areas
    const auto fim = CGAL::get_initialized_face_index_map(tm);
    std::vector<std::size_t> plane_of(num_faces(tm));
    std::vector<double> plane_area(num_faces(tm), 0.);
    {
      CGAL::Union_find<std::size_t> planes;
      std::vector<typename CGAL::Union_find<std::size_t>::handle> handle(num_faces(tm));
      for(face_descriptor f : faces(tm)) handle[get(fim, f)] = planes.make_set(get(fim, f));
      const double flat = std::cos(tessellation_plane_angle * M_PI / 180);
      for(face_descriptor f : faces(tm))
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
        {
          const face_descriptor g = face(opposite(h, tm), tm);
          if(g != Graph_traits::null_face() && !is_crease_(h) && dot(geometry_.normal(f), geometry_.normal(g)) > flat)
            planes.unify_sets(handle[get(fim, f)], handle[get(fim, g)]);
        }
      for(face_descriptor f : faces(tm))
      {
        const std::size_t p = *planes.find(handle[get(fim, f)]);
        plane_of[get(fim, f)] = p;
        plane_area[p] += area(f);
      }
    }
    auto plane = [&](face_descriptor f) { return plane_of[get(fim, f)]; };

    for(vertex_descriptor v : vertices(tm))
    {
      // the corners at v, in order around it, starting after a crease if there is one
      halfedge_descriptor start = halfedge(v, tm);
      for(halfedge_descriptor h : halfedges_around_target(halfedge(v, tm), tm))
        if(is_crease_(h) || face(h, tm) == Graph_traits::null_face()) { start = h; break; }
      std::vector<halfedge_descriptor> sector;
      auto close_sector = [&]() {
        if(sector.empty()) return;
        Vec3 mean;
        std::size_t largest = plane(face(sector.front(), tm)), second_area_owner = std::size_t(-1);
        for(halfedge_descriptor h : sector)
        {
          const face_descriptor f = face(h, tm);
          mean += geometry_.normal(f) * corner_angle(h);
          if(plane_area[plane(f)] > plane_area[largest]) largest = plane(f);
        }
        double second = 0;
        for(halfedge_descriptor h : sector)
          if(plane(face(h, tm)) != largest && plane_area[plane(face(h, tm))] > second)
          { second = plane_area[plane(face(h, tm))]; second_area_owner = plane(face(h, tm)); }
        Vec3 n = normalized(mean);
        if(second_area_owner == std::size_t(-1) || plane_area[largest] >= dominant_plane_ratio * second)
          for(halfedge_descriptor h : sector)
            if(plane(face(h, tm)) == largest) { n = geometry_.normal(face(h, tm)); break; }
        for(halfedge_descriptor h : sector) corner_normal_[get(him_, h)] = n;
        sector.clear();
      };
      // around v from `start`: halfedges h with target v; the face of h has a corner at v
      halfedge_descriptor h = start;
      do
      {
        const halfedge_descriptor next_h = opposite(next(h, tm), tm); // the next halfedge into v
        if(face(h, tm) != Graph_traits::null_face()) sector.push_back(h);
        // the edge between face(h) and the next face is next(h)'s edge
        if(is_crease_(next(h, tm)) || face(h, tm) == Graph_traits::null_face()) close_sector();
        h = next_h;
      } while(h != start);
      close_sector();

      // the tangent of a chain of two creases through v
      std::vector<halfedge_descriptor> creases; // halfedges from v along a crease
      for(halfedge_descriptor g : halfedges_around_target(halfedge(v, tm), tm))
        if(is_crease_(g)) creases.push_back(opposite(g, tm));
      if(creases.size() == 2)
      {
        const Vec3 p = geometry_.point(v);
        const Vec3 a = normalized(geometry_.point(target(creases[0], tm)) - p),
                   b = normalized(geometry_.point(target(creases[1], tm)) - p);
        if(dot(a, b) < -std::cos(straight_angle * M_PI / 180))
        {
          const Vec3 t = normalized(a - b); // along the chain towards creases[0]
          crease_tangent_[get(him_, creases[0])] = t;
          crease_tangent_[get(him_, creases[1])] = -t;
        }
      }
    }
  }

  // The point of the smooth surface over the point of face f at barycentric weights w
  // (of the corners source(h), target(h), target(next(h)) with h = halfedge(f)).
  Vec3 surface_point(face_descriptor f, const std::array<double, 3>& w) const
  {
    const halfedge_descriptor h0 = halfedge(f, tm_);
    const std::array<halfedge_descriptor, 3> corner = {prev(h0, tm_), h0, next(h0, tm_)}; // targets: the 3 corners
    Vec3 p;
    for(int k = 0; k < 3; ++k) p += geometry_.point(target(corner[k], tm_)) * w[k];
    Vec3 q;
    for(int k = 0; k < 3; ++k)
    {
      const Vec3 c = geometry_.point(target(corner[k], tm_)), n = corner_normal_[get(him_, corner[k])];
      q += (p - n * dot(p - c, n)) * w[k];
    }
    return p * (1 - phong_shape_factor) + q * phong_shape_factor;
  }

  // The point of the smooth crease over the point (1 - u) source(h) + u target(h) of the
  // crease edge of h.
  Vec3 crease_point(halfedge_descriptor h, double u) const
  {
    const Vec3 a = geometry_.point(source(h, tm_)), b = geometry_.point(target(h, tm_));
    const Vec3 p = a * (1 - u) + b * u;
    const Vec3 along = normalized(b - a);
    Vec3 ta = crease_tangent_[get(him_, h)], tb = -crease_tangent_[get(him_, opposite(h, tm_))];
    if(squared_norm(ta) == 0) ta = along;
    if(squared_norm(tb) == 0) tb = along;
    const Vec3 q = (a + ta * dot(p - a, ta)) * (1 - u) + (b + tb * dot(p - b, tb)) * u;
    return p * (1 - phong_shape_factor) + q * phong_shape_factor;
  }

private:
  double area(face_descriptor f) const
  {
    const auto c = geometry_.corners(f);
    return 0.5 * norm(cross(geometry_.point(c[1]) - geometry_.point(c[0]), geometry_.point(c[2]) - geometry_.point(c[0])));
  }
  double corner_angle(halfedge_descriptor h) const // at target(h), in face(h)
  {
    const Vec3 p = geometry_.point(target(h, tm_));
    const Vec3 a = normalized(geometry_.point(source(h, tm_)) - p), b = normalized(geometry_.point(target(next(h, tm_), tm_)) - p);
    return std::acos((std::max)(-1., (std::min)(1., dot(a, b))));
  }

  const TriangleMesh& tm_;
  Face_geometry<TriangleMesh, VertexPointMap> geometry_;
  HalfedgeIndexMap him_;
  const IsCrease& is_crease_;
  std::vector<Vec3> corner_normal_;    // by halfedge index
  std::vector<Vec3> crease_tangent_;   // by halfedge index: at source(h), along the chain, if h is on one
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
