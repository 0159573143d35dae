// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CGAL tools a user would try instead of this package, run the way the benchmarks
// compare them: jet-fitting curvatures (Monge_via_jet_fitting, degree 2 over the 2-ring)
// instead of step 1; Variational Shape Approximation with as many proxies as the part has
// B-rep faces and region growing of planes (Shape_detection) instead of the layout (both
// give a partition of the faces into patches, without types).

#ifndef SMPL_BENCHMARK_PEERS_H
#define SMPL_BENCHMARK_PEERS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>

#include <cmath>
#include <set>
#include <vector>

namespace peers {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

struct Jet_curvatures
{
  double k_max = 0, k_min = 0; // |k_max| >= |k_min|, convex positive
  K::Vector_3 d_min = CGAL::NULL_VECTOR;
};

// Per vertex (by index): the jet of degree 2 fitted to its 2-ring.
inline void jet_fitting_curvatures(const Mesh& m, std::vector<Jet_curvatures>& out)
{
  typedef CGAL::Monge_via_jet_fitting<K> Monge_via_jet_fitting;
  typedef Mesh::Vertex_index vertex_descriptor;
  out.assign(m.number_of_vertices(), Jet_curvatures());
  std::vector<K::Point_3> pts;
  std::vector<vertex_descriptor> ring, next_ring;
  std::set<vertex_descriptor> seen;
  for(vertex_descriptor v : m.vertices())
  {
    seen.clear(); ring.assign(1, v); seen.insert(v);
    pts.assign(1, m.point(v));
    for(int k = 0; k < 2; ++k)
    {
      next_ring.clear();
      for(vertex_descriptor u : ring)
        for(vertex_descriptor w : vertices_around_target(m.halfedge(u), m))
          if(seen.insert(w).second) { next_ring.push_back(w); pts.push_back(m.point(w)); }
      ring.swap(next_ring);
    }
    if(pts.size() < 6) continue; // too few points for a degree 2 jet
    Monge_via_jet_fitting fitter;
    const Monge_via_jet_fitting::Monge_form f = fitter(pts.begin(), pts.end(), 2, 2);
    // The Monge form is z = (k1 x^2 + k2 y^2) / 2 along its normal, so a convex surface
    // has negative k1, k2 when that normal points outward: flip to our convention
    // (convex is positive), using the mesh normal at v as "outward".
    K::Vector_3 n = CGAL::NULL_VECTOR;
    for(auto fa : faces_around_target(m.halfedge(v), m))
      if(fa != Mesh::null_face()) n = n + CGAL::Polygon_mesh_processing::compute_face_normal(fa, m);
    const double s = (f.normal_direction() * n) > 0 ? -1 : 1;
    const double k1 = s * f.principal_curvatures(0), k2 = s * f.principal_curvatures(1);
    const K::Vector_3 d1 = f.maximal_principal_direction(), d2 = f.minimal_principal_direction();
    if(std::abs(k1) >= std::abs(k2)) out[v.idx()] = {k1, k2, d2};
    else out[v.idx()] = {k2, k1, d1};
  }
}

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
