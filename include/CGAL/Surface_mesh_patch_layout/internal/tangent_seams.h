// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tangent seams: edges of the feature graph along which a curved face of the part runs
// on into another face tangentially, with no blend between them (a plate's flat side
// continued by its rounded end, a hole's wall by a tangent plane). Growing puts the
// boundary of the two regions in the band where the estimated curvature passes from one
// face's to the other's; nothing there is more curved than the curved face itself, while
// along a blend the faces are at least wall_blend_separation times more curved than
// any curved wall beside it. A seam gets no fillet: the regions' boundary there is a
// crease of the graph, of angle zero.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENT_SEAMS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENT_SEAMS_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curvature_classes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curved_walls.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A mesh edge of a region boundary lies on a tangent seam when neither face beside it has
// a |k_max| above this factor times the curvature of the more curved of the two regions:
// the geometric middle between 1 (the band between a plane and a wall is never more
// curved than the wall) and wall_blend_separation (the least by which a blend beside a
// wall is more curved).
inline double tangent_seam_factor() { return std::sqrt(wall_blend_separation); }
// Along an edge of the graph, a seam is a run of at least this many mesh edges, after a
// running majority over this many (a face or two of the blurred band is as curved as
// a blend's, a stretch of a blend boundary as flat as a seam).
constexpr std::size_t tangent_seam_min_run = 3;
// An edge of the graph is a seam, all of it, when its longest run is at least this share
// of it: where the seam ends in a blend (a fillet along the plate's outline), the growing
// splits the blend's lower half between the same two regions for a while, and that
// stretch of their boundary is no blend edge of its own; noise on a blend's boundary
// makes short runs only.
constexpr double tangent_seam_min_share = 1. / 3;

// The curvature of every region that is a curved wall, 0 for the others: a region is a
// wall when most of its initial faces' area is on one (`wall`), and its curvature is the
// area-weighted median |k_max| of those faces. By face index: `label` the regions,
// `initial` the initial faces, `curv` and `area`.
inline std::vector<double> wall_region_curvatures(const std::vector<std::size_t>& label, const std::vector<bool>& initial,
                                                  const std::vector<char>& wall, const std::vector<Face_k>& curv,
                                                  const std::vector<float>& area, std::size_t n_regions)
{
  std::vector<std::vector<std::pair<double, double>>> on_wall(n_regions); // (|k_max|, area)
  std::vector<double> total(n_regions, 0.), wall_area(n_regions, 0.);
  for(std::size_t i = 0; i < label.size(); ++i)
  {
    if(!initial[i] || label[i] >= n_regions) continue;
    total[label[i]] += area[i];
    if(!wall[i]) continue;
    wall_area[label[i]] += area[i];
    on_wall[label[i]].emplace_back(std::abs(curv[i].k_max), area[i]);
  }
  std::vector<double> k(n_regions, 0.);
  for(std::size_t r = 0; r < n_regions; ++r)
    if(wall_area[r] > 0.5 * total[r]) k[r] = weighted_quantile(std::move(on_wall[r]), 0.5);
  return k;
}

// The mesh edges (flags by edge index, from `eim`) of the tangent seams along the blend
// edges of `graph` between two regions of which one is a curved wall (`region_k`, from
// wall_region_curvatures()); `curv` holds the faces' curvatures by face index.
template <class TriangleMesh, class FaceIndexMap, class EdgeIndexMap>
std::vector<char> tangent_seam_edges(const TriangleMesh& tm, FaceIndexMap fim, EdgeIndexMap eim,
                                     const std::vector<Face_k>& curv, const std::vector<double>& region_k,
                                     const Feature_graph<TriangleMesh>& graph)
{
  std::vector<char> seam(num_edges(tm), 0);
  std::vector<char> flat_enough, majority;
  for(const auto& e : graph.edges)
  {
    if(e.crease || e.is_border()) continue;
    const double k = std::max(region_k[e.left_region], region_k[e.right_region]);
    if(!(k > 0)) continue;
    const double cap = tangent_seam_factor() * k;
    const std::size_t n = e.halfedges.size();
    flat_enough.assign(n, 0);
    for(std::size_t j = 0; j < n; ++j)
    {
      const auto h = e.halfedges[j];
      flat_enough[j] = std::abs(curv[get(fim, face(h, tm))].k_max) <= cap &&
                       std::abs(curv[get(fim, face(opposite(h, tm), tm))].k_max) <= cap;
    }
    // the running majority over tangent_seam_min_run edges (wrapping round on a loop)
    majority.assign(n, 0);
    const std::size_t half = tangent_seam_min_run / 2;
    for(std::size_t j = 0; j < n; ++j)
    {
      std::size_t votes = 0, count = 0;
      for(std::size_t d = 0; d < tangent_seam_min_run; ++d)
      {
        const std::ptrdiff_t at = std::ptrdiff_t(j + d) - std::ptrdiff_t(half);
        if(e.is_closed()) { votes += flat_enough[std::size_t((at + std::ptrdiff_t(n)) % std::ptrdiff_t(n))]; ++count; }
        else if(at >= 0 && at < std::ptrdiff_t(n)) { votes += flat_enough[std::size_t(at)]; ++count; }
      }
      majority[j] = 2 * votes > count;
    }
    // the edge is a seam if its longest run is (see tangent_seam_min_share)
    std::size_t longest = 0;
    for(std::size_t j = 0; j < n;)
    {
      if(!majority[j]) { ++j; continue; }
      std::size_t end = j;
      while(end < n && majority[end]) ++end;
      longest = std::max(longest, end - j);
      j = end;
    }
    if(longest >= tangent_seam_min_run && double(longest) >= tangent_seam_min_share * double(n))
      for(auto h : e.halfedges) seam[get(eim, edge(h, tm))] = 1;
  }
  return seam;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
