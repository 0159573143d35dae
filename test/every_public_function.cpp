// Every public function of the package, step by step, on one part: built with the warnings
// of the examples (-Wall -Wextra, and -Werror with SMPL_WERROR), so that no public header
// warns in a user's build, and run by ctest, which checks the counts it prints against the
// B-rep of demo_box (6 planes, 12 fillets, 8 corner blends).
//   every_public_function MESH
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/detect_creases.h>
#include <CGAL/Surface_mesh_patch_layout/extract_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/initial_regions.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/refine_tessellation.h>
#include <CGAL/Surface_mesh_patch_layout/region_growing.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>
#include <CGAL/Surface_mesh_patch_layout/spatial_order.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <iostream>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  if(argc < 2) { std::cerr << "usage: every_public_function MESH\n"; return 2; }
  std::vector<K::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  if(!CGAL::IO::read_polygon_soup(argv[1], points, triangles)) { std::cerr << "error: cannot read " << argv[1] << "\n"; return 1; }
  PL::sort_polygon_soup_spatially(points, triangles);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  try
  {
    // step 1
    auto vertex_curvature = mesh.add_property_map<Mesh::Vertex_index, PL::Principal_curvatures<K>>("v:k").first;
    PL::estimate_vertex_principal_curvatures(mesh, vertex_curvature,
                                             CGAL::parameters::ball_radius(PL::default_curvature_ball_radius(mesh)));
    auto averaged = mesh.add_property_map<Mesh::Face_index, PL::Principal_curvatures<K>>("f:averaged").first;
    PL::average_principal_curvatures_per_face(mesh, vertex_curvature, averaged);
    auto face_curvature = mesh.add_property_map<Mesh::Face_index, PL::Principal_curvatures<K>>("f:k").first;
    PL::estimate_face_principal_curvatures(mesh, face_curvature);
    const auto np = CGAL::parameters::face_curvature_map(face_curvature);

    // steps 2 and 3 one by one, then steps 1 to 4 at once, and the graph of a partition
    auto region = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:region").first;
    const double tau = PL::default_flatness_threshold(mesh, np);
    const std::size_t initial = PL::detect_initial_regions(mesh, region, np.flatness_threshold(tau));
    const std::size_t grown = PL::grow_regions(mesh, region, np);
    auto crease = mesh.add_property_map<Mesh::Edge_index, bool>("e:crease").first;
    const std::size_t creases = PL::detect_creases(mesh, crease);
    const PL::Feature_graph<Mesh> from_partition = PL::extract_feature_graph_from_partition(mesh, region);
    const PL::Feature_graph<Mesh> graph = PL::compute_feature_graph(mesh, region, np);
    std::cout << initial << " initial regions, " << grown << " regions grown, " << creases << " creases; graph of the partition: "
              << from_partition.regions.size() << " regions; feature graph: " << graph.regions.size() << " regions, "
              << graph.number_of_feature_edges() << " edges, " << graph.nodes.size() << " nodes\n";

    // steps 5 and 6, then 7 both ways
    const auto curves = PL::smooth_feature_curves(mesh, graph, np);
    const PL::Patch_layout<Mesh> layout = PL::compute_patch_layout(mesh, graph, curves, np);
    auto label = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:label").first;
    auto label_type = mesh.add_property_map<Mesh::Face_index, PL::Cell_type>("f:label_type").first;
    PL::label_faces_with_patch_layout(mesh, graph, layout, label, label_type);
    Mesh cut = mesh;
    auto patch = cut.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
    auto type = cut.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
    auto source = cut.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
    const std::size_t not_inserted = PL::split_along_patch_layout(cut, graph, layout, patch, type, source,
                                                                  CGAL::parameters::snapping_tolerance(0.1));
    std::cout << "patch layout: " << layout.number_of_cells(PL::Cell_type::FACE_PATCH) << " face patches, "
              << layout.number_of_cells(PL::Cell_type::FILLET) << " fillets, "
              << layout.number_of_cells(PL::Cell_type::NODE_PATCH) << " node patches; " << not_inserted
              << " curve pieces not inserted\n";
    // what each cell is
    const auto cells = PL::fit_cell_geometry(cut, patch, type, layout.cells.size(), CGAL::parameters::fitting_tolerance(0.01));
    std::size_t planes = 0;
    for(const PL::Cell_geometry<K>& c : cells) planes += c.surface == PL::Surface_type::PLANE ? 1 : 0;
    std::cout << "cell geometry: " << planes << " of " << cells.size() << " cells planes\n";

    // a coarse tessellation and its refinement
    const bool coarse = PL::is_coarse_tessellation(mesh);
    Mesh refined;
    const auto refined_source = PL::refine_tessellation(mesh, refined, CGAL::parameters::maximum_number_of_faces(20000));
    std::cout << "coarse tessellation: " << (coarse ? "yes" : "no") << "; refined: " << refined.number_of_faces() << " faces, "
              << refined_source.size() << " sources\n";
  }
  catch(const PL::Invalid_input& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
