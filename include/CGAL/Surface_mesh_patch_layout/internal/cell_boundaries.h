// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CELL_BOUNDARIES_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_CELL_BOUNDARIES_H

#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// A stretch of a cell's boundary along which the cell has one neighbour: consecutive
// boundary halfedges of the cell (each in a face of the cell) whose opposite faces lie in
// the same other cell, or on the mesh border (`cell` is then `no_cell`).
template <class Halfedge>
struct Boundary_run
{
  static constexpr std::size_t no_cell = std::size_t(-1);
  std::size_t cell = no_cell;
  double length = 0;
  double angle_times_length = 0; // the signed dihedral angles of its edges, weighted by their lengths
  std::vector<Halfedge> halfedges; // in the order of the walk
};

// The signed dihedral angle across the edge of `h` between the face of `h` and the face of
// its opposite, from their unit normals: positive where the edge is convex (the normals
// turn away from each other about the direction of `h`), in [-pi, pi].
inline double signed_dihedral_angle(const Vec3& normal_of_h, const Vec3& normal_of_opposite, const Vec3& direction_of_h)
{
  return std::atan2(dot(cross(normal_of_h, normal_of_opposite), normalized(direction_of_h)),
                    dot(normal_of_h, normal_of_opposite));
}

// The boundary of every cell of a labelled mesh, as closed loops of runs. A loop is walked
// with the cell on its left (each halfedge in a face of the cell, its next boundary
// halfedge found by turning about the target vertex through the cell's faces); a loop
// starts where its neighbour changes (a loop with one neighbour is one run), and the loops
// of a cell come longest first. `cell_of(f)` is the cell of face `f`; `point(v)` the
// position of vertex `v` as a Vec3.
template <class TriangleMesh, class CellOf, class PointOf>
std::vector<std::vector<std::vector<Boundary_run<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>>>>
cell_boundaries(const TriangleMesh& tm, std::size_t number_of_cells, const CellOf& cell_of, const PointOf& point)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;
  typedef typename Graph_traits::face_descriptor face_descriptor;
  typedef Boundary_run<halfedge_descriptor> Run;
  const std::size_t no_cell = Run::no_cell;

  auto neighbour = [&](halfedge_descriptor h) {
    const face_descriptor g = face(opposite(h, tm), tm);
    return g == Graph_traits::null_face() ? no_cell : std::size_t(cell_of(g));
  };
  // h lies in a face of its cell; it bounds the cell where the other side is not in it
  auto bounds = [&](halfedge_descriptor h) { return neighbour(h) != std::size_t(cell_of(face(h, tm))); };
  auto unit_normal = [&](face_descriptor f) {
    const halfedge_descriptor hf = halfedge(f, tm);
    const Vec3 a = point(source(hf, tm));
    return normalized(cross(point(target(hf, tm)) - a, point(target(next(hf, tm), tm)) - a));
  };

  std::vector<std::vector<std::vector<Run>>> loops(number_of_cells);
  std::vector<bool> walked(num_halfedges(tm), false);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm);
  for(halfedge_descriptor start : halfedges(tm))
  {
    if(is_border(start, tm) || walked[get(him, start)] || !bounds(start)) continue;
    const std::size_t c = std::size_t(cell_of(face(start, tm)));
    std::vector<Run> loop;
    halfedge_descriptor h = start;
    do
    {
      walked[get(him, h)] = true;
      const std::size_t n = neighbour(h);
      if(loop.empty() || loop.back().cell != n)
      {
        loop.emplace_back();
        loop.back().cell = n;
      }
      Run& run = loop.back();
      const Vec3 a = point(source(h, tm)), b = point(target(h, tm));
      const double len = distance(a, b);
      run.length += len;
      if(n != no_cell)
        run.angle_times_length += len * signed_dihedral_angle(unit_normal(face(h, tm)), unit_normal(face(opposite(h, tm), tm)), b - a);
      run.halfedges.push_back(h);
      // the next boundary halfedge of the cell about the target of h
      halfedge_descriptor g = next(h, tm);
      while(!bounds(g))
      {
        g = next(opposite(g, tm), tm);
        if(g == next(h, tm)) break; // a vertex whose faces are all in the cell (cannot happen for a boundary halfedge)
      }
      h = g;
    } while(h != start && !walked[get(him, h)]);
    // the walk began in the middle of a run: join its last run to its first
    if(loop.size() > 1 && loop.front().cell == loop.back().cell)
    {
      Run& last = loop.back();
      last.length += loop.front().length;
      last.angle_times_length += loop.front().angle_times_length;
      last.halfedges.insert(last.halfedges.end(), loop.front().halfedges.begin(), loop.front().halfedges.end());
      loop.front() = std::move(last);
      loop.pop_back();
    }
    loops[c].push_back(std::move(loop));
  }
  for(auto& of_cell : loops)
  {
    auto length = [](const std::vector<Run>& loop) {
      double l = 0;
      for(const Run& r : loop) l += r.length;
      return l;
    };
    std::stable_sort(of_cell.begin(), of_cell.end(),
                     [&](const std::vector<Run>& a, const std::vector<Run>& b) { return length(a) > length(b); });
  }
  return loops;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
