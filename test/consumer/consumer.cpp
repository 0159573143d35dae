// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature graph of a mesh file, from a project that found the package with CMake.
// Prints "R regions, E feature edges, N nodes".

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PL = CGAL::Surface_mesh_patch_layout;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc < 2 || !CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(argv[1], mesh))
  {
    std::cerr << "usage: consumer MESH.off\n";
    return 1;
  }
  std::vector<std::size_t> region(mesh.number_of_faces());
  const auto graph = PL::compute_feature_graph(mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, mesh)),
                                               CGAL::parameters::flatness_threshold(PL::default_flatness_threshold(mesh)));
  std::cout << graph.regions.size() << " regions, " << graph.number_of_feature_edges() << " feature edges, "
            << graph.nodes.size() << " nodes\n";
  return 0;
}
