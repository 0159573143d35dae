// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's input: a polygon file read into a soup (read_polygon_file.h), turned into a
// clean triangle mesh, or refused with a message. What was repaired is counted for the
// report; every face remembers the polygon of the file (in file order) it comes from.

#ifndef SMPL_TOOL_READ_INPUT_H
#define SMPL_TOOL_READ_INPUT_H

#include "read_polygon_file.h"
#include "triangle_soup.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh_patch_layout/spatial_order.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

struct Repairs
{
  std::size_t merged_duplicate_points = 0;  // points at the same position as an earlier one
  std::size_t removed_degenerate_polygons = 0; // with fewer than 3 distinct corners, or repeated
  std::size_t merged_duplicate_polygons = 0; // triangles with the same corners as an earlier one
  std::size_t split_non_manifold_edges = 0; // edges of more than two faces, split into manifold surfaces
  std::size_t split_non_manifold_vertices = 0; // copies of points made to separate the fans of a vertex or an edge
  std::size_t triangulated_polygons = 0;    // polygons with more than 3 corners
  std::size_t removed_zero_area_faces = 0;  // needles and caps, removed by edge collapses and flips
  std::size_t removed_isolated_vertices = 0;
  bool any() const
  {
    return merged_duplicate_points + removed_degenerate_polygons + merged_duplicate_polygons + split_non_manifold_edges +
           split_non_manifold_vertices + triangulated_polygons + removed_zero_area_faces + removed_isolated_vertices > 0;
  }
};

struct Input_mesh
{
  Mesh mesh;                           // garbage collected: face indices 0..n-1
  std::vector<std::size_t> input_face; // per face index: the polygon of the file it comes from
  Repairs repairs;
};

inline bool zero_area(const Mesh& m, Mesh::Face_index f)
{
  const auto h = m.halfedge(f);
  const K::Point_3 &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
  const double longest = std::max({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)});
  return !(CGAL::cross_product(b - a, c - a).squared_length() > 1e-20 * longest * longest);
}

// The polygons of `soup` as triangles: corners repeated in a row dropped, polygons with
// fewer than three distinct corners removed, polygons with more triangulated, each by the
// minimal-area triangulation of its outline (PMP::triangulate_hole_polyline; the CDT of
// PMP::triangulate_faces crashed on a degenerate polygon the fuzzer made), a fan if that
// finds none. Every triangle keeps the index of its polygon in the file.
inline Triangle_soup triangulate_polygons(Polygon_soup& soup, Repairs& r)
{
  Triangle_soup t;
  t.triangles.reserve(soup.number_of_polygons());
  t.origin.reserve(soup.number_of_polygons());
  std::vector<std::size_t> p, sorted;
  std::vector<K::Point_3> outline;
  std::vector<CGAL::Triple<int, int, int>> patch;
  for(std::size_t i = 0; i < soup.number_of_polygons(); ++i)
  {
    p.assign(soup.corners.begin() + std::ptrdiff_t(soup.first[i]), soup.corners.begin() + std::ptrdiff_t(soup.first[i + 1]));
    p.erase(std::unique(p.begin(), p.end()), p.end()); // a corner repeated in a row
    while(p.size() > 1 && p.front() == p.back()) p.pop_back();
    sorted = p;
    std::sort(sorted.begin(), sorted.end());
    if(p.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) { ++r.removed_degenerate_polygons; continue; }
    if(p.size() == 3)
    {
      t.triangles.push_back({p[0], p[1], p[2]});
      t.origin.push_back(i);
      continue;
    }
    ++r.triangulated_polygons;
    outline.clear();
    for(std::size_t v : p) outline.push_back(soup.points[v]);
    patch.clear();
    CGAL::Polygon_mesh_processing::triangulate_hole_polyline(outline, std::back_inserter(patch));
    if(patch.size() + 2 != p.size())
    {
      patch.clear();
      for(std::size_t k = 1; k + 1 < p.size(); ++k) patch.emplace_back(0, int(k), int(k + 1));
    }
    for(const auto& tri : patch)
    {
      // corners in the order of the outline: the orientation of the polygon
      std::array<int, 3> c = {tri.first, tri.second, tri.third};
      std::sort(c.begin(), c.end());
      t.triangles.push_back({p[std::size_t(c[0])], p[std::size_t(c[1])], p[std::size_t(c[2])]});
      t.origin.push_back(i);
    }
  }
  t.points.swap(soup.points);
  soup = Polygon_soup();
  return t;
}

// The soup `soup` read from `path` as a clean triangle mesh, or Input_error with the
// reason; `soup` is consumed.
inline Input_mesh repair_polygon_soup_into_mesh(Polygon_soup&& soup, const std::string& path)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Input_mesh in;
  Repairs& r = in.repairs;
  r.merged_duplicate_points = merge_duplicate_points(soup.points, soup.corners);
  Triangle_soup t = triangulate_polygons(soup, r);
  if(t.triangles.empty())
    throw Input_error("'" + path + "' has no face with three distinct corners");
  // the same triangle twice (an STL that stores some triangles twice, with either
  // orientation): the first is kept
  r.merged_duplicate_polygons = merge_duplicate_triangles(t);
  if(t.triangles.size() >= std::size_t(no_corner) / 3)
    throw Input_error("'" + path + "' has " + std::to_string(t.triangles.size()) + " triangles, more than a Surface_mesh can index");
  // neighbours near in memory: the pipeline runs at the speed of the memory otherwise
  // on meshes larger than the cache; `origin` follows the triangles
  auto sort_spatially = [&t] {
    const std::vector<std::size_t> before_sort = CGAL::Surface_mesh_patch_layout::sort_polygon_soup_spatially(t.points, t.triangles);
    std::vector<std::size_t> sorted_origin(t.origin.size());
    for(std::size_t k = 0; k < before_sort.size(); ++k) sorted_origin[k] = t.origin[before_sort[k]];
    t.origin.swap(sorted_origin);
    return before_sort;
  };
  const std::vector<std::size_t> before_sort = sort_spatially();
  // on the heap: freed before the repair and the build need the memory
  std::unique_ptr<Corners_of_points> corners = std::make_unique<Corners_of_points>(t);
  r.split_non_manifold_edges = count_non_manifold_edges(t, *corners);
  const bool repaired_topology = !is_oriented_manifold(t, *corners);
  if(repaired_topology)
  {
    // edges shared by more than two faces, fans joined at a vertex, orientations that
    // disagree: orient_polygon_soup() reorients and duplicates points until every
    // surface is an oriented manifold of its own. It orients each surface like its first
    // triangle: given in the file's order, so that it is the file's first triangle.
    corners.reset();
    std::vector<std::array<std::size_t, 3>> in_file_order(t.triangles.size());
    for(std::size_t k = 0; k < before_sort.size(); ++k) in_file_order[before_sort[k]] = t.triangles[k];
    const std::size_t before_orient = t.points.size();
    PMP::orient_polygon_soup(t.points, in_file_order);
    r.split_non_manifold_vertices = t.points.size() - before_orient;
    for(std::size_t k = 0; k < before_sort.size(); ++k) t.triangles[k] = in_file_order[before_sort[k]];
    std::vector<std::array<std::size_t, 3>>().swap(in_file_order);
    sort_spatially(); // the points made by the split too
    corners = std::make_unique<Corners_of_points>(t);
    if(!is_oriented_manifold(t, *corners))
      throw Input_error("'" + path + "' cannot be made an oriented manifold surface");
  }
  r.removed_isolated_vertices = build_surface_mesh(t, *corners, in.mesh);
  corners.reset();
  in.input_face.swap(t.origin); // faces are created in triangle order
  t = Triangle_soup();

  // zero-area faces (collinear corners): removed by collapsing their short or flipping their long edge
  std::size_t degenerate = 0;
  for(auto f : in.mesh.faces()) if(zero_area(in.mesh, f)) ++degenerate;
  if(degenerate > 0)
  {
    auto input_face = in.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:input_face").first;
    for(auto f : in.mesh.faces()) input_face[f] = in.input_face[f.idx()];
    PMP::remove_degenerate_faces(in.mesh);
    for(auto f : in.mesh.faces())
      if(zero_area(in.mesh, f))
        throw Input_error("'" + path + "' has faces of zero area that could not be removed");
    r.removed_zero_area_faces = degenerate;
    r.removed_isolated_vertices += PMP::remove_isolated_vertices(in.mesh);
    if(in.mesh.number_of_faces() == 0)
      throw Input_error("'" + path + "' has no face left after removing the degenerate ones");
    in.mesh.collect_garbage();
    in.input_face.clear();
    for(auto f : in.mesh.faces()) in.input_face.push_back(input_face[f]);
    in.mesh.remove_property_map(input_face);
  }
  // the repairs can leave a broken halfedge structure on some tiny degenerate inputs
  // (found by the fuzzer); say so here rather than from the first step of the pipeline
  if((repaired_topology || degenerate > 0) && !in.mesh.is_valid(false))
    throw Input_error("'" + path + "' could not be repaired into a valid mesh (CGAL::Surface_mesh::is_valid() fails)");
  return in;
}

inline Input_mesh read_input(const std::string& path)
{
  return repair_polygon_soup_into_mesh(read_polygon_file(path), path);
}

} // namespace tool

#endif
