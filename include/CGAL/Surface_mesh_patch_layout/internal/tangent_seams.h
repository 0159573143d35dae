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
// crease of the graph, of angle zero. Where a seam runs into a blend, the regions'
// boundary goes on across the blend in the plane of the seam (see
// continue_seams_into_blends()).

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENT_SEAMS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_TANGENT_SEAMS_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curvature_classes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curved_walls.h>
#include <CGAL/Surface_mesh_patch_layout/internal/face_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/internal/principal_frame.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/helpers.h>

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
// Where a seam runs on across a blend, the faces given to the wall lie within this many
// times the reach of the rest of the graph's edge from the end of the seam (the rest
// runs across the blend's lower half; the half of a face beyond it is in).
constexpr double seam_blend_reach = 1.5;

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

// A tangent seam found along an edge of the graph: the edge, and its longest run of mesh
// edges beside faces no more curved than the seam allows, [begin, end) in its halfedges.
struct Tangent_seam
{
  std::size_t edge = 0, begin = 0, end = 0;
};

// The tangent seams along the blend edges of `graph` between two regions of which one is
// a curved wall (`region_k`, from wall_region_curvatures()); `curv` holds the faces'
// curvatures by face index.
template <class TriangleMesh, class FaceIndexMap>
std::vector<Tangent_seam> find_tangent_seams(const TriangleMesh& tm, FaceIndexMap fim, const std::vector<Face_k>& curv,
                                             const std::vector<double>& region_k, const Feature_graph<TriangleMesh>& graph)
{
  std::vector<Tangent_seam> seams;
  std::vector<char> flat_enough, majority;
  for(std::size_t ei = 0; ei < graph.edges.size(); ++ei)
  {
    const auto& e = graph.edges[ei];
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
    Tangent_seam longest{ei, 0, 0};
    for(std::size_t j = 0; j < n;)
    {
      if(!majority[j]) { ++j; continue; }
      std::size_t end = j;
      while(end < n && majority[end]) ++end;
      if(end - j > longest.end - longest.begin) { longest.begin = j; longest.end = end; }
      j = end;
    }
    const std::size_t run = longest.end - longest.begin;
    if(run >= tangent_seam_min_run && double(run) >= tangent_seam_min_share * double(n)) seams.push_back(longest);
  }
  return seams;
}

// The mesh edges of the seams' graph edges, all of them (flags by edge index, from `eim`).
template <class TriangleMesh, class EdgeIndexMap>
std::vector<char> tangent_seam_edges(const TriangleMesh& tm, EdgeIndexMap eim, const std::vector<Tangent_seam>& seams,
                                     const Feature_graph<TriangleMesh>& graph)
{
  std::vector<char> flags(num_edges(tm), 0);
  for(const Tangent_seam& s : seams)
    for(auto h : graph.edges[s.edge].halfedges) flags[get(eim, edge(h, tm))] = 1;
  return flags;
}

// Where a seam runs into a blend (a fillet along the outline that the wall and the face
// beside it share), the blend's boundary beyond the seam lies where B-rep kernels split
// the blend: in the plane through the seam spanned by its direction and the normal of
// the face beside it (the plane of the seam's flat face's normal: for a plane tangent to a
// cylinder, the plane through the tangency line and the axis). The growing splits the
// blend's lower half between the two regions and, racing along it, puts their boundary
// beyond that plane for a while. Here the faces of the region that is no wall, not
// initial, on the wall's side of that plane and reached from the rest of the seam's edge
// (beyond the run) go to the wall's region. Returns whether any face changed region;
// `label` and `initial` by face index, `is_crease(h)` tells the creases, not crossed.
template <class TriangleMesh, class VertexPointMap, class FaceIndexMap, class IsCrease>
bool continue_seams_into_blends(const TriangleMesh& tm, VertexPointMap vpm, FaceIndexMap fim,
                                const std::vector<Tangent_seam>& seams, const std::vector<double>& region_k,
                                const Feature_graph<TriangleMesh>& graph, const std::vector<bool>& initial,
                                const IsCrease& is_crease, std::vector<std::size_t>& label)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  const Face_geometry<TriangleMesh, VertexPointMap> geometry(tm, vpm);
  bool changed = false;
  std::vector<typename GT::face_descriptor> stack;
  for(const Tangent_seam& s : seams)
  {
    const auto& e = graph.edges[s.edge];
    const bool left_is_wall = region_k[e.left_region] > 0, right_is_wall = region_k[e.right_region] > 0;
    if(left_is_wall == right_is_wall || e.is_closed()) continue;
    const std::size_t face_region = left_is_wall ? e.right_region : e.left_region;
    const std::size_t wall_region = left_is_wall ? e.left_region : e.right_region;
    const Vec3 a = geometry.point(source(e.halfedges[s.begin], tm)), b = geometry.point(target(e.halfedges[s.end - 1], tm));
    const Vec3 along = normalized(b - a);
    Vec3 face_normal; // of the faces of the face's region beside the run
    for(std::size_t j = s.begin; j < s.end; ++j)
    {
      const auto h = e.halfedges[j];
      face_normal += geometry.normal(left_is_wall ? face(opposite(h, tm), tm) : face(h, tm));
    }
    const Vec3 across = normalized(cross(along, face_normal));
    if(!(squared_norm(across) > 0)) continue;
    // the rest of the edge before the run and after it, each beyond its own end of the run
    const std::pair<std::size_t, std::size_t> rests[2] = {{0, s.begin}, {s.end, e.halfedges.size()}};
    const Vec3 ends[2] = {a, b};
    for(int k = 0; k < 2; ++k)
    {
      if(rests[k].first >= rests[k].second) continue;
      Vec3 rest_centre;
      double rest_reach = 0; // how far the rest gets from the end of the run
      for(std::size_t j = rests[k].first; j < rests[k].second; ++j)
      {
        const Vec3 p = geometry.point(target(e.halfedges[j], tm));
        rest_centre += p;
        rest_reach = (std::max)(rest_reach, distance(p, ends[k]));
      }
      rest_centre = rest_centre * (1. / double(rests[k].second - rests[k].first));
      const Vec3 side = dot(rest_centre - ends[k], across) >= 0 ? across : -across; // towards the rest
      // the part of the blend the rest runs across: within its reach of the end (beyond it,
      // the free faces of the face's region are the strips along its other blends)
      const double reach = seam_blend_reach * rest_reach;
      auto beyond = [&](typename GT::face_descriptor f) {
        const std::size_t i = get(fim, f);
        const Vec3 c = geometry.centroid(f);
        return label[i] == face_region && !initial[i] && dot(c - ends[k], side) > 0 && distance(c, ends[k]) <= reach;
      };
      stack.clear();
      for(std::size_t j = rests[k].first; j < rests[k].second; ++j)
      {
        const auto h = e.halfedges[j];
        const auto f = left_is_wall ? face(opposite(h, tm), tm) : face(h, tm);
        if(beyond(f)) { label[get(fim, f)] = wall_region; stack.push_back(f); changed = true; }
      }
      while(!stack.empty())
      {
        const auto f = stack.back();
        stack.pop_back();
        for(auto h : halfedges_around_face(halfedge(f, tm), tm))
        {
          const auto g = face(opposite(h, tm), tm);
          if(g == GT::null_face() || is_crease(h) || !beyond(g)) continue;
          label[get(fim, g)] = wall_region;
          stack.push_back(g);
        }
      }
    }
  }
  return changed;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
