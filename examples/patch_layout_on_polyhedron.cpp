// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The functions are generic over FaceListGraph: the pipeline on a CGAL::Polyhedron_3,
// with the region map as a plain std::map.
//
//   patch_layout_on_polyhedron MESH.off

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <iostream>
#include <map>

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron; // ids: the index maps
typedef boost::graph_traits<Polyhedron>::face_descriptor face_descriptor;

int main(int argc, char** argv)
{
  Polyhedron mesh;
  if(argc != 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh))
  {
    std::cerr << "usage: patch_layout_on_polyhedron MESH.off\n";
    return 1;
  }
  CGAL::set_halfedgeds_items_id(mesh);

  std::map<face_descriptor, std::size_t> region;
  const PL::Feature_graph<Polyhedron> graph = PL::compute_feature_graph(mesh, boost::make_assoc_property_map(region));
  const auto layout = PL::compute_patch_layout(mesh, graph);

  std::cout << "feature graph: " << graph.regions.size() << " regions, " << graph.number_of_feature_edges()
            << " edges, " << graph.nodes.size() << " nodes\n"
            << "patch layout: " << layout.number_of_cells(PL::Cell_type::FACE_PATCH) << " face patches, "
            << layout.number_of_cells(PL::Cell_type::FILLET) << " fillets, "
            << layout.number_of_cells(PL::Cell_type::NODE_PATCH) << " node patches\n";
  return 0;
}
