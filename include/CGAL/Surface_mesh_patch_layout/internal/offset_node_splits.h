// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Split offset nodes (paper §4.3, figure 7 right): where the two edges of a region at a
// node run on nearly straight, the corner of its face patch is lost in the blur, and the
// offset node is split in two, one end for each edge's offset curve, joined by a node
// curve.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_OFFSET_NODE_SPLITS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_INTERNAL_OFFSET_NODE_SPLITS_H

#include <CGAL/Surface_mesh_patch_layout/internal/offset_nodes.h>
#include <CGAL/Surface_mesh_patch_layout/internal/vec3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {
namespace internal {

// The (node, region) pairs whose two bounding edges leave the node at an angle above
// `split_angle` (radians), but for rounded corners, tiny edges (whose direction is
// noise) and the region between two fillets that end side by side on the border (on a
// mesh cut along its creases: on a crease, as where a tangent seam runs into a filleted
// outline that goes on straight): there is no node blend there, the fillets meet along a
// seam from the border to the region's one corner (see node_curves.h).
template <class Context>
std::set<Node_region> find_splits(const Context& ctx, const Offset_nodes<typename Context::Layout>& nodes, double split_angle)
{
  std::set<Node_region> split;
  const auto& graph = ctx.graph();
  for(std::size_t n = 0; n < graph.nodes.size(); ++n)
    for(std::size_t r : graph.nodes[n].regions)
    {
      std::vector<std::size_t> bounding;
      for(std::size_t e : graph.nodes[n].edges)
      {
        const auto& edge = graph.edges[e];
        if(!edge.is_border() && (edge.left_region == r || edge.right_region == r)) bounding.push_back(e);
      }
      if(bounding.size() != 2 || bounding[0] == bounding[1] || nodes.rounded.count(Node_region(n, r))) continue;
      if(ctx.is_tiny(bounding[0]) || ctx.is_tiny(bounding[1])) continue;
      if(ctx.between_fillets_ending_on_border(n, r)) continue;
      const double c = dot(ctx.tangent_at_node(bounding[0], n), ctx.tangent_at_node(bounding[1], n));
      if(std::acos((std::max)(-1., (std::min)(1., c))) > split_angle) split.insert(Node_region(n, r));
    }
  return split;
}

} // namespace internal
} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
