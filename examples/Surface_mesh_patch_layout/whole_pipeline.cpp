// The whole pipeline on a Surface_mesh: curvatures once, the feature graph, the patch
// layout, the mesh cut into its cells; then the area of each kind of cell.
//   whole_pipeline [MESH]
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>
#include <vector>

// without an argument: the demo part of the package (its path set by the build)
#ifndef SMPL_EXAMPLE_MESH
#define SMPL_EXAMPLE_MESH "data/demo_box.off"
#endif

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef PL::Single_precision_curvature_map<K, boost::property_map<Mesh, boost::face_index_t>::const_type> Curvature_map;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : SMPL_EXAMPLE_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "error: cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  try
  {
    // step 1, once: every later step reads the face curvatures from this map instead of
    // computing them again (single precision: half the memory, the same results)
    Curvature_map curvature(mesh.number_of_faces(), get(boost::face_index, mesh));
    PL::estimate_face_principal_curvatures(mesh, curvature);

    // steps 2 to 4: creases, initial regions, region growing, the feature graph
    auto region = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:region").first;
    const PL::Feature_graph<Mesh> graph =
      PL::compute_feature_graph(mesh, region, CGAL::parameters::face_curvature_map(curvature));
    std::cout << "feature graph: " << graph.regions.size() << " regions, " << graph.number_of_feature_edges()
              << " edges (" << graph.number_of_creases() << " creases), " << graph.nodes.size() << " nodes\n";

    // steps 5 and 6: smoothed feature curves, offset curves, node curves, cells
    const PL::Patch_layout<Mesh> layout = PL::compute_patch_layout(mesh, graph, CGAL::parameters::face_curvature_map(curvature));
    std::cout << "patch layout: " << layout.number_of_cells(PL::Cell_type::FACE_PATCH) << " face patches, "
              << layout.number_of_cells(PL::Cell_type::FILLET) << " fillets, "
              << layout.number_of_cells(PL::Cell_type::NODE_PATCH) << " node patches\n";

    // step 7: the cut needs no curvatures
    curvature = Curvature_map();
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
    auto type = mesh.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
    auto source = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
    const std::size_t not_inserted = PL::split_along_patch_layout(mesh, graph, layout, patch, type, source);
    if(not_inserted > 0) std::cerr << "warning: " << not_inserted << " curve pieces not inserted\n";

    // every face of the cut mesh is in one cell: the area of each kind
    double area[3] = {0, 0, 0};
    for(auto f : mesh.faces()) area[int(type[f])] += PMP::face_area(f, mesh);
    std::cout << "area: face patches " << area[0] << ", fillets " << area[1] << ", node patches " << area[2] << "\n";
  }
  catch(const PL::Invalid_input& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
