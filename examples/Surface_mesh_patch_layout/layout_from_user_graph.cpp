// A patch layout from a partition the user made by other means (paper, conclusion: any
// graph partitioning the surface can be the input). Here the regions are the faces of
// the part grouped by the axis their normal is closest to, with a sign: the six sides of
// a box-like part, fillets split between them.
//   layout_from_user_graph [MESH]
#include <CGAL/Surface_mesh_patch_layout/extract_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>
#include <string>

// without an argument: the demo part of the package (its path set by the build)
#ifndef SMPL_EXAMPLE_MESH
#define SMPL_EXAMPLE_MESH "data/demo_box.off"
#endif

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : SMPL_EXAMPLE_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh))
  {
    std::cerr << "error: cannot read " << path << "\n";
    return 1;
  }
  // the user's partition: 0..5 = +x, -x, +y, -y, +z, -z
  auto region = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:region").first;
  for(auto f : mesh.faces())
  {
    const K::Vector_3 n = CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh);
    const double c[3] = {n.x(), n.y(), n.z()};
    int axis = 0;
    for(int k = 1; k < 3; ++k) if(std::abs(c[k]) > std::abs(c[axis])) axis = k;
    region[f] = std::size_t(2 * axis + (c[axis] < 0 ? 1 : 0));
  }
  const PL::Feature_graph<Mesh> graph = PL::extract_feature_graph_from_partition(mesh, region);
  // the layout needs no initial regions: the flat parts are found from the curvatures
  const PL::Patch_layout<Mesh> layout = PL::compute_patch_layout(mesh, graph);
  std::cout << "user graph: " << graph.regions.size() << " regions, " << graph.number_of_feature_edges() << " edges, "
            << graph.nodes.size() << " nodes\npatch layout: " << layout.number_of_cells(PL::Cell_type::FACE_PATCH)
            << " face patches, " << layout.number_of_cells(PL::Cell_type::FILLET) << " fillets, "
            << layout.number_of_cells(PL::Cell_type::NODE_PATCH) << " node patches\n";
  // the cells as faces of the mesh
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto type = mesh.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
  auto source = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
  const std::size_t not_inserted = PL::split_along_patch_layout(mesh, graph, layout, patch, type, source);
  std::cout << "cut mesh: " << mesh.number_of_faces() << " faces, " << not_inserted << " curve pieces not inserted\n";
  return 0;
}
