// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A memory order of the mesh that follows its geometry: the pipeline walks the surface
// from face to neighbouring face, and on meshes much larger than the cache it runs at the
// speed of the memory unless neighbours are stored near each other.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_SPATIAL_ORDER_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_SPATIAL_ORDER_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Reorders a polygon soup in place so that what is near on the surface is near in memory:
the points in Hilbert order (`CGAL::hilbert_sort()`, middle policy), the polygons by the
smallest new index of their corners (ties keep their order). A mesh built from the soup
afterwards (`CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`) stores its
vertices and faces in that order.

Why: every step of the pipeline walks from a face to its neighbours. Meshers store
vertices and faces in the order they created them, which on a large part is far from
spatial; once the mesh no longer fits in the cache, almost every step to a neighbour
then waits for the memory. On the 2M-triangle part of the benchmark the whole pipeline
takes 1.7 times as long on gmsh's order as on this one (see `benchmark/`). The
`patch_layout` tool orders its input this way.

The geometry and the connectivity of the soup are unchanged; only indices move.

\tparam PointRange a random access range of `Point_3`, e.g. `std::vector<Point_3>`
\tparam PolygonRange a `std::vector` of ranges of indices into `points`, e.g.
        `std::vector<std::vector<std::size_t>>` or `std::vector<std::array<std::size_t, 3>>`

\param points the points of the soup, reordered
\param polygons its polygons, reordered, with their corners renumbered

\returns for each polygon in the new order, its index before
*/
template <class PointRange, class PolygonRange>
std::vector<std::size_t> sort_polygon_soup_spatially(PointRange& points, PolygonRange& polygons)
{
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Point;
  typedef typename Kernel_traits<Point>::Kernel K;
  typedef std::vector<Point> Points;
  Points old_points(points.begin(), points.end());
  const auto point_of = CGAL::make_property_map(old_points);
  typedef CGAL::Spatial_sort_traits_adapter_3<K, std::decay_t<decltype(point_of)>> Traits;

  std::vector<std::size_t> order(old_points.size()); // new position -> old point
  std::iota(order.begin(), order.end(), std::size_t(0));
  CGAL::hilbert_sort(order.begin(), order.end(), Traits(point_of), CGAL::Hilbert_sort_middle_policy());
  std::vector<std::size_t> new_index(old_points.size());
  for(std::size_t k = 0; k < order.size(); ++k)
  {
    new_index[order[k]] = k;
    points[k] = old_points[order[k]];
  }
  Points().swap(old_points);

  // the polygons by their smallest corner, ties in their order: a counting sort (linear)
  std::vector<std::size_t> smallest(polygons.size());
  std::vector<std::size_t> start(order.size() + 2, 0); // the last bucket: polygons without corners
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    std::size_t s = order.size();
    for(auto& v : polygons[i])
    {
      v = static_cast<std::decay_t<decltype(v)>>(new_index[v]);
      s = (std::min)(s, std::size_t(v));
    }
    smallest[i] = s;
    ++start[s + 1];
  }
  for(std::size_t k = 0; k + 1 < start.size(); ++k) start[k + 1] += start[k];
  std::vector<std::size_t> old_polygon(polygons.size());
  for(std::size_t i = 0; i < polygons.size(); ++i) old_polygon[start[smallest[i]]++] = i;
  PolygonRange sorted(polygons.size());
  for(std::size_t k = 0; k < old_polygon.size(); ++k) sorted[k] = std::move(polygons[old_polygon[k]]);
  polygons.swap(sorted);
  return old_polygon;
}

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PATCH_LAYOUT_SPATIAL_ORDER_H
