// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_NORMAL_CYCLE_DIFFUSION_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_NORMAL_CYCLE_DIFFUSION_H

#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The normal-cycle curvature measure of each vertex neighbourhood, grown by diffusion
// (x <- x / 2 + mean of the neighbours' x / 2, one step per squared edge length of the
// radius) instead of by an explicit ball search.
//
// Built for large meshes: the vertices are renumbered in breadth-first order, so that a
// vertex's neighbours are close to it in memory whatever order the mesh stores them in
// (meshers store them in no useful order, and at 2M triangles every diffusion step would
// otherwise miss the cache on almost every neighbour); the measures are kept in float (10
// per vertex), the neighbour lists as 32-bit compressed rows, and nothing per edge or per
// face is stored: the starting measures are computed vertex by vertex from the mesh.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap>
class Normal_cycle_diffusion
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef std::uint32_t Index;
  // tensor xx, xy, xz, yy, yz, zz; area-weighted normal x, y, z; area
  typedef std::array<float, 10> Measure;

public:
  Normal_cycle_diffusion(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim)
    : tm_(tm), vpm_(vpm), vim_(vim)
  {
    const std::size_t nv = num_vertices(tm);
    if(nv >= std::size_t(std::numeric_limits<Index>::max()))
      throw std::length_error("estimate_vertex_principal_curvatures: more than 2^32 - 1 vertices");
    measure_.assign(nv, Measure{});
    number_in_breadth_first_order();
  }

  std::size_t size() const { return vertex_.size(); }
  // the vertex of position `i` in the diffusion's order, and the position of `v`
  vertex_descriptor vertex(std::size_t i) const { return vertex_[i]; }
  std::size_t position(vertex_descriptor v) const { return position_[get(vim_, v)]; }

  // Diffuses until `steps` steps are done in all (lazily: more steps can follow).
  template <class ConcurrencyTag>
  void diffuse_until(std::size_t steps)
  {
    if(done_ >= steps) return;
    std::vector<Measure> next(measure_.size());
    for(; done_ < steps; ++done_)
    {
      parallel_for<ConcurrencyTag>(measure_.size(), [&](std::size_t i)
      {
        std::array<double, 10> sum{};
        for(Index k = first_[i]; k < first_[i + 1]; ++k)
        {
          const Measure& o = measure_[neighbor_[k]];
          for(int c = 0; c < 10; ++c) sum[c] += o[c];
        }
        const Index degree = first_[i + 1] - first_[i];
        if(degree == 0) { next[i] = measure_[i]; return; }
        const double w = 0.5 / double(degree);
        for(int c = 0; c < 10; ++c) next[i][c] = float(0.5 * measure_[i][c] + w * sum[c]);
      });
      measure_.swap(next);
    }
  }

  // The principal frame of the measure of the vertex at position `i` (curvatures are the
  // tensor's eigenvalues divided by the area of the measure).
  Principal_frame frame(std::size_t i) const
  {
    const Measure& m = measure_[i];
    Vec3 n = normalized(Vec3(m[6], m[7], m[8]));
    if(squared_norm(n) == 0) n = Vec3(0, 0, 1); // degenerate (zero-area) neighbourhood
    Sym3 tensor;
    tensor.xx = m[0]; tensor.xy = m[1]; tensor.xz = m[2]; tensor.yy = m[3]; tensor.yz = m[4]; tensor.zz = m[5];
    Principal_frame f = principal_frame_of_normal_cycle_tensor(tensor, n);
    if(m[9] > 0) { f.k_max /= m[9]; f.k_min /= m[9]; }
    else         { f.k_max = 0; f.k_min = 0; }
    return f;
  }

private:
  // Breadth-first order from the first vertex of each connected component, the neighbour
  // lists (targets of the outgoing halfedges) in that numbering, and the starting
  // measures: one circulation around each vertex does all three.
  void number_in_breadth_first_order()
  {
    const std::size_t nv = num_vertices(tm_);
    const Index unset = std::numeric_limits<Index>::max();
    position_.assign(nv, unset);
    vertex_.clear();
    vertex_.reserve(nv);
    first_.assign(1, 0);
    first_.reserve(nv + 1);
    neighbor_.clear();
    neighbor_.reserve(num_halfedges(tm_)); // each halfedge is outgoing from one vertex
    std::vector<Ring_vertex> ring;
    for(vertex_descriptor seed : vertices(tm_))
    {
      if(position_[get(vim_, seed)] != unset) continue;
      position_[get(vim_, seed)] = Index(vertex_.size());
      vertex_.push_back(seed);
      // vertex_ doubles as the queue: positions are handed out in the order of discovery,
      // and rows are appended in the order of the positions
      for(std::size_t head = vertex_.size() - 1; head < vertex_.size(); ++head)
      {
        const vertex_descriptor v = vertex_[head];
        ring.clear();
        if(halfedge(v, tm_) != Graph_traits::null_halfedge())
          for(halfedge_descriptor h : halfedges_around_source(v, tm_))
          {
            const vertex_descriptor w = target(h, tm_);
            Index& p = position_[get(vim_, w)];
            if(p == unset) { p = Index(vertex_.size()); vertex_.push_back(w); }
            neighbor_.push_back(p);
            ring.push_back(Ring_vertex{p, point(w), face(h, tm_) != Graph_traits::null_face()});
          }
        first_.push_back(Index(neighbor_.size()));
        add_starting_measure(Index(head), point(v), ring);
      }
    }
  }

  Vec3 point(vertex_descriptor v) const { return Vec3::from(get(vpm_, v)); }

  // a neighbour w_k of a vertex v, in the order of halfedges_around_source(v): the face
  // of the halfedge v -> w_k is the triangle (v, w_k, w_{k-1}), and the face on the other
  // side of it that of v -> w_{k+1}
  struct Ring_vertex
  {
    Index position;
    Vec3 point;
    bool has_face; // the halfedge v -> w_k is not a border halfedge
  };

  // The dihedral angle between unit normals u1, u2 across unit direction u; on the flat
  // edges that most of a CAD part has, the arctangent's series instead of the call.
  static double signed_angle(const Vec3& u1, const Vec3& u2, const Vec3& u)
  {
    const double sine = dot(cross(u1, u2), u), cosine = dot(u1, u2);
    if(cosine > 0 && std::abs(sine) < 1e-4 * cosine)
    {
      const double x = sine / cosine;
      return x * (1 - x * x / 3); // error below x^5 / 5 < 2e-21
    }
    return std::atan2(sine, cosine);
  }

  // The starting measures around vertex `i` at `p`: a third of the normal and area of
  // each incident face for `i`, and the measure beta(e) |e| e e^T of each incident edge
  // (beta: the signed dihedral angle, 0 on a border edge), half to each end: an edge is
  // taken from its end of smaller position, so each is computed once.
  void add_starting_measure(Index i, const Vec3& p, const std::vector<Ring_vertex>& ring)
  {
    const std::size_t deg = ring.size();
    if(deg == 0) return;
    Sym3 tensor;
    Vec3 normal;
    double area = 0;
    // area-weighted normals (|n| = 2 area) of the faces of the halfedges v -> w_k
    thread_local std::vector<Vec3> face_normal;
    face_normal.assign(deg, Vec3());
    for(std::size_t k = 0; k < deg; ++k)
      if(ring[k].has_face)
      {
        face_normal[k] = cross(ring[k].point - p, ring[(k + deg - 1) % deg].point - p);
        normal += face_normal[k] / 3.;
        area += norm(face_normal[k]) / 6.;
      }
    for(std::size_t k = 0; k < deg; ++k)
    {
      if(ring[k].position < i) continue; // taken from the other end
      const Vec3& n1 = face_normal[k];
      const Vec3& n2 = face_normal[(k + 1) % deg];
      const Vec3 d = ring[k].point - p;
      const double len = norm(d);
      if(len == 0 || squared_norm(n1) == 0 || squared_norm(n2) == 0) continue;
      Sym3 half;
      const Vec3 u = d / len;
      half.add_outer(u, 0.5 * signed_angle(normalized(n1), normalized(n2), u) * len);
      tensor.add(half, 1.);
      add(measure_[ring[k].position], half);
    }
    Measure& m = measure_[i];
    add(m, tensor);
    m[6] += float(normal.x); m[7] += float(normal.y); m[8] += float(normal.z);
    m[9] += float(area);
  }

  static void add(Measure& m, const Sym3& t)
  {
    m[0] += float(t.xx); m[1] += float(t.xy); m[2] += float(t.xz);
    m[3] += float(t.yy); m[4] += float(t.yz); m[5] += float(t.zz);
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  VertexIndexMap vim_;
  std::vector<vertex_descriptor> vertex_; // by position
  std::vector<Index> position_;           // by vertex index
  std::vector<Index> first_, neighbor_;   // neighbours of position i: neighbor_[first_[i] .. first_[i+1])
  std::vector<Measure> measure_;          // by position
  std::size_t done_ = 0;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
