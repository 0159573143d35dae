// The feature graph of a CAD mesh (steps 1 to 4): regions, feature edges, nodes.
//   feature_graph_only [MESH]
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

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
  auto region = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:region").first;
  try
  {
    const PL::Feature_graph<Mesh> graph = PL::compute_feature_graph(mesh, region); // default parameters
    std::cout << graph.regions.size() << " regions, " << graph.number_of_feature_edges() << " feature edges, "
              << graph.nodes.size() << " nodes (tau " << graph.flatness_threshold << ")\n";
    for(std::size_t e = 0; e < graph.edges.size(); ++e)
      std::cout << "edge " << e << ": regions " << graph.edges[e].left_region << " | " << graph.edges[e].right_region
                << ", " << graph.edges[e].halfedges.size() << " mesh edges\n";
  }
  catch(const PL::Invalid_input& e) // not a triangle mesh, non-finite coordinates, ...
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
