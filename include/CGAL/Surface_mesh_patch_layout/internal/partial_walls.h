// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Partial walls: a cylindrical strip that turns too little to be told from a fillet by
// its turn (see curved_walls.h) is a face of the part all the same when what lies around
// it is not what lies around a fillet. A fillet is tangent to the two faces it joins along
// its sides and ends in other blends of about its own curvature (node blends, the fillets
// it runs on into), in creases or at the border. A face is where blends of its own round
// it off along its arcs (fillets much more curved than it), or where creases bound it
// along its sides (a fillet is never sharp there). The blur between a face and a blend is
// a strip too: a blend runs along one of its sides and a less curved face along the other.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARTIAL_WALLS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_PARTIAL_WALLS_H

#include <CGAL/Surface_mesh_patch_layout/internal/curved_walls.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_adjacency.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>
#include <CGAL/Surface_mesh_patch_layout/internal/surface_fits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <boost/graph/graph_traits.hpp>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A strip is rounded off by blends of its own where, beyond at least this share of its
// arcs (by length), faces within two rings are wall_blend_separation times as curved as
// the strip (the curvature rises from the strip's into the blend's over the blur of about
// an edge, so the face just beyond is not yet the blend's): a third, so that one filleted
// arc of two is enough.
constexpr double partial_wall_blend_share = 1. / 3;
// ... or is bounded by creases (or the border) along at least this share of its sides.
constexpr double partial_wall_sharp_side_share = 0.5;

// Tells, for the strips that find_curved_walls() found too little turned, whether what
// lies around them makes them faces (see above). It reads the mesh for where the boundary
// edges lie and for the creases: on a mesh cut along its creases the face neighbours
// `adjacency` have no neighbour across a crease.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap>
class Partial_wall_test
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::face_descriptor face_descriptor;

public:
  Partial_wall_test(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim, const Face_adjacency& adjacency,
                    const std::vector<Face_k>& curv)
    : tm_(tm), vpm_(vpm), fim_(fim), geometry_(tm, vpm), adjacency_(adjacency), curv_(curv)
  {}

  // Whether the strip of faces `members` (face indices) with unit normals `normal` (by face
  // index) and areas `area` is a face; `wall_k` is the median |k_max| of its faces.
  bool operator()(const std::vector<std::size_t>& members, const std::vector<Vec3f>& normal, const std::vector<float>& area,
                  double wall_k)
  {
    if(face_of_.empty()) index_faces();
    for(std::size_t i : members) member_[i] = 1;
    const Strip_frame frame = strip_frame(members, normal, area);
    const Vec3& axis = frame.axis;
    // Where a boundary edge lies: on an arc (near either end of the strip along its axis)
    // or on a side (near either end of its turn), whichever is nearer in length on the
    // surface (the position, not the edge's direction: a boundary zigzags between mesh
    // edges). The turn of a face is the angle of its normal about the axis from the mean's.
    auto turn_of = [&](std::size_t i) { return frame.turn_of(Vec3(normal[i])); };
    double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min, a_min = t_min, a_max = -t_min;
    for(std::size_t i : members)
    {
      const double t = dot(geometry_.centroid(face_of_[i]), axis), a = turn_of(i);
      t_min = (std::min)(t_min, t); t_max = (std::max)(t_max, t);
      a_min = (std::min)(a_min, a); a_max = (std::max)(a_max, a);
    }
    const double radius = 1 / wall_k, blend_k = wall_blend_separation * wall_k;
    double arcs = 0, blend_arcs = 0, sharp_sides = 0;
    // by side: its length, and the length and the sum of |k_max| times length beyond it
    std::array<double, 2> sides = {0, 0}, beside = {0, 0}, k_beside = {0, 0};
    for(std::size_t i : members)
    {
      const face_descriptor f = face_of_[i];
      const double a = turn_of(i);
      for(auto h : halfedges_around_face(halfedge(f, tm_), tm_))
      {
        const face_descriptor g = face(opposite(h, tm_), tm_);
        const bool neighbour = g != Graph_traits::null_face() && is_neighbour(i, get(fim_, g));
        if(neighbour && member_[get(fim_, g)]) continue;
        const Vec3 p = Vec3::from(get(vpm_, source(h, tm_))), q = Vec3::from(get(vpm_, target(h, tm_)));
        const double length = distance(p, q), t = dot((p + q) * 0.5, axis);
        const double to_arc = (std::min)(t - t_min, t_max - t), to_side = radius * (std::min)(a - a_min, a_max - a);
        if(to_arc <= to_side)
        {
          arcs += length;
          if(neighbour && curved_within_two_rings(get(fim_, g)) >= blend_k) blend_arcs += length;
          continue;
        }
        const int side = a - a_min <= a_max - a ? 0 : 1;
        sides[side] += length;
        if(!neighbour) { sharp_sides += length; continue; } // a crease, or the border
        beside[side] += length;
        k_beside[side] += length * curvature_beyond(get(fim_, g));
      }
    }
    for(std::size_t i : members) member_[i] = 0;
    // the blur between a face and a blend: less curved faces along one side, more curved along the other
    const bool blur = beside[0] > 0 && beside[1] > 0 && (k_beside[0] / beside[0] > wall_k) != (k_beside[1] / beside[1] > wall_k);
    const bool rounded_off = arcs > 0 && blend_arcs >= partial_wall_blend_share * arcs;
    const bool sharp = sides[0] + sides[1] > 0 && sharp_sides >= partial_wall_sharp_side_share * (sides[0] + sides[1]);
    return !blur && (rounded_off || sharp);
  }

private:
  void index_faces()
  {
    face_of_.resize(adjacency_.size());
    member_.assign(adjacency_.size(), 0);
    for(auto f : faces(tm_)) face_of_[get(fim_, f)] = f;
  }

  bool is_neighbour(std::size_t i, std::size_t j) const
  {
    for(const Face_adjacency::Index k : adjacency_[i]) if(k == j) return true;
    return false;
  }

  // the mean |k_max| of face j and of its neighbours outside the strip: how curved the
  // surface is beyond the strip, over more faces than one (noise)
  double curvature_beyond(std::size_t j) const
  {
    double k = std::abs(curv_[j].k_max);
    int count = 1;
    for(const Face_adjacency::Index a : adjacency_[j])
      if(a != Face_adjacency::none && !member_[a]) { k += std::abs(curv_[a].k_max); ++count; }
    return k / count;
  }

  // the largest |k_max| of face j and the faces within two rings of it across edges
  double curved_within_two_rings(std::size_t j) const
  {
    double k = std::abs(curv_[j].k_max);
    for(const Face_adjacency::Index a : adjacency_[j])
    {
      if(a == Face_adjacency::none) continue;
      k = (std::max)(k, double(std::abs(curv_[a].k_max)));
      for(const Face_adjacency::Index b : adjacency_[a])
        if(b != Face_adjacency::none) k = (std::max)(k, double(std::abs(curv_[b].k_max)));
    }
    return k;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  FaceIndexMap fim_;
  Face_geometry<TriangleMesh, VertexPointMap> geometry_;
  const Face_adjacency& adjacency_;
  const std::vector<Face_k>& curv_;
  std::vector<face_descriptor> face_of_; // by face index
  std::vector<char> member_;             // by face index: in the strip tested
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
