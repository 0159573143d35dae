// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The cells of a patch layout (paper §2, §4.3): one face patch per region, bounded by its
// offset, border and closing node curves; one fillet per feature edge that got an offset
// curve, bounded by its offset curves and node curves; one node patch per group of nodes
// joined by edges that got no fillet, bounded by its node curves.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_CELLS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_CELLS_H

#include <CGAL/Surface_mesh_patch_layout/Feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>

#include <CGAL/Union_find.h>

#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The cells of `layout` (whose curves are complete) and the feature edges that got no
// fillet, in `layout.cells` and `layout.edges_not_offset`.
template <class TriangleMesh, class Layout>
void make_cells(const Feature_graph<TriangleMesh>& graph, Layout& layout)
{
  typedef typename Layout::Cell Cell;
  layout.cells.clear();
  layout.edges_not_offset.clear();
  // the curves of each region, each edge, by one pass over the curves
  std::vector<std::vector<std::size_t>> of_region(graph.regions.size()), of_edge(graph.edges.size());
  std::vector<char> offset(graph.edges.size(), 0);
  for(std::size_t i = 0; i < layout.curves.size(); ++i)
  {
    const auto& c = layout.curves[i];
    if(c.region != Layout::none) of_region[c.region].push_back(i); // its offset, border and closing node curves
    if((c.type == Layout_curve_type::OFFSET || c.type == Layout_curve_type::NODE) && c.edge != Layout::none)
    {
      of_edge[c.edge].push_back(i);
      if(c.type == Layout_curve_type::OFFSET) offset[c.edge] = 1;
    }
    if(c.fillet != Layout::none) of_edge[c.fillet].push_back(i); // where the fillet ends on the border, or a seam
  }
  // face patches
  for(std::size_t r = 0; r < graph.regions.size(); ++r)
  {
    // A region bounded by feature edges but with no curve of its own has no flat part the
    // rays reached (a region of a user graph that is all blend): its faces belong to the
    // fillets and node patches around it. A region with no boundary at all (a closed
    // component, a sphere) is one face patch.
    if(of_region[r].empty() && !graph.regions[r].boundary_cycles.empty()) continue;
    Cell cell;
    cell.type = Cell_type::FACE_PATCH;
    cell.source = r;
    chain_into_cycles(layout, of_region[r], cell.boundary);
    layout.cells.push_back(cell);
  }
  // fillets
  for(std::size_t e = 0; e < graph.edges.size(); ++e)
  {
    if(graph.edges[e].is_border()) continue;
    if(!offset[e]) { layout.edges_not_offset.push_back(e); continue; }
    Cell cell;
    cell.type = Cell_type::FILLET;
    cell.source = e;
    chain_into_cycles(layout, of_edge[e], cell.boundary);
    layout.cells.push_back(cell);
  }
  // node patches: nodes joined by edges that got no fillet form one patch, named by its
  // first node
  typedef CGAL::Union_find<std::size_t> Groups;
  Groups groups;
  std::vector<typename Groups::handle> handle;
  handle.reserve(graph.nodes.size());
  for(std::size_t n = 0; n < graph.nodes.size(); ++n) handle.push_back(groups.make_set(n));
  for(std::size_t e : layout.edges_not_offset)
    if(!graph.edges[e].is_closed()) groups.unify_sets(handle[graph.edges[e].source_node], handle[graph.edges[e].target_node]);
  std::vector<std::size_t> first_node(graph.nodes.size(), Layout::none); // of each group, by its representative's node
  std::map<std::size_t, std::vector<std::size_t>> curves_of_group;       // by first node
  for(std::size_t n = 0; n < graph.nodes.size(); ++n)
  {
    std::size_t& first = first_node[*groups.find(handle[n])];
    if(first == Layout::none) first = n;
    curves_of_group[first];
  }
  for(std::size_t i = 0; i < layout.curves.size(); ++i)
  {
    const auto& c = layout.curves[i];
    const bool between_face_patch_and_fillet = c.region != Layout::none && c.edge != Layout::none;
    const bool between_two_fillets = c.fillet != Layout::none; // a seam
    if(c.type == Layout_curve_type::NODE && !between_face_patch_and_fillet && !between_two_fillets)
      curves_of_group[first_node[*groups.find(handle[c.node])]].push_back(i);
  }
  for(const auto& g : curves_of_group)
  {
    if(g.second.empty()) continue; // nodes where fillets end on the border: no node patch
    Cell cell;
    cell.type = Cell_type::NODE_PATCH;
    cell.source = g.first;
    chain_into_cycles(layout, g.second, cell.boundary);
    layout.cells.push_back(cell);
  }
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
