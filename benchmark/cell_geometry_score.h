// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cells' fitted geometry (fit_cell_geometry()) scored against the geometry of the B-rep
// surfaces they matched (NAME.brep, written by scripts/brep_geometry.py from the B-rep
// model): the surface types of the face patches and their parameters, the fillet radii,
// the two end radii of variable-radius fillets, and the neighbours of the cells against
// the adjacency of the surfaces.

#ifndef SMPL_BENCHMARK_CELL_GEOMETRY_SCORE_H
#define SMPL_BENCHMARK_CELL_GEOMETRY_SCORE_H

#include "brep_scoring.h"

#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace scoring {

struct Geometry_score
{
  std::size_t faces = 0, faces_typed = 0;               // matched face surfaces, and those of the B-rep's type
  double plane_normal_deg = 0, round_radius = 0, cone_half_angle_deg = 0; // largest errors (radius relative)
  std::size_t planes = 0, rounds = 0, cones = 0;
  std::vector<double> fillet_radius;                    // relative errors of the constant-radius fillets
  std::vector<double> end_radius;                       // of the variable-radius ones: the larger end error of each
  // B-rep adjacencies (a shared boundary longer than an edge or so) among matched
  // surfaces; those whose cells are neighbours; cells sharing more than that
  // whose surfaces are not adjacent
  std::size_t adjacent = 0, adjacent_found = 0, extra = 0;
};

inline const char* brep_kind_of(CGAL::Surface_mesh_patch_layout::Surface_type t)
{
  using T = CGAL::Surface_mesh_patch_layout::Surface_type;
  switch(t)
  {
    case T::PLANE: return "plane";
    case T::CYLINDER: return "cylinder";
    case T::CONE: return "cone";
    case T::SPHERE: return "sphere";
    case T::TORUS: return "torus";
    default: return "bspline";
  }
}

inline double angle_deg(const K::Vector_3& a, const K::Vector_3& b)
{
  const double c = std::abs(CGAL::to_double(a * b)) / std::sqrt(CGAL::to_double(a.squared_length() * b.squared_length()));
  return std::acos(std::min(1., c)) * 180 / CGAL_PI;
}

// The larger relative error of the two end radii of fillet cell c, a variable-radius one,
// against B-rep surface s: against the surface's radius where the cell's spine ends (its
// node patches need not end where the B-rep's corner blends do), or, where the surface has
// no radius profile, against its end radii, the spine running either way.
template <typename Cell>
double end_radius_error(const Cell& c, const Brep_surface& s)
{
  const double a0 = std::abs(c.end_radii[0]), a1 = std::abs(c.end_radii[1]);
  if(s.profile_centre.size() >= 2 && c.spine.size() >= 2)
  {
    const double r0 = radius_near(s, c.spine.front()), r1 = radius_near(s, c.spine.back());
    return std::max(std::abs(a0 - r0) / r0, std::abs(a1 - r1) / r1);
  }
  const double e0 = s.end_radius[0], e1 = s.end_radius[1];
  const double same = std::max(std::abs(a0 - e0) / e0, std::abs(a1 - e1) / e1);
  const double swapped = std::max(std::abs(a0 - e1) / e1, std::abs(a1 - e0) / e0);
  return std::min(same, swapped);
}

// input: the part's mesh with its ground truth `surface` and `cls` per face; `match`: the cell
// matched to each B-rep surface (score_partition()); `cells`: fit_cell_geometry() of the
// layout's cells.
inline Geometry_score score_cell_geometry(const Mesh& input, const std::vector<int>& surface, const std::vector<int>& cls,
                                          const std::map<int, std::size_t>& match,
                                          const std::vector<CGAL::Surface_mesh_patch_layout::Cell_geometry<K>>& cells,
                                          const std::map<int, Brep_surface>& brep)
{
  using CGAL::Surface_mesh_patch_layout::Cell_type;
  Geometry_score g;
  for(const auto& m : match)
  {
    const auto b = brep.find(m.first);
    if(b == brep.end() || m.second >= cells.size()) continue;
    const Brep_surface& s = b->second;
    const auto& c = cells[m.second];
    if(s.cls == 0 && c.type == Cell_type::FACE_PATCH)
    {
      ++g.faces;
      if(s.kind != brep_kind_of(c.surface)) continue;
      ++g.faces_typed;
      if(s.kind == "plane") { ++g.planes; g.plane_normal_deg = std::max(g.plane_normal_deg, angle_deg(s.axis, c.axis)); }
      if(s.kind == "cylinder" || s.kind == "sphere")
      {
        ++g.rounds;
        g.round_radius = std::max(g.round_radius, std::abs(c.radius - s.radius) / s.radius);
      }
      if(s.kind == "cone")
      {
        ++g.cones;
        g.cone_half_angle_deg = std::max(g.cone_half_angle_deg, std::abs(c.half_angle * 180 / CGAL_PI - s.half_angle_deg));
      }
    }
    if(s.cls == 1 && c.type == Cell_type::FILLET && c.blend_radius != 0 && s.radius > 0)
    {
      const double e0 = s.end_radius[0], e1 = s.end_radius[1];
      if(std::abs(e0 - e1) <= 0.05 * std::max(e0, e1))
        g.fillet_radius.push_back(std::abs(std::abs(c.blend_radius) - s.radius) / s.radius);
      else
      {
        g.end_radius.push_back(end_radius_error(c, s));
      }
    }
  }
  // adjacency: B-rep surfaces whose faces share mesh edges, against the matched cells'
  // neighbours. A contact of at most an edge or so (1.5 mean edge lengths) on either side is
  // where the two meet at a point at the mesh's resolution: neither a miss nor an extra. Surfaces on
  // the two sides of a blend cut open by the border (class 4, no defined layout) may be
  // neighbours in the layout.
  const double h = mean_edge_length(input);
  std::map<std::pair<int, int>, double> shared;
  std::map<int, int> class_of;
  for(auto f : input.faces()) class_of[surface[std::size_t(f)]] = cls[std::size_t(f)];
  for(auto e : input.edges())
  {
    const auto hd = input.halfedge(e);
    const auto f = input.face(hd), o = input.face(input.opposite(hd));
    if(f == Mesh::null_face() || o == Mesh::null_face()) continue;
    const int a = surface[std::size_t(f)], b = surface[std::size_t(o)];
    if(a != b)
      shared[std::minmax(a, b)] += std::sqrt(CGAL::to_double(CGAL::squared_distance(input.point(input.source(hd)), input.point(input.target(hd)))));
  }
  std::set<int> beside_cut_open;
  for(const auto& sb : shared)
  {
    if(class_of[sb.first.first] == cut_open_class) beside_cut_open.insert(sb.first.second);
    if(class_of[sb.first.second] == cut_open_class) beside_cut_open.insert(sb.first.first);
  }
  for(auto i = match.begin(); i != match.end(); ++i)
    for(auto j = std::next(i); j != match.end(); ++j)
    {
      const auto it = shared.find(std::minmax(i->first, j->first));
      const double brep_length = it == shared.end() ? 0. : it->second;
      double cell_length = 0;
      for(const auto& x : cells[i->second].neighbors)
        if(x.cell == j->second) cell_length = CGAL::to_double(x.length);
      if(brep_length > 1.5 * h) { ++g.adjacent; if(cell_length > 0) ++g.adjacent_found; }
      else if(cell_length > 1.5 * h && brep_length == 0 && !(beside_cut_open.count(i->first) && beside_cut_open.count(j->first))) ++g.extra;
    }
  return g;
}

inline double median(std::vector<double> v)
{
  if(v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

} // namespace scoring

#endif
