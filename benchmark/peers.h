// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CGAL tools a user would try instead of this package, run the way the benchmarks
// compare them: jet-fitting curvatures (Monge_via_jet_fitting, degree 2 over the 2-ring)
// instead of step 1; instead of the layout, four partitions of the faces into patches
// (without types): Variational Shape Approximation with as many proxies as the part has
// B-rep faces, region growing of planes (Shape_detection), the segmentation by sharp
// edges (PMP::sharp_edges_segmentation) and Efficient RANSAC on the faces (planes,
// cylinders, spheres, cones, tori).

#ifndef SMPL_BENCHMARK_PEERS_H
#define SMPL_BENCHMARK_PEERS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>

#include <CGAL/bounding_box.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <set>
#include <tuple>
#include <utility>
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

// Faces no patch took (`unset` in `label`): one more patch per connected piece of them,
// numbered from `next`.
constexpr std::size_t unset = std::size_t(-1);
inline void label_leftover_pieces(const Mesh& m, std::size_t next, std::vector<std::size_t>& label)
{
  for(auto f0 : m.faces())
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
  std::vector<std::size_t> label(m.number_of_faces(), unset);
  for(std::size_t r = 0; r < regions.size(); ++r)
    for(std::size_t f : regions[r]) label[f] = r;
  label_leftover_pieces(m, regions.size(), label);
  return label;
}

// The segmentation by sharp edges: the faces between mesh edges whose dihedral angle
// exceeds `angle` degrees (PMP::sharp_edges_segmentation). Its default, 1 degree, was the
// best of a sweep on real CAD parts (at 30 degrees it finds half as many surfaces).
inline std::vector<std::size_t> sharp_edges_partition(const Mesh& m, double angle = 1)
{
  Mesh copy = m; // the segmentation adds property maps to the mesh
  auto is_feature = copy.add_property_map<Mesh::Edge_index, bool>("e:peer_is_feature", false).first;
  auto patch = copy.add_property_map<Mesh::Face_index, std::size_t>("f:peer_patch", 0).first;
  CGAL::Polygon_mesh_processing::sharp_edges_segmentation(copy, angle, is_feature, patch);
  std::vector<std::size_t> label(m.number_of_faces());
  for(auto f : copy.faces()) label[f] = patch[f];
  return label;
}

// Efficient RANSAC (Schnabel et al., CGAL's Shape_detection) on one point per face, its
// centroid with the face's normal: planes, cylinders, spheres, cones and tori. The
// defaults were the best of a sweep on real CAD parts: epsilon 0.005 mean edge lengths,
// cluster epsilon 2 mean edge lengths, normal threshold 0.9, at least max(20, faces /
// 1000) points a shape; shapes whose radius (or whose cone's apex distance) exceeds 100
// bounding-box diagonals are planes in disguise and dropped. The random generator is
// seeded, so that a run repeats. Faces no shape takes form one patch per connected piece.
struct Ransac_settings
{
  double epsilon = 0.005, cluster_epsilon = 2; // mean edge lengths
  double normal_threshold = 0.9;
  std::size_t min_points = 20, faces_per_point = 1000; // at least max(min_points, faces / faces_per_point)
  double max_radius = 100; // bounding-box diagonals
  unsigned int seed = 1;
};
inline std::vector<std::size_t> efficient_ransac_partition(const Mesh& m, double mean_edge,
                                                           const Ransac_settings& settings = Ransac_settings())
{
  // the face of each point goes with it: set_input() reorders the points (the octree sorts them)
  typedef std::tuple<K::Point_3, K::Vector_3, std::size_t> Point_with_normal;
  typedef std::vector<Point_with_normal> Points;
  typedef CGAL::Shape_detection::Efficient_RANSAC_traits<K, Points, CGAL::Nth_of_tuple_property_map<0, Point_with_normal>,
                                                          CGAL::Nth_of_tuple_property_map<1, Point_with_normal>> Traits;
  typedef CGAL::Shape_detection::Efficient_RANSAC<Traits> Ransac;
  namespace SD = CGAL::Shape_detection;
  Points points;
  points.reserve(m.number_of_faces());
  for(auto f : m.faces())
  {
    const auto h = m.halfedge(f);
    points.emplace_back(CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))),
                        CGAL::Polygon_mesh_processing::compute_face_normal(f, m), std::size_t(f));
  }
  const auto box = CGAL::bounding_box(m.points().begin(), m.points().end());
  const double diagonal = std::sqrt(CGAL::squared_distance(box.min(), box.max()));
  Ransac ransac;
  ransac.set_input(points);
  ransac.add_shape_factory<SD::Plane<Traits>>();
  ransac.add_shape_factory<SD::Cylinder<Traits>>();
  ransac.add_shape_factory<SD::Sphere<Traits>>();
  ransac.add_shape_factory<SD::Cone<Traits>>();
  ransac.add_shape_factory<SD::Torus<Traits>>();
  typename Ransac::Parameters parameters;
  parameters.epsilon = settings.epsilon * mean_edge;
  parameters.cluster_epsilon = settings.cluster_epsilon * mean_edge;
  parameters.normal_threshold = settings.normal_threshold;
  parameters.min_points = (std::max)(settings.min_points, m.number_of_faces() / settings.faces_per_point);
  CGAL::get_default_random() = CGAL::Random(settings.seed);
  ransac.detect(parameters);
  std::vector<std::size_t> label(m.number_of_faces(), unset);
  std::size_t next = 0;
  const double too_large = settings.max_radius * diagonal;
  for(const auto& shape : ransac.shapes())
  {
    const std::vector<std::size_t>& faces = shape->indices_of_assigned_points(); // into the reordered points
    if(faces.empty()) continue;
    double size = 0;
    if(auto c = dynamic_cast<const SD::Cylinder<Traits>*>(shape.get())) size = c->radius();
    else if(auto s = dynamic_cast<const SD::Sphere<Traits>*>(shape.get())) size = s->radius();
    else if(auto t = dynamic_cast<const SD::Torus<Traits>*>(shape.get())) size = t->major_radius();
    else if(auto k = dynamic_cast<const SD::Cone<Traits>*>(shape.get()))
      size = std::sqrt(CGAL::squared_distance(k->apex(), std::get<0>(points[faces.front()])));
    if(!(size <= too_large)) continue; // NaN too
    for(std::size_t i : faces)
    {
      const std::size_t f = std::get<2>(points[i]);
      if(label[f] == unset) label[f] = next;
    }
    ++next;
  }
  label_leftover_pieces(m, next, label);
  return label;
}

} // namespace peers

#endif
