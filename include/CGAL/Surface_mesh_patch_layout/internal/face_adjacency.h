// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FACE_ADJACENCY_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_FACE_ADJACENCY_H

#include <CGAL/Surface_mesh_patch_layout/internal/large_arrays.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>

#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The three neighbours of every face of a triangle mesh, by face index (`none` across the
// border), in one array of 12 bytes per face. The flat components and the region growing
// walk from face to face over the whole mesh several times; through the halfedge
// structure every step costs three or four lookups, and on a mesh that is not stored in
// a spatial order (a mesher's output) each of them misses the cache. Built once, in one
// pass over the faces in memory order. Kept for speed instead of the halfedge walks of
// PMP::connected_components(): the flat components and the growing together took half
// the time on a 2M-triangle part in a mesher's order (pipeline_benchmark, stages 2 and 3).
class Face_adjacency
{
public:
  typedef std::uint32_t Index;
  static constexpr Index none = std::numeric_limits<Index>::max();

  Face_adjacency() = default;
  template <class TriangleMesh, class FaceIndexMap, class ConcurrencyTag = CGAL::Sequential_tag>
  Face_adjacency(const TriangleMesh& tm, FaceIndexMap fim, ConcurrencyTag = ConcurrencyTag())
  {
    typedef boost::graph_traits<TriangleMesh> GT;
    if(num_faces(tm) >= std::size_t(none))
      throw std::length_error("Surface_mesh_patch_layout: more than 2^32 - 1 faces");
    assign_large(neighbors_, num_faces(tm));
    parallel_for_each_in<ConcurrencyTag>(faces(tm), [&](const auto f) {
      std::array<Index, 3>& n = neighbors_[get(fim, f)];
      int k = 0;
      for(auto h : halfedges_around_face(halfedge(f, tm), tm))
      {
        const auto g = face(opposite(h, tm), tm);
        n[k++] = g == GT::null_face() ? none : Index(get(fim, g));
      }
    });
  }

  std::size_t size() const { return neighbors_.size(); }
  void swap(Face_adjacency& other) { neighbors_.swap(other.neighbors_); }
  // the neighbours of face i across its three edges, in the order of its halfedges
  const std::array<Index, 3>& operator[](std::size_t i) const { return neighbors_[i]; }

private:
  std::vector<std::array<Index, 3>> neighbors_;
};

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
