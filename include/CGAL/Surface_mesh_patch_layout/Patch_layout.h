// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The patch layout: offset nodes, layout curves and cells (paper §2).

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_PATCH_LAYOUT_CLASS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_PATCH_LAYOUT_CLASS_H

#include <CGAL/Surface_mesh_patch_layout/identifiers.h>

#include <CGAL/Polygon_mesh_processing/locate.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The kind of a cell of a patch layout (paper §2).
enum class Cell_type : unsigned char
{
  FACE_PATCH = 0, ///< the planar or weakly curved part of a region of the feature graph
  FILLET = 1,     ///< the connector of two face patches along a feature edge
  NODE_PATCH = 2  ///< the connector of the fillets around a node
};

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The kind of a curve of a patch layout.
enum class Layout_curve_type : unsigned char
{
  OFFSET = 0, ///< between a face patch and a fillet: a feature edge shifted into a region
  NODE = 1,   ///< between a fillet (or a face patch, at a split offset node) and a node patch
  BORDER = 2, ///< a piece of the mesh border
  CREASE = 3  ///< one side of a crease of the feature graph, on its mesh edges: it bounds the cells of that side
};

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The patch layout of a triangle mesh (paper §2, §4): offset nodes, the curves between them
(offset curves, node curves), and the cells the curves bound (face patches, fillets,
node patches). Curves are polylines of `Face_location`s, on the mesh.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam FT the number type of the barycentric coordinates
*/
template <class TriangleMesh, class FT = double>
struct Patch_layout
{
  /// A point of the mesh: a face and barycentric coordinates in it.
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;
  /// Stands for no element.
  static constexpr std::size_t none = no_region;

  /// Where offset curves and node curves meet (paper §4.1).
  struct Offset_node
  {
    std::size_t node = none;   ///< the feature-graph node it belongs to
    std::size_t region = none; ///< the region it lies in
    std::size_t edge = none;   ///< for one half of a split offset node, the edge whose offset curve ends here
    Face_location location;    ///< where it is
  };

  /// A curve of the layout.
  struct Curve
  {
    Layout_curve_type type = Layout_curve_type::OFFSET; ///< offset, node or border curve
    std::size_t edge = none;   ///< OFFSET, BORDER and CREASE: the feature-graph edge; NODE: the edge it crosses (none at a split)
    std::size_t side = 0;      ///< OFFSET: 0 into the left region of the edge, 1 into the right one; CREASE: the side of the edge it bounds
    /// OFFSET, BORDER and CREASE: the region it lies in (a BORDER or CREASE curve runs with it
    /// on its left); NODE: the face patch it closes off (at a
    /// split offset node, a rounded corner, or beside an edge not offset on that side:
    /// its other side is then the fillet of `edge`, or the node patch if `edge` is none),
    /// none for a node curve between a fillet and a node patch
    std::size_t region = none;
    /// BORDER and CREASE: the feature edge whose fillet it bounds, where the fillet ends on
    /// the border or on the crease (`region` is then none); none where it bounds a face patch.
    /// NODE: at a seam between two fillets that end on the border or a crease side by side
    /// (a crease running into the meeting of two fillets), the fillet on its right, `edge`
    /// being the one on its left; none for every other node curve
    std::size_t fillet = none;
    std::size_t node = none;   ///< NODE: the node it surrounds
    std::size_t start = none;  ///< offset node at its first vertex (none for a closed curve)
    std::size_t end = none;    ///< offset node at its last vertex (none for a closed curve)
    bool closed = false;       ///< a loop; its first vertex is not repeated
    std::vector<Face_location> locations; ///< its vertices, on the mesh
    /// OFFSET: the distance function along the feature curve before and after the
    /// convolution (paper §4.2); undefined values are NaN in `raw_distance`.
    std::vector<double> raw_distance;
    std::vector<double> distance; ///< the convolved distance function (see `raw_distance`)
  };

  /// A curve traversed forwards or backwards as part of a cell boundary.
  struct Curve_use
  {
    std::size_t curve; ///< index into `curves`
    bool reversed;     ///< traversed from its last vertex to its first
  };

  /// A cell of the layout: its type, what it stands for, and its boundary cycles.
  struct Cell
  {
    Cell_type type = Cell_type::FACE_PATCH;        ///< face patch, fillet or node patch
    std::size_t source = none;                      ///< the region, edge or node of the feature graph
    std::vector<std::vector<Curve_use>> boundary;   ///< closed cycles of curves
  };

  std::vector<Offset_node> offset_nodes; ///< the offset nodes
  std::vector<Curve> curves;             ///< offset, node and border curves
  std::vector<Cell> cells;               ///< face patches, fillets and node patches
  /// Feature edges that got no fillet, their offset nodes coinciding (very short edges).
  std::vector<std::size_t> edges_not_offset;

  /// The number of cells of type `t`.
  std::size_t number_of_cells(Cell_type t) const
  {
    return std::size_t(std::count_if(cells.begin(), cells.end(), [t](const Cell& c) { return c.type == t; }));
  }
};

namespace internal {

// The mesh vertex a location at a vertex stands for: the corner of its face with the
// largest barycentric coordinate.
template <class TriangleMesh, class FT>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor
vertex_of_location(const CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT>& l, const TriangleMesh& tm)
{
  const auto h = halfedge(l.first, tm);
  const typename boost::graph_traits<TriangleMesh>::vertex_descriptor corners[3] = {source(h, tm), target(h, tm), target(next(h, tm), tm)};
  int best = 0;
  for(int k = 1; k < 3; ++k)
    if(CGAL::to_double(l.second[k]) > CGAL::to_double(l.second[best])) best = k;
  return corners[best];
}

// Chains `uses` (curves with start and end offset nodes) into closed cycles, each
// curve once, reversing curves where needed. Returns false if they do not close.
template <class Layout>
bool chain_into_cycles(const Layout& layout, std::vector<std::size_t> curve_ids,
                       std::vector<std::vector<typename Layout::Curve_use>>& cycles)
{
  typedef typename Layout::Curve_use Use;
  std::vector<char> used(curve_ids.size(), 0);
  bool ok = true;
  for(std::size_t s = 0; s < curve_ids.size(); ++s)
  {
    if(used[s]) continue;
    used[s] = 1;
    const auto& first = layout.curves[curve_ids[s]];
    std::vector<Use> cycle(1, Use{curve_ids[s], false});
    if(first.closed) { cycles.push_back(cycle); continue; }
    const std::size_t start = first.start;
    std::size_t at = first.end;
    while(at != start)
    {
      bool found = false;
      for(std::size_t k = 0; k < curve_ids.size() && !found; ++k)
      {
        if(used[k]) continue;
        const auto& c = layout.curves[curve_ids[k]];
        if(c.closed) continue;
        if(c.start == at) { used[k] = 1; cycle.push_back(Use{curve_ids[k], false}); at = c.end; found = true; }
        else if(c.end == at) { used[k] = 1; cycle.push_back(Use{curve_ids[k], true}); at = c.start; found = true; }
      }
      if(!found) { ok = false; break; }
    }
    cycles.push_back(cycle);
  }
  return ok;
}

} // namespace internal

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
