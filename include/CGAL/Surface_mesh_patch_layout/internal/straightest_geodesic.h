// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Straightest geodesics on a triangle mesh (Polthier and Schmies, the paper's [19]):
// a ray that keeps its angle to an edge it crosses (the two triangles unfolded into a
// plane) and that, through a vertex, leaves with half of the total angle around the
// vertex on either side.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_STRAIGHTEST_GEODESIC_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_STRAIGHTEST_GEODESIC_H

#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

template <class TriangleMesh, class VertexPointMap, class FT>
class Straightest_geodesic
{
public:
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;

  // A point of the path: where it is, and the length walked to get there.
  struct Path_point
  {
    Face_location location;
    Vec3 point;
    double length;
  };

  struct Path
  {
    std::vector<Path_point> points; // the start, every edge or vertex crossing, the end
    bool hit_border = false;        // stopped on the mesh border
  };

  Straightest_geodesic(const TriangleMesh& tm, VertexPointMap vpm) : tm_(tm), geometry_(tm, vpm) {}

  Vec3 point(vertex_descriptor v) const { return geometry_.point(v); }
  Vec3 point(const Face_location& l) const { return geometry_.point(l); }
  // the corners of f in the order of the barycentric coordinates of a Face_location
  std::array<vertex_descriptor, 3> corners(face_descriptor f) const { return geometry_.corners(f); }
  Vec3 face_normal(face_descriptor f) const { return geometry_.normal(f); }

  // Walks from `start` along the direction `dir` (projected into the tangent plane of
  // the start face) for at most `max_length`. `keep_going(face)` is asked on entering
  // each face; the walk stops at the entry point of the first face for which it is false.
  template <class KeepGoing>
  Path walk(const Face_location& start, const Vec3& dir, double max_length, const KeepGoing& keep_going) const
  {
    Path path;
    face_descriptor f = start.first;
    std::array<double, 3> bary = {CGAL::to_double(start.second[0]), CGAL::to_double(start.second[1]),
                                  CGAL::to_double(start.second[2])};
    Vec3 n = face_normal(f);
    Vec3 d = normalized(tangential(dir, n));
    double walked = 0;
    path.points.push_back({start, point(start), 0.});
    if(squared_norm(d) == 0 || !(max_length > 0)) return path;

    const std::size_t max_faces = 4 * num_faces(tm_) + 16; // a guard; a walk never needs that many
    for(std::size_t iteration = 0; iteration < max_faces; ++iteration)
    {
      const auto c = corners(f);
      const Vec3 P[3] = {point(c[0]), point(c[1]), point(c[2])};
      const double twice_area = norm(cross(P[1] - P[0], P[2] - P[0]));
      if(twice_area <= 0) break; // degenerate face: cannot continue
      // barycentric rates along d: dlambda_k/dt = ((P[k+2] - P[k+1]) x d) . n / (2A)
      double rate[3];
      for(int k = 0; k < 3; ++k)
        rate[k] = dot(cross(P[(k + 2) % 3] - P[(k + 1) % 3], d), n) / twice_area;
      // first coordinate to reach zero
      double t_exit = std::numeric_limits<double>::infinity();
      int k_exit = -1;
      for(int k = 0; k < 3; ++k)
        if(rate[k] < -1e-15)
        {
          const double t = -bary[k] / rate[k];
          if(t < t_exit) { t_exit = t; k_exit = k; }
        }
      const double remaining = max_length - walked;
      if(k_exit < 0 || t_exit >= remaining)
      {
        for(int k = 0; k < 3; ++k) bary[k] += rate[k] * remaining;
        path.points.push_back({make_location(f, bary), Vec3(), max_length});
        path.points.back().point = point(path.points.back().location);
        return path;
      }
      t_exit = std::max(0., t_exit);
      for(int k = 0; k < 3; ++k) bary[k] += rate[k] * t_exit;
      bary[k_exit] = 0;
      walked += t_exit;

      // through a vertex if another coordinate is (numerically) zero too
      int k_vertex = -1;
      for(int k = 0; k < 3; ++k)
        if(k != k_exit && bary[k] < 1e-9) k_vertex = 3 - k - k_exit; // the corner that carries the weight
      if(k_vertex >= 0)
      {
        // Through a vertex; if the way out runs along an edge, along it to the next vertex.
        vertex_descriptor v = c[k_vertex];
        face_descriptor in = f;
        Vec3 d_in = d;
        for(;;)
        {
          path.points.push_back({vertex_location(in, corner_index(in, v)), point(v), walked});
          face_descriptor g;
          Vec3 d_out;
          vertex_descriptor along_edge_to;
          const int how = leave_vertex(v, in, d_in, g, d_out, along_edge_to);
          if(how == 0) { path.hit_border = true; return path; }
          if(!keep_going(g)) { path.points.back().location = vertex_location(g, corner_index(g, v)); return path; }
          if(how == 1)
          {
            f = g;
            n = face_normal(f);
            d = normalized(tangential(d_out, n));
            bary = {0., 0., 0.};
            bary[corner_index(f, v)] = 1.;
            break;
          }
          // along the edge (v, along_edge_to), inside face g
          const double L = distance(point(v), point(along_edge_to));
          if(walked + L >= max_length)
          {
            const double t = (max_length - walked) / L;
            std::array<double, 3> b = {0., 0., 0.};
            b[corner_index(g, v)] = 1 - t;
            b[corner_index(g, along_edge_to)] = t;
            path.points.push_back({make_location(g, b), Vec3(), max_length});
            path.points.back().point = point(path.points.back().location);
            return path;
          }
          walked += L;
          d_in = normalized(point(along_edge_to) - point(v));
          v = along_edge_to;
          in = g;
        }
        continue;
      }

      // across the edge opposite corner k_exit
      const halfedge_descriptor h = halfedge_opposite_corner(f, k_exit);
      const face_descriptor g = face(opposite(h, tm_), tm_);
      path.points.push_back({make_location(f, bary), Vec3(), walked});
      path.points.back().point = point(path.points.back().location);
      if(g == Graph_traits::null_face()) { path.hit_border = true; return path; }
      // unfold: keep the components of d along the edge and across it
      const Vec3 e = normalized(point(target(h, tm_)) - point(source(h, tm_)));
      const Vec3 m_f = cross(n, e); // into f, across the edge
      const Vec3 n_g = face_normal(g);
      const Vec3 m_g = cross(n_g, -e); // into g, across the edge
      const double along = dot(d, e), across = dot(d, m_f); // across < 0: leaving f
      d = normalized(e * along + m_g * (-across));
      // the crossing point in g's barycentric coordinates
      std::array<double, 3> in_g = {0., 0., 0.};
      for(int k = 0; k < 3; ++k)
        if(k != k_exit) in_g[corner_index(g, c[k])] = bary[k];
      if(!keep_going(g))
      {
        path.points.back().location = make_location(g, in_g);
        return path;
      }
      f = g;
      n = n_g;
      bary = in_g;
    }
    return path;
  }

private:
  Face_location make_location(face_descriptor f, const std::array<double, 3>& b) const
  {
    // clamp rounding and renormalize so that the location stays in its face
    double s = 0;
    std::array<double, 3> c;
    for(int k = 0; k < 3; ++k) { c[k] = std::max(0., b[k]); s += c[k]; }
    Face_location l;
    l.first = f;
    for(int k = 0; k < 3; ++k) l.second[k] = FT(s > 0 ? c[k] / s : 1. / 3.);
    return l;
  }

  Face_location vertex_location(face_descriptor f, int k) const
  {
    std::array<double, 3> b = {0., 0., 0.};
    b[k] = 1.;
    return make_location(f, b);
  }

  int corner_index(face_descriptor f, vertex_descriptor v) const
  {
    const auto c = corners(f);
    return c[0] == v ? 0 : (c[1] == v ? 1 : 2);
  }

  // The halfedge of f opposite its corner k (barycentric order).
  halfedge_descriptor halfedge_opposite_corner(face_descriptor f, int k) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    return k == 0 ? next(h, tm_) : (k == 1 ? next(next(h, tm_), tm_) : h);
  }

  double corner_angle(halfedge_descriptor h) const // at target(h), in face(h)
  {
    const Vec3 v = point(target(h, tm_));
    const Vec3 a = normalized(point(source(h, tm_)) - v), b = normalized(point(target(next(h, tm_), tm_)) - v);
    return std::acos(std::max(-1., std::min(1., dot(a, b))));
  }

  // `u` turned by `angle` in the plane of normal `n`, towards `towards`.
  static Vec3 turn(const Vec3& u, const Vec3& n, double angle, const Vec3& towards)
  {
    Vec3 perp = cross(n, u);
    if(dot(perp, towards) < 0) perp = -perp;
    return normalized(u * std::cos(angle) + perp * std::sin(angle));
  }

  // Through vertex v, arriving in face f along d: the outgoing face and direction that
  // leave half of the total angle around v on either side of the path ([19]). The angle
  // is counted from the incoming ray, through f's corner at v and the faces after it.
  // Returns 0 on a border vertex (the total angle is not a full turn), 1 for a direction
  // into the interior of face `g_out`, 2 for a direction along an edge of `g_out`, from v
  // to `along_edge_to`.
  int leave_vertex(vertex_descriptor v, face_descriptor f, const Vec3& d, face_descriptor& g_out, Vec3& d_out,
                   vertex_descriptor& along_edge_to) const
  {
    if(CGAL::is_border(v, tm_)) return 0;
    halfedge_descriptor h = halfedge(f, tm_);
    while(target(h, tm_) != v) h = next(h, tm_);
    double total = 0;
    for(halfedge_descriptor g : halfedges_around_target(h, tm_)) total += corner_angle(g);
    const Vec3 pv = point(v);
    const Vec3 back = normalized(-d);
    const double tolerance = 1e-9;
    // in f: from the incoming ray (pointing back into f) to its edge (v, target(next(h)))
    const vertex_descriptor x_f = target(next(h, tm_), tm_);
    const Vec3 edge_f = normalized(point(x_f) - pv);
    const double in_f = std::acos(std::max(-1., std::min(1., dot(back, edge_f))));
    double need = 0.5 * total;
    if(need < in_f - tolerance)
    {
      g_out = f;
      d_out = turn(back, face_normal(f), need, edge_f);
      return 1;
    }
    need -= in_f;
    if(need <= tolerance) { g_out = f; along_edge_to = x_f; d_out = edge_f; return 2; }
    // then the faces around v, each entered through its edge (v, source(k))
    halfedge_descriptor k = h;
    const std::size_t valence = halfedges_around_target(h, tm_).size();
    for(std::size_t step = 0; step < valence; ++step)
    {
      k = opposite(next(k, tm_), tm_); // ends at v, in the next face around v
      const face_descriptor F = face(k, tm_);
      if(F == Graph_traits::null_face()) return 0;
      const double a = corner_angle(k);
      if(need < a - tolerance || step + 1 == valence)
      {
        const Vec3 e0 = normalized(point(source(k, tm_)) - pv);
        const Vec3 e1 = normalized(point(target(next(k, tm_), tm_)) - pv);
        d_out = turn(e0, face_normal(F), std::max(0., std::min(a, need)), e1);
        g_out = F;
        return 1;
      }
      need -= a;
      if(need <= tolerance) { g_out = F; along_edge_to = target(next(k, tm_), tm_); d_out = normalized(point(along_edge_to) - pv); return 2; }
    }
    return 0;
  }

  const TriangleMesh& tm_;
  Face_geometry<TriangleMesh, VertexPointMap> geometry_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
