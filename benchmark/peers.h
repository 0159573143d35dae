// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CGAL tools a user would try instead of this package, run the way the benchmarks
// compare them: Variational Shape Approximation with as many proxies as the part has
// B-rep faces, and region growing of planes (Shape_detection). Both give a partition of
// the faces into patches (without types).

#ifndef SMPL_BENCHMARK_PEERS_H
#define SMPL_BENCHMARK_PEERS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>

#include <cmath>
#include <vector>

namespace peers {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// VSA (L2,1 metric, hierarchical seeding, CGAL's default iterations): the proxy of each face.
inline std::vector<std::size_t> vsa_partition(const Mesh& m, std::size_t proxies)
{
  std::vector<std::size_t> proxy(m.number_of_faces(), 0);
  auto pmap = boost::make_iterator_property_map(proxy.begin(), get(boost::face_index, m));
  CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
    m, CGAL::parameters::max_number_of_proxies(proxies).face_proxy_map(pmap));
  return proxy;
}

// Region growing of planes on the faces (least squares plane fit, CGAL's default 25
// degree angle; distance threshold one mean edge length; seeds sorted by planarity).
// Faces in no plane each get a label of their own connected leftover piece.
inline std::vector<std::size_t> plane_region_growing_partition(const Mesh& m, double mean_edge)
{
  namespace SD = CGAL::Shape_detection::Polygon_mesh;
  typedef SD::One_ring_neighbor_query<Mesh> Neighbor_query;
  typedef SD::Least_squares_plane_fit_region<K, Mesh> Region_type;
  typedef SD::Least_squares_plane_fit_sorting<K, Mesh, Neighbor_query> Sorting;
  typedef CGAL::Shape_detection::Region_growing<typename Mesh::Face_range, Neighbor_query, Region_type,
                                                typename Sorting::Seed_map> Region_growing;
  Neighbor_query neighbors(m);
  Region_type region_type(m, mean_edge, 25., 1, m.points());
  Sorting sorting(m, neighbors, m.points());
  sorting.sort();
  const typename Mesh::Face_range face_range = faces(m); // Region_growing keeps a reference to it
  Region_growing growing(face_range, neighbors, region_type, sorting.seed_map());
  std::vector<std::vector<std::size_t>> regions;
  growing.detect(std::back_inserter(regions));
  const std::size_t unset = std::size_t(-1);
  std::vector<std::size_t> label(m.number_of_faces(), unset);
  for(std::size_t r = 0; r < regions.size(); ++r)
    for(std::size_t f : regions[r]) label[f] = r;
  std::size_t next = regions.size();
  for(auto f0 : m.faces()) // leftover faces: connected pieces
  {
    if(label[f0] != unset) continue;
    std::vector<Mesh::Face_index> stack(1, f0);
    label[f0] = next;
    while(!stack.empty())
    {
      const auto f = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
      {
        const auto g = m.face(m.opposite(h));
        if(g != Mesh::null_face() && label[g] == unset) { label[g] = next; stack.push_back(g); }
      }
    }
    ++next;
  }
  return label;
}

} // namespace peers

#endif
