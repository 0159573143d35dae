// Principal curvatures per vertex and per face (step 1), and nothing else.
//   curvatures_only [MESH]
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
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
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "error: cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  // per vertex, in a property map of the mesh
  auto vertex_curvature = mesh.add_property_map<Mesh::Vertex_index, PL::Principal_curvatures<K>>("v:curvature").first;
  PL::estimate_vertex_principal_curvatures(mesh, vertex_curvature,
                                           CGAL::parameters::ball_radius(PL::default_curvature_ball_radius(mesh)));
  // per face: the average of its vertices
  auto face_curvature = mesh.add_property_map<Mesh::Face_index, PL::Principal_curvatures<K>>("f:curvature").first;
  PL::average_principal_curvatures_per_face(mesh, vertex_curvature, face_curvature);

  double largest = 0;
  for(auto f : mesh.faces()) largest = std::max(largest, std::abs(face_curvature[f].k_max));
  const auto v0 = *mesh.vertices().begin();
  std::cout << "vertex 0: k_max " << vertex_curvature[v0].k_max << ", k_min " << vertex_curvature[v0].k_min
            << ", direction of k_min " << vertex_curvature[v0].d_min << "\n"
            << "largest |k_max| of a face: " << largest << "\n";
  return 0;
}
