// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_NORMAL_CYCLE_DIFFUSION_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_NORMAL_CYCLE_DIFFUSION_H

#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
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
// per vertex), the neighbour lists as 32-bit compressed rows; the starting measures are
// gathered by each vertex from its faces and edges (in parallel with ConcurrencyTag).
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
  template <class ConcurrencyTag>
  Normal_cycle_diffusion(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim, ConcurrencyTag)
    : tm_(tm), vpm_(vpm), vim_(vim)
  {
    if(num_halfedges(tm) >= std::size_t(std::numeric_limits<Index>::max()))
      throw std::length_error("estimate_vertex_principal_curvatures: more than 2^32 - 1 halfedges");
    number_in_breadth_first_order();
    add_starting_measures<ConcurrencyTag>();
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
    std::vector<Measure> next = large_array<Measure>(measure_.size());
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
  // lists in that numbering, and the starting measures. The mesh is read in passes over
  // its halfedges and faces in memory order: on a mesh stored in no spatial order, a walk
  // over it (a circulation per vertex) misses the cache at almost every step, while here
  // only small arrays are read at random.
  void number_in_breadth_first_order()
  {
    const std::size_t nv = num_vertices(tm_);
    const Index unset = std::numeric_limits<Index>::max();
    // the neighbours by vertex index (the targets of the halfedges leaving each vertex),
    // as compressed rows
    std::vector<vertex_descriptor> vertex_of = large_array<vertex_descriptor>(nv);
    for(vertex_descriptor v : vertices(tm_)) vertex_of[get(vim_, v)] = v;
    std::vector<Index> row = large_array<Index>(nv + 1, 0);
    for(halfedge_descriptor h : halfedges(tm_)) ++row[get(vim_, source(h, tm_)) + 1];
    for(std::size_t i = 0; i < nv; ++i) row[i + 1] += row[i];
    std::vector<Index> by_index = large_array<Index>(row.back());
    {
      std::vector<Index> fill;
      reserve_large(fill, nv);
      fill.assign(row.begin(), row.end() - 1);
      for(halfedge_descriptor h : halfedges(tm_))
        by_index[fill[get(vim_, source(h, tm_))]++] = Index(get(vim_, target(h, tm_)));
    }
    // breadth-first positions; vertex_ doubles as the queue
    assign_large(position_, nv, unset);
    vertex_.clear();
    reserve_large(vertex_, nv);
    for(std::size_t seed = 0; seed < nv; ++seed)
    {
      if(position_[seed] != unset) continue;
      position_[seed] = Index(vertex_.size());
      vertex_.push_back(vertex_of[seed]);
      for(std::size_t head = vertex_.size() - 1; head < vertex_.size(); ++head)
      {
        const std::size_t v = get(vim_, vertex_[head]);
        for(Index k = row[v]; k < row[v + 1]; ++k)
        {
          Index& p = position_[by_index[k]];
          if(p == unset) { p = Index(vertex_.size()); vertex_.push_back(vertex_of[by_index[k]]); }
        }
      }
    }
    // the rows in breadth-first order, renumbered
    reserve_large(first_, nv + 1);
    first_.assign(1, 0);
    neighbor_.clear();
    reserve_large(neighbor_, by_index.size());
    for(std::size_t i = 0; i < nv; ++i)
    {
      const std::size_t v = get(vim_, vertex_[i]);
      for(Index k = row[v]; k < row[v + 1]; ++k) neighbor_.push_back(position_[by_index[k]]);
      first_.push_back(Index(neighbor_.size()));
    }
    std::vector<Index>().swap(by_index);
    std::vector<Index>().swap(row);
    std::vector<vertex_descriptor>().swap(vertex_of);
  }

  Vec3 point(vertex_descriptor v) const { return Vec3::from(get(vpm_, v)); }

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

  // The starting measure of each vertex: a third of the normal and area of each of its
  // faces, and half of the measure beta(e) |e| e e^T of each of its edges (beta: the
  // signed dihedral angle, 0 on a border edge). The face normals are computed once; each
  // vertex then gathers from its faces and edges (each edge's measure is computed from
  // its face of smaller index, so that both of its vertices get the same bits), and
  // writes only its own measure.
  template <class ConcurrencyTag>
  void add_starting_measures()
  {
    const auto fim = CGAL::get_initialized_face_index_map(tm_);
    struct Face_normal { Vec3 unit; double twice_area; };
    std::vector<Face_normal> normal = large_array<Face_normal>(num_faces(tm_)); // by face index
    parallel_for_each_in<ConcurrencyTag>(faces(tm_), [&](face_descriptor f) {
      const halfedge_descriptor h = halfedge(f, tm_);
      const Vec3 p = point(source(h, tm_));
      const Vec3 n = cross(point(target(h, tm_)) - p, point(target(next(h, tm_), tm_)) - p);
      const double length = norm(n);
      normal[get(fim, f)] = {length > 0 ? n / length : Vec3(0, 0, 0), length};
    });
    assign_large(measure_, vertex_.size(), Measure{});
    parallel_for<ConcurrencyTag>(vertex_.size(), [&](std::size_t i) {
      const vertex_descriptor v = vertex_[i];
      const Vec3 pv = point(v);
      std::array<double, 10> sum{};
      for(halfedge_descriptor h : halfedges_around_target(v, tm_)) // h: from the other vertex to v
      {
        const face_descriptor f = face(h, tm_), g = face(opposite(h, tm_), tm_);
        if(f == Graph_traits::null_face()) continue; // the border: no face, no turn
        const std::size_t fi = get(fim, f);
        const Face_normal& nf = normal[fi];
        for(int c = 0; c < 3; ++c) sum[6 + c] += nf.unit[c] * (nf.twice_area / 3.);
        sum[9] += nf.twice_area / 6.;
        if(g == Graph_traits::null_face()) continue;
        const std::size_t gi = get(fim, g);
        const Face_normal& ng = normal[gi];
        if(nf.twice_area == 0 || ng.twice_area == 0) continue;
        // from the face of smaller index: the edge is then (other -> v) in f, (v -> other) in g
        const bool from_f = fi <= gi;
        const Vec3 po = point(source(h, tm_));
        const Vec3 d = from_f ? pv - po : po - pv;
        const double len = norm(d);
        if(len == 0) continue;
        Sym3 half;
        const Vec3 u = d / len;
        half.add_outer(u, 0.5 * (from_f ? signed_angle(nf.unit, ng.unit, u) : signed_angle(ng.unit, nf.unit, u)) * len);
        sum[0] += half.xx; sum[1] += half.xy; sum[2] += half.xz;
        sum[3] += half.yy; sum[4] += half.yz; sum[5] += half.zz;
      }
      for(int c = 0; c < 10; ++c) measure_[i][c] = float(sum[c]);
    });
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
