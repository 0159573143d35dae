// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The piece of the intersection of a plane with a triangle mesh between two points of
// the mesh on that plane, found by walking from face to face along the cut.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PLANE_CUT_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PLANE_CUT_H

#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

template <class TriangleMesh, class VertexPointMap, class FT>
class Plane_cut
{
public:
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;

  Plane_cut(const TriangleMesh& tm, VertexPointMap vpm) : tm_(tm), geometry_(tm, vpm) {}

  // The cut from `from` to `to` by the plane through both that contains `normal_hint`
  // (the mean of the surface normals there, as §4.3 says). The result starts with
  // `from`, ends with `to`, and has a vertex at every edge the cut crosses in between.
  // Empty if the walk does not reach `to` (then the caller decides what to do).
  std::vector<Face_location> cut(const Face_location& from, const Face_location& to, const Vec3& normal_hint) const
  {
    const Vec3 p0 = point(from), p1 = point(to);
    const Vec3 chord = p1 - p0;
    const double length = norm(chord);
    std::vector<Face_location> out;
    if(length == 0) { out.push_back(from); out.push_back(to); return out; }
    Vec3 plane_n = normalized(cross(chord, normal_hint));
    if(squared_norm(plane_n) == 0) plane_n = any_orthogonal(normalized(chord));
    const double offset = dot(plane_n, p0);
    auto side = [&](vertex_descriptor v) { return dot(plane_n, point(v)) - offset; };

    // the faces to start in: those around `from` (at a vertex, on an edge, or inside)
    std::vector<face_descriptor> starts;
    for(int k = 0; k < 3; ++k)
      if(CGAL::to_double(from.second[k]) > 1 - 1e-12)
      {
        for(face_descriptor f : faces_around_target(halfedge(corner(from.first, k), tm_), tm_))
          if(f != Graph_traits::null_face()) starts.push_back(f);
      }
    if(starts.empty()) starts.push_back(from.first);

    for(face_descriptor f0 : starts)
    {
      out.assign(1, from);
      face_descriptor f = f0;
      Vec3 at = p0;
      const Vec3 heading = chord / length;
      halfedge_descriptor entered = Graph_traits::null_halfedge();
      double walked = 0;
      bool first = true;
      for(std::size_t guard = 0; guard < 4 * num_faces(tm_) + 8; ++guard)
      {
        if(contains(f, to)) { out.push_back(to); return out; }
        // the crossings of the plane with the edges of f, other than the one we came in by
        halfedge_descriptor best_h = Graph_traits::null_halfedge();
        Vec3 best_point;
        // in the first face, the crossing ahead (towards `to`); after it, the other crossing
        double best_ahead = first ? 1e-12 * length : -std::numeric_limits<double>::infinity();
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm_), tm_))
        {
          if(h == entered) continue;
          const double sa = side(source(h, tm_)), sb = side(target(h, tm_));
          if((sa >= 0) == (sb >= 0)) continue; // no crossing (zero counts as positive)
          const double t = sa / (sa - sb);
          const Vec3 q = point(source(h, tm_)) * (1 - t) + point(target(h, tm_)) * t;
          const double ahead = dot(q - at, heading);
          if(ahead > best_ahead) { best_ahead = ahead; best_h = h; best_point = q; }
        }
        if(best_h == Graph_traits::null_halfedge()) break; // the cut turns away from `to`: not this way
        walked += distance(at, best_point);
        if(walked > 4 * length + 1e-9) break;
        // the crossing as a location in the next face
        const face_descriptor g = face(opposite(best_h, tm_), tm_);
        if(g == Graph_traits::null_face()) break;
        first = false;
        at = best_point;
        out.push_back(location_on_edge(opposite(best_h, tm_), best_point));
        entered = opposite(best_h, tm_);
        f = g;
      }
    }
    out.clear();
    return out;
  }

  // The cut from `from` to `to` as above with the mean of the two normals; on a noisy mesh,
  // where the walk misses its target from one end, it is tried from the other, then with
  // each normal alone. Empty if none reaches.
  std::vector<Face_location> cut_either_way(const Face_location& from, const Face_location& to,
                                            const Vec3& normal_from, const Vec3& normal_to) const
  {
    for(const Vec3& hint : {normal_from + normal_to, normal_from, normal_to})
    {
      std::vector<Face_location> out = cut(from, to, hint);
      if(!out.empty()) return out;
      out = cut(to, from, hint);
      if(!out.empty()) { std::reverse(out.begin(), out.end()); return out; }
    }
    return {};
  }

private:
  Vec3 point(vertex_descriptor v) const { return geometry_.point(v); }
  Vec3 point(const Face_location& l) const { return geometry_.point(l); }
  vertex_descriptor corner(face_descriptor f, int k) const { return geometry_.corners(f)[std::size_t(k)]; }
  bool contains(face_descriptor f, const Face_location& l) const { return geometry_.contains(f, l); }

  Face_location location_on_edge(halfedge_descriptor h, const Vec3& q) const
  {
    const face_descriptor f = face(h, tm_);
    const Vec3 a = point(source(h, tm_)), b = point(target(h, tm_));
    const double L2 = squared_norm(b - a);
    const double t = L2 > 0 ? std::max(0., std::min(1., dot(q - a, b - a) / L2)) : 0.;
    Face_location l;
    l.first = f;
    for(int k = 0; k < 3; ++k)
    {
      const vertex_descriptor v = corner(f, k);
      l.second[k] = FT(v == source(h, tm_) ? 1 - t : (v == target(h, tm_) ? t : 0.));
    }
    return l;
  }

  const TriangleMesh& tm_;
  Face_geometry<TriangleMesh, VertexPointMap> geometry_;
};

// The vertices of a layout curve with its edge crossings in between: consecutive
// locations of the result lie in one face. Two curve vertices in no common face are
// joined by the plane cut between them (the curve is smooth at the scale of a face); where
// that cut does not reach, they stay joined directly and `failures` counts it.
template <class TriangleMesh, class VertexPointMap, class FT>
std::vector<CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>>
curve_with_crossings(const std::vector<CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>>& locations,
                     bool closed, const Face_geometry<TriangleMesh, VertexPointMap>& geometry,
                     const Plane_cut<TriangleMesh, VertexPointMap, FT>& cutter, std::size_t& failures)
{
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;
  std::vector<Face_location> dense;
  const std::size_t n = locations.size();
  if(n < 2) return dense;
  const std::size_t segments = closed ? n : n - 1;
  for(std::size_t k = 0; k < segments; ++k)
  {
    const Face_location& a = locations[k];
    const Face_location& b = locations[(k + 1) % n];
    std::vector<Face_location> piece;
    if(geometry.contains(a.first, b) || geometry.contains(b.first, a)) piece = {a, b};
    else piece = cutter.cut_either_way(a, b, geometry.normal(a.first), geometry.normal(b.first));
    if(piece.empty()) { piece = {a, b}; ++failures; }
    dense.insert(dense.end(), piece.begin() + (dense.empty() ? 0 : 1), piece.end());
  }
  return dense;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
