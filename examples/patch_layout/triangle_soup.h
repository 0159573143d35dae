// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A triangle soup on its way to a mesh: duplicate points and triangles merged, the
// corners of each point listed, the test whether the soup already is an oriented
// manifold surface, and the Surface_mesh built from it in one pass.
//
// Kept for speed, in flat arrays: CGAL's merge_duplicate_points_in_polygon_soup() keeps a
// std::map of the points, is_polygon_soup_a_polygon_mesh() a std::set of the edges,
// orient_polygon_soup() a set and a flat_map of flat_sets, and polygon_soup_to_polygon_mesh()
// adds one face at a time with Euler::add_face(); on a 2M-triangle soup together they take
// longer than the whole pipeline (pipeline_benchmark, read_and_repair rows). A soup that is
// not an oriented manifold still goes through CGAL's orient_polygon_soup().

#ifndef SMPL_TOOL_TRIANGLE_SOUP_H
#define SMPL_TOOL_TRIANGLE_SOUP_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace tool {

struct Triangle_soup
{
  std::vector<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> origin; // per triangle: the polygon of the file it comes from
};

// Replaces every point by the first point at the same position (exact coordinates; -0
// and +0 are one) and drops the others; returns how many were dropped. `corners` are
// renumbered. A hash table of the point indices: linear time.
template <class Point>
std::size_t merge_duplicate_points(std::vector<Point>& points, std::vector<std::size_t>& corners)
{
  const std::size_t n = points.size();
  if(n == 0) return 0;
  auto bits = [](double d) {
    d += 0.0; // -0 becomes +0
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
  };
  auto hash = [&](const Point& p) {
    std::uint64_t h = bits(p.x()) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ bits(p.y())) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 31) ^ bits(p.z())) * 0x94D049BB133111EBull;
    return h ^ (h >> 32);
  };
  std::size_t size = 16;
  while(size < 2 * n) size *= 2;
  const std::size_t empty = std::size_t(-1);
  std::vector<std::size_t> table(size, empty);
  std::vector<std::size_t> new_index(n);
  std::size_t kept = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point& p = points[i];
    std::size_t slot = std::size_t(hash(p)) & (size - 1);
    while(table[slot] != empty && !(points[table[slot]] == p)) slot = (slot + 1) & (size - 1);
    if(table[slot] == empty)
    {
      // the kept point moves to position `kept`, which is at or before i: the table refers
      // to positions already moved, so it holds the new index
      points[kept] = p;
      table[slot] = kept;
      new_index[i] = kept++;
    }
    else new_index[i] = table[slot];
  }
  points.resize(kept);
  for(std::size_t& c : corners) c = new_index[c];
  return n - kept;
}

// Drops every triangle whose corners are those of an earlier one (in either orientation);
// returns how many were dropped. Triangles are grouped by their smallest corner.
inline std::size_t merge_duplicate_triangles(Triangle_soup& soup)
{
  const std::size_t nt = soup.triangles.size();
  std::vector<std::size_t> start(soup.points.size() + 1, 0);
  for(const auto& t : soup.triangles) ++start[*std::min_element(t.begin(), t.end()) + 1];
  for(std::size_t v = 0; v < soup.points.size(); ++v) start[v + 1] += start[v];
  std::vector<std::size_t> by_smallest(nt);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(std::size_t t = 0; t < nt; ++t) by_smallest[fill[*std::min_element(soup.triangles[t].begin(), soup.triangles[t].end())]++] = t;
  }
  auto sorted = [&](std::size_t t) {
    std::array<std::size_t, 3> c = soup.triangles[t];
    std::sort(c.begin(), c.end());
    return c;
  };
  std::vector<char> duplicate(nt, 0);
  std::size_t dropped = 0;
  for(std::size_t v = 0; v < soup.points.size(); ++v)
    for(std::size_t a = start[v]; a < start[v + 1]; ++a)
      for(std::size_t b = start[v]; b < a; ++b) // triangles in file order within the group
        if(!duplicate[by_smallest[b]] && sorted(by_smallest[a]) == sorted(by_smallest[b]))
        {
          duplicate[by_smallest[a]] = 1;
          ++dropped;
          break;
        }
  if(dropped == 0) return 0;
  std::size_t k = 0;
  for(std::size_t t = 0; t < nt; ++t)
    if(!duplicate[t])
    {
      soup.triangles[k] = soup.triangles[t];
      soup.origin[k++] = soup.origin[t];
    }
  soup.triangles.resize(k);
  soup.origin.resize(k);
  return dropped;
}

inline std::size_t next_point(const Triangle_soup& s, std::size_t c) { return s.triangles[c / 3][(c % 3 + 1) % 3]; }
inline std::size_t previous_point(const Triangle_soup& s, std::size_t c) { return s.triangles[c / 3][(c % 3 + 2) % 3]; }
// a corner of the soup as 3 * triangle + position; 32 bits, as Surface_mesh's indices
typedef std::uint32_t Corner;
constexpr Corner no_corner = Corner(-1);
inline Corner next_corner(Corner c) { return 3 * (c / 3) + (c % 3 + 1) % 3; }
inline Corner previous_corner(Corner c) { return 3 * (c / 3) + (c % 3 + 2) % 3; }

// The corners of a triangle soup grouped by their point: those of point v are
// corner[start[v]] .. corner[start[v + 1] - 1]. And per corner, the twin of its edge
// (from its point to the next): a corner whose edge goes the other way, or no_corner.
// The soup has fewer than 2^32 / 3 triangles (as a Surface_mesh of it must).
struct Corners_of_points
{
  std::vector<std::size_t> start;
  std::vector<Corner> corner, twin;

  explicit Corners_of_points(const Triangle_soup& soup)
    : start(soup.points.size() + 1, 0), corner(3 * soup.triangles.size()), twin(3 * soup.triangles.size(), no_corner)
  {
    for(const auto& t : soup.triangles)
      for(std::size_t v : t) ++start[v + 1];
    for(std::size_t v = 0; v < soup.points.size(); ++v) start[v + 1] += start[v];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(std::size_t t = 0; t < soup.triangles.size(); ++t)
      for(std::size_t k = 0; k < 3; ++k) corner[fill[soup.triangles[t][k]]++] = Corner(3 * t + k);
    for(Corner c = 0; c < twin.size(); ++c)
    {
      // the edge u -> w of c is reversed in a corner of w whose next point is u
      const std::size_t u = soup.triangles[c / 3][c % 3], w = next_point(soup, c);
      for(std::size_t i = start[w]; i < start[w + 1]; ++i)
        if(next_point(soup, corner[i]) == u) { twin[c] = corner[i]; break; }
    }
  }
};

// The number of edges that more than two triangles share.
inline std::size_t count_non_manifold_edges(const Triangle_soup& s, const Corners_of_points& cp)
{
  std::size_t count = 0;
  std::vector<std::size_t> others; // the other ends of the edges at v, once per triangle
  for(std::size_t v = 0; v + 1 < cp.start.size(); ++v)
  {
    others.clear();
    for(std::size_t i = cp.start[v]; i < cp.start[v + 1]; ++i)
      for(std::size_t w : {next_point(s, cp.corner[i]), previous_point(s, cp.corner[i])})
        if(w > v) others.push_back(w); // each edge counted at its smaller end
    std::sort(others.begin(), others.end());
    for(std::size_t k = 0; k < others.size();)
    {
      std::size_t end = k + 1;
      while(end < others.size() && others[end] == others[k]) ++end;
      if(end - k > 2) ++count;
      k = end;
    }
  }
  return count;
}

// Whether the soup is an oriented manifold surface, possibly with border: no triangle
// has a corner twice, every directed edge belongs to at most one triangle (so an edge to
// at most two, which go through it in opposite directions), and the triangles around
// each point form one fan. Linear time in the number of corners, up to the degree of
// the points.
inline bool is_oriented_manifold(const Triangle_soup& s, const Corners_of_points& cp)
{
  for(const auto& t : s.triangles)
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
  std::vector<std::size_t> ends;
  for(std::size_t v = 0; v + 1 < cp.start.size(); ++v)
  {
    const std::size_t b = cp.start[v], e = cp.start[v + 1];
    if(b == e) continue;
    for(int side = 0; side < 2; ++side) // the next points of v's corners distinct, then the previous ones
    {
      ends.clear();
      for(std::size_t i = b; i < e; ++i) ends.push_back(side == 0 ? next_point(s, cp.corner[i]) : previous_point(s, cp.corner[i]));
      std::sort(ends.begin(), ends.end());
      if(std::adjacent_find(ends.begin(), ends.end()) != ends.end()) return false;
    }
    // one fan: from a corner with no triangle before it (or any, if the fan is closed),
    // the triangles after it reach every corner of v; the triangle before corner c is
    // across the edge into v, the one after it across the edge out of v
    Corner first = cp.corner[b];
    std::size_t open_ends = 0;
    for(std::size_t i = b; i < e; ++i)
      if(cp.twin[previous_corner(cp.corner[i])] == no_corner)
      {
        first = cp.corner[i];
        ++open_ends;
      }
    if(open_ends > 1) return false;
    std::size_t reached = 1;
    for(Corner c = cp.twin[first]; c != no_corner && next_corner(c) != first; c = cp.twin[next_corner(c)])
      if(++reached > e - b) return false;
    if(reached != e - b) return false;
  }
  return true;
}

// Builds `mesh` (empty) from an oriented manifold soup (is_oriented_manifold()): a vertex
// per point some triangle uses, in the order of the points, and a face per triangle, in
// their order. Returns the number of points no triangle uses, which get no vertex.
template <class Point>
std::size_t build_surface_mesh(const Triangle_soup& s, const Corners_of_points& cp, CGAL::Surface_mesh<Point>& mesh)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  const std::size_t np = s.points.size(), nt = s.triangles.size();
  std::size_t used = 0;
  for(std::size_t v = 0; v < np; ++v) used += cp.start[v + 1] > cp.start[v] ? 1 : 0;
  std::size_t border = 0; // corners whose edge has no triangle on its other side
  for(std::size_t c = 0; c < 3 * nt; ++c) border += cp.twin[c] == no_corner ? 1 : 0;
  mesh.reserve(typename Mesh::size_type(used), typename Mesh::size_type((3 * nt + border) / 2), typename Mesh::size_type(nt));
  std::vector<Vertex> vertex(np);
  for(std::size_t v = 0; v < np; ++v)
    if(cp.start[v + 1] > cp.start[v]) vertex[v] = mesh.add_vertex(s.points[v]);
  // edges in the order of the corners, each with its twin's halfedge; the order and the
  // directions are those of Euler::add_face() on the triangles in their order
  std::vector<Halfedge> halfedge(3 * nt); // per corner: the halfedge from its point to the next (null: not made yet)
  for(std::size_t c = 0; c < 3 * nt; ++c)
  {
    if(halfedge[c] != Halfedge()) continue;
    const Halfedge h = mesh.add_edge(vertex[s.triangles[c / 3][c % 3]], vertex[next_point(s, c)]);
    halfedge[c] = h;
    if(cp.twin[c] != no_corner) halfedge[cp.twin[c]] = mesh.opposite(h);
    else mesh.set_face(mesh.opposite(h), Mesh::null_face());
  }
  for(std::size_t t = 0; t < nt; ++t)
  {
    const auto f = mesh.add_face();
    for(std::size_t k = 0; k < 3; ++k)
    {
      const Halfedge h = halfedge[3 * t + k];
      mesh.set_face(h, f);
      mesh.set_next(h, halfedge[3 * t + (k + 1) % 3]);
      mesh.set_halfedge(mesh.target(h), h);
    }
    mesh.set_halfedge(f, halfedge[3 * t + 2]); // the edge into the first corner, as Euler::add_face() sets it
  }
  // the border: the border halfedge into a point is followed by the border halfedge out
  // of it, the twin of the edge into the point with no triangle on its other side; a
  // vertex on the border keeps its border halfedge (as Euler::add_face() does)
  for(std::size_t c = 0; c < 3 * nt; ++c)
  {
    if(cp.twin[c] != no_corner) continue;
    const Halfedge b = mesh.opposite(halfedge[c]);
    const std::size_t v = s.triangles[c / 3][c % 3]; // the target of b
    for(std::size_t i = cp.start[v]; i < cp.start[v + 1]; ++i)
      if(cp.twin[previous_corner(cp.corner[i])] == no_corner) // the edge into v on the border
      {
        mesh.set_next(b, mesh.opposite(halfedge[previous_corner(cp.corner[i])]));
        break;
      }
    mesh.set_halfedge(vertex[v], b);
  }
  return np - used;
}

} // namespace tool

#endif
