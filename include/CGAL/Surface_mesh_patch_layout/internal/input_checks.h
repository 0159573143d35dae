// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INPUT_CHECKS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_INPUT_CHECKS_H

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/parallel_for.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <atomic>
#include <iterator>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// Throws `Invalid_input` unless `tm` is a non-empty triangle mesh with finite coordinates,
// no isolated or non-manifold vertices and no zero-area faces (each message names the
// CGAL function that repairs it). `where` names the calling function in the message.
// The passes over the vertices and faces run in parallel with `ConcurrencyTag`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexPointMap>
void check_input_mesh(const TriangleMesh& tm, VertexPointMap vpm, const char* where)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  const std::string w(where);
  if(faces(tm).empty())
    throw Invalid_input(w + ": the mesh has no faces");
  // the arrays of the package are indexed by the index maps, one entry per element and
  // each element in one: a Surface_mesh with removed elements still in its arrays counts
  // them in num_faces() etc. but iterates over the others only
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm);
  const std::size_t nv = num_vertices(tm), nh = num_halfedges(tm), nf = num_faces(tm);
  // one pass over each kind of element (the checks below are in the order of their
  // messages; on a large mesh every pass costs a sweep over memory)
  // (the counts of defects are atomic: the parallel mode counts the same)
  const std::size_t iv = std::size_t(std::distance(vertices(tm).begin(), vertices(tm).end())),
                    jf = std::size_t(std::distance(faces(tm).begin(), faces(tm).end()));
  std::atomic<std::size_t> isolated{0}, degenerate{0};
  std::size_t ih = 0;
  std::atomic<bool> indices_in_range{true}, finite{true}, triangles{true};
  parallel_for_each_in<ConcurrencyTag>(vertices(tm), [&](const auto v) {
    if(std::size_t(get(vim, v)) >= nv) indices_in_range = false;
    if(!is_finite(Vec3::from(get(vpm, v)))) finite = false;
    if(halfedge(v, tm) == Graph_traits::null_halfedge()) ++isolated;
  });
  // a vertex is non-manifold when its faces form more than one fan: fewer halfedges
  // around it than point to it, or more than one border halfedge pointing to it
  std::vector<std::uint32_t> incoming(nv, 0);
  std::vector<std::uint8_t> incoming_border(nv, 0);
  for(auto h : halfedges(tm))
  {
    ++ih;
    const std::size_t t = get(vim, target(h, tm));
    if(std::size_t(get(him, h)) >= nh || t >= nv) { indices_in_range = false; continue; }
    ++incoming[t];
    if(face(h, tm) == Graph_traits::null_face() && incoming_border[t] < 2) ++incoming_border[t];
  }
  // triangles, and their area (meaningful once all are triangles)
  parallel_for_each_in<ConcurrencyTag>(faces(tm), [&](const auto f) {
    if(std::size_t(get(fim, f)) >= nf) indices_in_range = false;
    if(!triangles) return;
    const auto h = halfedge(f, tm), h1 = next(h, tm), h2 = next(h1, tm);
    if(next(h2, tm) != h || h1 == h || h2 == h) { triangles = false; return; }
    const Vec3 a = Vec3::from(get(vpm, source(h, tm))), b = Vec3::from(get(vpm, target(h, tm))),
               c = Vec3::from(get(vpm, target(h1, tm)));
    const double longest = std::max({squared_distance(a, b), squared_distance(b, c), squared_distance(c, a)});
    // zero area up to rounding: the height on the longest edge below 1e-10 of its length
    if(!(squared_norm(cross(b - a, c - a)) > 1e-20 * longest * longest)) ++degenerate;
  });
  if(!indices_in_range || iv != nv || ih != nh || jf != nf)
    throw Invalid_input(w + ": the mesh has removed elements still in its arrays (Surface_mesh::collect_garbage())");
  if(!triangles)
    throw Invalid_input(w + ": the mesh is not a triangle mesh (CGAL::Polygon_mesh_processing::triangulate_faces)");
  if(!finite)
    throw Invalid_input(w + ": the mesh has a vertex with a non-finite coordinate");
  if(isolated > 0)
    throw Invalid_input(w + ": the mesh has " + std::to_string(isolated.load()) +
                        " isolated vertices (CGAL::Polygon_mesh_processing::remove_isolated_vertices)");
  // the fan of halfedge(v): at most incoming[v] halfedges, all pointing to v; a walk
  // that does not close within that many steps is a broken halfedge structure (which a
  // circulator would follow forever)
  std::atomic<std::size_t> non_manifold{0};
  std::atomic<bool> broken{false};
  parallel_for_each_in<ConcurrencyTag>(vertices(tm), [&](const auto v) {
    if(broken) return;
    const std::size_t i = get(vim, v), in = incoming[i];
    const auto h0 = halfedge(v, tm);
    std::size_t fan = 0;
    auto h = h0;
    do
    {
      if(target(h, tm) != v || ++fan > in) { broken = true; return; }
      h = opposite(next(h, tm), tm);
    }
    while(h != h0);
    if(incoming_border[i] > 1 || fan != in) ++non_manifold;
  });
  if(broken)
    throw Invalid_input(w + ": the connectivity of the mesh is broken (its halfedges around a vertex do not close; "
                            "CGAL::Surface_mesh::is_valid() fails)");
  if(non_manifold > 0)
    throw Invalid_input(w + ": the mesh has " + std::to_string(non_manifold.load()) +
                        " non-manifold vertices (CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices)");
  if(degenerate > 0)
    throw Invalid_input(w + ": the mesh has " + std::to_string(degenerate.load()) +
                        " faces of zero area (CGAL::Polygon_mesh_processing::remove_degenerate_faces)");
}

// Mean length of the edges of `tm`: the package's unit of length for scale-aware defaults
// (the same bits in either mode of `ConcurrencyTag`).
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexPointMap>
double mean_edge_length(const TriangleMesh& tm, VertexPointMap vpm)
{
  // the edges iterated (num_edges() also counts removed ones)
  const std::size_t n = std::size_t(std::distance(edges(tm).begin(), edges(tm).end()));
  if(n == 0) return 0.;
  return deterministic_sum<ConcurrencyTag>(edges(tm), [&](const auto e) {
    const auto h = halfedge(e, tm);
    return distance(Vec3::from(get(vpm, source(h, tm))), Vec3::from(get(vpm, target(h, tm))));
  }) / double(n);
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
