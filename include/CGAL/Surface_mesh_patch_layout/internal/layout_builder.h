// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The construction of a patch layout from a feature graph (paper §4), phase by phase.
// Each phase is a function in a header of its own that takes what it needs and returns
// what it makes; this file passes each result on to the next:
//
//   §4.1 offset nodes   offset_nodes.h        first guesses (nearest flat vertex), merge
//                       rounded_corners.h     reflex corners and large arcs
//                       offset_node_splits.h  splits (figure 7)
//                       corner_refinement.h   convex corners: where tangency lines meet
//                                             (tangency_lines.h, from the rays of blend_rays.h)
//                       fillet_ends.h         sections where fillet radii differ
//   §4.2 offset curves  offset_curves.h       distance functions, hat convolution
//   §4.3 node curves    node_curves.h         and border curves
//   §2   cells          layout_cells.h
//
// Used by compute_patch_layout() in compute_patch_layout.h, which documents the method.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_BUILDER_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_LAYOUT_BUILDER_H

#include <CGAL/Surface_mesh_patch_layout/internal/corner_refinement.h>
#include <CGAL/Surface_mesh_patch_layout/internal/fillet_ends.h>
#include <CGAL/Surface_mesh_patch_layout/internal/layout_cells.h>
#include <CGAL/Surface_mesh_patch_layout/internal/layout_context.h>
#include <CGAL/Surface_mesh_patch_layout/internal/node_curves.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_curves.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_node_splits.h>
#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/rounded_corners.h>

#include <utility>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The patch layout of the context's graph. `support`: the hat's support as a fraction of
// a curve's length; `split_angle`: in radians.
template <class ConcurrencyTag, class Context>
typename Context::Layout build_patch_layout(const Context& ctx, double support, double split_angle)
{
  typedef typename Context::Layout Layout;

  // §4.1: one offset node per (node, region), then the corners made precise. The order
  // matters: the arcs replace offset nodes that are then neither split nor refined; the
  // refinement moves the corners before nearby ones are merged, so that two corners of
  // one face a short edge apart stay two; fillet ends need the merged corners.
  Offset_nodes<Layout> nodes = first_offset_nodes(ctx);
  nodes = round_corners<ConcurrencyTag>(ctx, std::move(nodes));
  nodes.split = find_splits(ctx, nodes, split_angle);
  Refined_offset_nodes<Layout> refined = refine_corners(ctx, std::move(nodes));
  nodes = merge_coinciding_offset_nodes(ctx, std::move(refined.nodes));
  nodes = place_fillet_ends(ctx, std::move(nodes), refined.lines);

  // §4.2: the offset curves, which add the offset nodes of their split ends
  Offset_curves<Layout> offset = compute_offset_curves<ConcurrencyTag>(ctx, nodes, support);

  Layout layout;
  layout.offset_nodes = nodes.nodes;
  layout.offset_nodes.insert(layout.offset_nodes.end(), offset.split_ends.begin(), offset.split_ends.end());
  layout.curves = offset.curves; // first, so that their indices are those of `offset`

  // §4.3: border curves, then node curves
  for(auto& c : border_curves(ctx, nodes, layout.offset_nodes)) layout.curves.push_back(std::move(c));
  for(auto& c : node_curves(ctx, nodes, offset, layout.offset_nodes)) layout.curves.push_back(std::move(c));

  make_cells(ctx.graph(), layout);
  return layout;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
