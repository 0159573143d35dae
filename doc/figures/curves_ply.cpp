// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Renders for the manual: faces crossed by the smoothed feature curves (step 5) and by the
// layout curves (step 6) darkened over the regions / cell types.
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <fstream>
namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
int main(int, char** argv) {
  Mesh m; CGAL::IO::read_polygon_mesh(argv[1], m);
  std::vector<std::size_t> region(m.number_of_faces());
  auto g = PL::compute_feature_graph(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m)));
  auto curves = PL::smooth_feature_curves(m, g);
  auto layout = PL::compute_patch_layout(m, g, curves);
  auto col = m.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  auto region_colour = [&](std::size_t r) { unsigned h = unsigned(r + 1) * 2654435761u; return CGAL::IO::Color(110 + (h >> 8) % 140, 110 + (h >> 16) % 140, 110 + (h >> 24) % 140); };
  for(auto f : m.faces()) col[f] = region_colour(region[f]);
  for(const auto& c : curves) for(const auto& l : c.locations) col[l.first] = CGAL::IO::Color(20, 20, 20);
  { std::ofstream os(argv[2], std::ios::binary); CGAL::IO::set_binary_mode(os); CGAL::IO::write_PLY(os, m); }
  std::vector<std::size_t> patch(m.number_of_faces()); std::vector<PL::Cell_type> type(m.number_of_faces());
  PL::label_faces_with_patch_layout(m, g, layout, boost::make_iterator_property_map(patch.begin(), get(boost::face_index, m)), boost::make_iterator_property_map(type.begin(), get(boost::face_index, m)));
  for(auto f : m.faces()) col[f] = type[f] == PL::Cell_type::FACE_PATCH ? CGAL::IO::Color(225, 225, 215) : (type[f] == PL::Cell_type::FILLET ? CGAL::IO::Color(90, 140, 235) : CGAL::IO::Color(235, 110, 90));
  for(const auto& c : layout.curves) {
    if(c.locations.size() < 2) continue;
    for(std::size_t k = 0; k + 1 < c.locations.size(); ++k) {
      const auto a = CGAL::Polygon_mesh_processing::construct_point(c.locations[k], m), b = CGAL::Polygon_mesh_processing::construct_point(c.locations[k + 1], m);
      col[c.locations[k].first] = c.type == PL::Layout_curve_type::NODE ? CGAL::IO::Color(120, 0, 0) : CGAL::IO::Color(0, 40, 120);
      (void)a; (void)b;
    }
  }
  { std::ofstream os(argv[3], std::ios::binary); CGAL::IO::set_binary_mode(os); CGAL::IO::write_PLY(os, m); }
}
