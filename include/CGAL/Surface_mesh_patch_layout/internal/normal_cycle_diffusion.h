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
    number_in_breadth_first_order();
    measure_.resize(nv);
    for(std::size_t i = 0; i < nv; ++i) measure_[i] = starting_measure(vertex_[i]);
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
  // Breadth-first order from the first vertex of each connected component, and the
  // neighbour lists (targets of the outgoing halfedges) in that numbering.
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
    neighbor_.reserve(3 * nv + 6);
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
        if(halfedge(v, tm_) != Graph_traits::null_halfedge())
          for(halfedge_descriptor h : halfedges_around_source(v, tm_))
          {
            const vertex_descriptor w = target(h, tm_);
            Index& p = position_[get(vim_, w)];
            if(p == unset) { p = Index(vertex_.size()); vertex_.push_back(w); }
            neighbor_.push_back(p);
          }
        first_.push_back(Index(neighbor_.size()));
      }
    }
    neighbor_.shrink_to_fit();
  }

  Vec3 point(vertex_descriptor v) const { return Vec3::from(get(vpm_, v)); }

  // area-weighted normal (|n| = 2 area) of the face of `h`, 0 for a border halfedge
  Vec3 face_normal(halfedge_descriptor h) const
  {
    if(face(h, tm_) == Graph_traits::null_face()) return Vec3();
    const Vec3 a = point(source(h, tm_)), b = point(target(h, tm_)), c = point(target(next(h, tm_), tm_));
    return cross(b - a, c - a);
  }

  // Half of the measure beta(e) |e| e e^T of each incident edge (beta: the signed dihedral
  // angle, 0 on a border edge), a third of the normal and area of each incident face.
  Measure starting_measure(vertex_descriptor v) const
  {
    Sym3 tensor;
    Vec3 normal;
    double area = 0;
    if(halfedge(v, tm_) != Graph_traits::null_halfedge())
      for(halfedge_descriptor h : halfedges_around_source(v, tm_))
      {
        const Vec3 n1 = face_normal(h), n2 = face_normal(opposite(h, tm_));
        normal += n1 / 3.;
        area += norm(n1) / 6.;
        const Vec3 d = point(target(h, tm_)) - point(v);
        const double len = norm(d);
        if(len == 0 || squared_norm(n1) == 0 || squared_norm(n2) == 0) continue;
        const Vec3 u = d / len, u1 = normalized(n1), u2 = normalized(n2);
        const double beta = std::atan2(dot(cross(u1, u2), u), dot(u1, u2));
        tensor.add_outer(u, 0.5 * beta * len);
      }
    return Measure{float(tensor.xx), float(tensor.xy), float(tensor.xz), float(tensor.yy), float(tensor.yz),
                   float(tensor.zz), float(normal.x), float(normal.y), float(normal.z), float(area)};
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
