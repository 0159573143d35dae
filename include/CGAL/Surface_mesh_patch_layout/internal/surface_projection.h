// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_SURFACE_PROJECTION_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_SURFACE_PROJECTION_H

#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR >= 1060000000 // CGAL 6 renamed the traits (the old header warns)
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_traits.h>
#endif
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The point of triangle (a, b, c) closest to p, as barycentric coordinates (Ericson,
// Real-Time Collision Detection, 5.1.5: by the Voronoi regions of corners and edges).
inline std::array<double, 3> closest_in_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if(d1 <= 0 && d2 <= 0) return {1, 0, 0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if(d3 >= 0 && d4 <= d3) return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0 && d1 >= 0 && d3 <= 0) { const double v = d1 / (d1 - d3); return {1 - v, v, 0}; }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if(d6 >= 0 && d5 <= d6) return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0 && d2 >= 0 && d6 <= 0) { const double w = d2 / (d2 - d6); return {1 - w, 0, w}; }
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) { const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6)); return {0, 1 - w, w}; }
  const double denom = va + vb + vc;
  if(!(denom > 0)) return {1, 0, 0}; // degenerate triangle
  const double v = vb / denom, w = vc / denom;
  return {1 - v - w, v, w};
}

// Closest points on a triangle mesh as `Face_location`s. Near a known face (a curve point
// moved by a small step, a point of a curve on the surface) a walk over adjacent faces
// finds them; anywhere else an AABB tree, built on the first such query. Queries are
// const and may run concurrently.
template <class TriangleMesh, class VertexPointMap, class GeomTraits>
class Surface_projection
{
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;

  Surface_projection(const TriangleMesh& tm, VertexPointMap vpm) : tm_(tm), vpm_(vpm), geometry_(tm, vpm)
  {
    double sum = 0;
    for(auto e : edges(tm)) sum += distance(geometry_.point(source(halfedge(e, tm), tm)), geometry_.point(target(halfedge(e, tm), tm)));
    near_ = 0.25 * sum / double(std::max<std::size_t>(1, num_edges(tm)));
  }

  // the closest point of the whole mesh
  Face_location project(const Vec3& p) const
  {
    std::call_once(tree_built_, [this] {
      tree_ = std::make_unique<Tree>(faces(tm_).first, faces(tm_).second, tm_, vpm_);
      tree_->build();
      tree_->accelerate_distance_queries();
    });
    const Point_3 q(p.x, p.y, p.z);
    const auto hit = tree_->closest_point_and_primitive(q);
    return CGAL::Polygon_mesh_processing::locate_in_face(hit.first, hit.second, tm_,
                                                         CGAL::parameters::vertex_point_map(vpm_));
  }

  // The closest point near face `hint`: from it, on to the adjacent face across the edge
  // or around the corner where the closest point lies while that brings it closer (a
  // local minimum of the distance, the global one for a point near that part of the
  // surface). The whole mesh if the walk goes on for long or ends farther than a quarter
  // of an edge length from p (a point beside a concave blend can have a local minimum on
  // the blend and its closest point on the face next to it).
  Face_location project(const Vec3& p, face_descriptor hint) const
  {
    face_descriptor f = hint;
    std::array<double, 3> w = weights(p, f);
    double best = squared_distance(p, at(f, w));
    for(int step = 0; step < max_walk; ++step)
    {
      face_descriptor next_f = Graph_traits::null_face();
      std::array<double, 3> next_w = w;
      auto consider = [&](face_descriptor g) {
        if(g == Graph_traits::null_face() || g == f) return;
        const std::array<double, 3> wg = weights(p, g);
        const double d = squared_distance(p, at(g, wg));
        if(d < best * (1 - 1e-12)) { best = d; next_f = g; next_w = wg; }
      };
      int zeros = 0;
      for(int k = 0; k < 3; ++k) if(w[k] <= 0) ++zeros;
      if(zeros == 0) break; // inside the face: the foot of the perpendicular
      halfedge_descriptor h = halfedge(f, tm_);
      for(int k = 0; k < 3; ++k, h = next(h, tm_))
      {
        // h runs from corner k to corner k + 1; the point is on it if the third weight is 0
        if(w[(k + 2) % 3] <= 0) consider(face(opposite(h, tm_), tm_));
        if(w[k] >= 1) for(face_descriptor g : faces_around_target(opposite(h, tm_), tm_)) consider(g);
      }
      if(next_f == Graph_traits::null_face()) break;
      f = next_f;
      w = next_w;
      if(step + 1 == max_walk) return project(p);
    }
    if(best > near_ * near_ && !search_ball(p, f, w, best)) return project(p);
    Face_location l;
    l.first = f;
    for(int k = 0; k < 3; ++k) l.second[k] = FT(w[k]);
    return l;
  }

  Vec3 point(const Face_location& loc) const { return geometry_.point(loc); }

private:
  // A walk that ends farther than `near_` from p may have stopped in a local minimum (a
  // point beside a concave blend: its closest point is on the face next to the blend), or
  // p is simply off the surface (a curve point on a coarsely meshed blend). A closer
  // point lies within the distance d of the end of the walk from p, and next to it on the
  // surface: the faces connected to the end within 2 d + an edge length of p are searched
  // (a few dozen). False, for the AABB tree instead, if there are too many.
  bool search_ball(const Vec3& p, face_descriptor& f, std::array<double, 3>& w, double& best) const
  {
    const double reach = 2 * std::sqrt(best) + 4 * near_, radius2 = reach * reach;
    std::vector<face_descriptor> stack(1, f), seen(1, f);
    while(!stack.empty())
    {
      const face_descriptor g = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(g, tm_), tm_))
        for(face_descriptor n : faces_around_target(h, tm_))
        {
          if(n == Graph_traits::null_face() || std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
          seen.push_back(n);
          if(seen.size() > max_ball_faces) return false;
          const std::array<double, 3> wn = weights(p, n);
          const double d = squared_distance(p, at(n, wn));
          if(d > radius2) continue; // too far from p: not a way on
          stack.push_back(n);
          if(d < best) { best = d; f = n; w = wn; }
        }
    }
    return true;
  }

  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VertexPointMap> Primitive;
#if CGAL_VERSION_NR >= 1060000000
  typedef CGAL::AABB_traits_3<GeomTraits, Primitive> Traits;
#else
  typedef CGAL::AABB_traits<GeomTraits, Primitive> Traits;
#endif
  typedef CGAL::AABB_tree<Traits> Tree;
  static constexpr int max_walk = 64;
  static constexpr std::size_t max_ball_faces = 256;

  std::array<double, 3> weights(const Vec3& p, face_descriptor f) const
  {
    const auto c = geometry_.corners(f);
    return closest_in_triangle(p, geometry_.point(c[0]), geometry_.point(c[1]), geometry_.point(c[2]));
  }
  Vec3 at(face_descriptor f, const std::array<double, 3>& w) const
  {
    const auto c = geometry_.corners(f);
    return geometry_.point(c[0]) * w[0] + geometry_.point(c[1]) * w[1] + geometry_.point(c[2]) * w[2];
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  Face_geometry<TriangleMesh, VertexPointMap> geometry_;
  double near_ = 0; // a quarter of the mean edge length
  mutable std::once_flag tree_built_;
  mutable std::unique_ptr<Tree> tree_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
