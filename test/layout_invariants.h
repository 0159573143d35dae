// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every patch layout must satisfy, whatever the input: cut along the layout, every
// face is in exactly one cell, every cell is one connected set of faces and no cell is
// empty, every curve was inserted, open curves end at offset nodes, and curves touch
// each other only at offset nodes.

#ifndef SMPL_TEST_LAYOUT_INVARIANTS_H
#define SMPL_TEST_LAYOUT_INVARIANTS_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace invariants {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Face_index face_descriptor;

// Whether the faces of each label form one connected piece (edge-adjacent).
inline bool cells_connected(const Mesh& m, const std::vector<std::size_t>& patch)
{
  std::vector<char> seen(m.number_of_faces(), 0);
  std::set<std::size_t> started;
  for(face_descriptor f : m.faces())
  {
    if(seen[f]) continue;
    if(!started.insert(patch[f]).second) return false; // a second piece of this cell
    std::vector<face_descriptor> stack(1, f);
    seen[f] = 1;
    while(!stack.empty())
    {
      const face_descriptor x = stack.back();
      stack.pop_back();
      for(auto h : halfedges_around_face(m.halfedge(x), m))
      {
        const face_descriptor y = m.face(m.opposite(h));
        if(y != Mesh::null_face() && !seen[y] && patch[y] == patch[x]) { seen[y] = 1; stack.push_back(y); }
      }
    }
  }
  return true;
}

// The first pair of curves of `layout` that touch (come within a hundredth of an edge
// length) farther than an edge length from the offset nodes, as "i and j", or "" if
// none: crossing curves, or a curve running into another one, make cells that no cycle
// of curves bounds.
template <class Layout>
std::string curves_touching_away_from_offset_nodes(const Mesh& input, const Layout& layout)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  double h = 0;
  for(auto e : input.edges()) h += CGAL::to_double(PMP::edge_length(e, input));
  h /= double(input.number_of_edges());
  // two curves that leave an offset node at a small angle run within a hair of each other
  // for up to about an edge length (they are drawn at the resolution of the mesh)
  const double touch = 1e-2 * h, near_node = h;
  std::vector<K::Point_3> nodes;
  for(const auto& o : layout.offset_nodes) nodes.push_back(PMP::construct_point(o.location, input));
  std::vector<std::vector<K::Segment_3>> segments(layout.curves.size());
  std::vector<CGAL::Bbox_3> boxes(layout.curves.size());
  for(std::size_t i = 0; i < layout.curves.size(); ++i)
  {
    const auto& c = layout.curves[i];
    std::vector<K::Point_3> p;
    for(const auto& l : c.locations) p.push_back(PMP::construct_point(l, input));
    if(c.closed && p.size() > 2) p.push_back(p.front());
    for(std::size_t k = 0; k + 1 < p.size(); ++k)
      if(p[k] != p[k + 1]) { segments[i].emplace_back(p[k], p[k + 1]); boxes[i] += segments[i].back().bbox(); }
  }
  auto near_offset_node = [&](const K::Segment_3& a, const K::Segment_3& b) {
    for(const K::Point_3& q : nodes)
      if(CGAL::squared_distance(q, a) < near_node * near_node && CGAL::squared_distance(q, b) < near_node * near_node) return true;
    return false;
  };
  auto grown = [&](CGAL::Bbox_3 b) { return CGAL::Bbox_3(b.xmin() - touch, b.ymin() - touch, b.zmin() - touch, b.xmax() + touch, b.ymax() + touch, b.zmax() + touch); };
  for(std::size_t i = 0; i < segments.size(); ++i)
    for(std::size_t j = i + 1; j < segments.size(); ++j)
    {
      // the two sides of a crease are one line of the mesh by definition (each bounds the
      // cells on its own side); any other pair must not touch
      const auto &ci = layout.curves[i], &cj = layout.curves[j];
      const auto crease = CGAL::Surface_mesh_patch_layout::Layout_curve_type::CREASE;
      if(ci.type == crease && cj.type == crease && ci.edge == cj.edge && ci.side != cj.side) continue;
      if(!CGAL::do_overlap(grown(boxes[i]), boxes[j])) continue;
      for(const K::Segment_3& a : segments[i])
      {
        const CGAL::Bbox_3 ba = grown(a.bbox());
        for(const K::Segment_3& b : segments[j])
          if(CGAL::do_overlap(ba, b.bbox()) && CGAL::squared_distance(a, b) < touch * touch && !near_offset_node(a, b))
            return std::to_string(i) + " and " + std::to_string(j);
      }
    }
  return "";
}

// Checks the invariants (gtest failures, `what` names the case) on a copy of `input`.
inline void expect_layout_invariants(const Mesh& input, const CGAL::Surface_mesh_patch_layout::Feature_graph<Mesh>& graph,
                                     const CGAL::Surface_mesh_patch_layout::Patch_layout<Mesh, K::FT>& layout,
                                     const std::string& what)
{
  namespace PL = CGAL::Surface_mesh_patch_layout;
  namespace PMP = CGAL::Polygon_mesh_processing;
  const CGAL::Bbox_3 box = PMP::bbox(input);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  // open curves end at offset nodes
  for(std::size_t i = 0; i < layout.curves.size(); ++i)
  {
    const auto& c = layout.curves[i];
    if(c.closed || c.type == PL::Layout_curve_type::BORDER || c.locations.empty()) continue;
    ASSERT_LT(c.start, layout.offset_nodes.size()) << what << ": curve " << i << " does not start at an offset node";
    ASSERT_LT(c.end, layout.offset_nodes.size()) << what << ": curve " << i << " does not end at an offset node";
    const auto p = [&](const PL::Patch_layout<Mesh, K::FT>::Face_location& l) { return PMP::construct_point(l, input); };
    EXPECT_LT(std::sqrt(CGAL::squared_distance(p(c.locations.front()), p(layout.offset_nodes[c.start].location))), 1e-9 * diagonal)
      << what << ": curve " << i;
    EXPECT_LT(std::sqrt(CGAL::squared_distance(p(c.locations.back()), p(layout.offset_nodes[c.end].location))), 1e-9 * diagonal)
      << what << ": curve " << i;
  }
  EXPECT_EQ(curves_touching_away_from_offset_nodes(input, layout), "") << what << ": curves that touch away from offset nodes";
  // cut: every face in one cell, cells connected and none empty, every curve inserted
  Mesh m = input;
  auto patch = m.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = m.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = m.add_property_map<face_descriptor, std::size_t>("f:source").first;
  const std::size_t not_inserted = PL::split_along_patch_layout(m, graph, layout, patch, type, source);
  EXPECT_EQ(not_inserted, 0u) << what << ": curve pieces not inserted";
  std::vector<std::size_t> label;
  std::set<std::size_t> used;
  for(face_descriptor f : m.faces())
  {
    ASSERT_LT(patch[f], layout.cells.size()) << what << ": a face in no cell";
    label.push_back(patch[f]);
    used.insert(patch[f]);
  }
  EXPECT_EQ(used.size(), layout.cells.size()) << what << ": empty cells";
  EXPECT_TRUE(cells_connected(m, label)) << what << ": a cell in several pieces";
}

} // namespace invariants

#endif
