// The cells of a part as a reverse-engineering step reads them: the layout cut into the
// mesh, a surface fitted to every cell, then for every fillet its radius, its length and
// the two face patches it joins, and for every crease its two face patches, length and
// angle, as a B-rep would list its blends and edges.
//   fillet_radii [MESH]
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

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
  try
  {
    auto region = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:region").first;
    const PL::Feature_graph<Mesh> graph = PL::compute_feature_graph(mesh, region);
    const PL::Patch_layout<Mesh> layout = PL::compute_patch_layout(mesh, graph);
    auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
    auto type = mesh.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
    auto source = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
    PL::split_along_patch_layout(mesh, graph, layout, patch, type, source);

    // one Cell_geometry per cell of the layout, by cell index
    const std::vector<PL::Cell_geometry<K>> cells = PL::fit_cell_geometry(mesh, patch, type, layout.cells.size());
    for(std::size_t c = 0; c < cells.size(); ++c)
    {
      if(layout.cells[c].type != PL::Cell_type::FILLET) continue;
      const PL::Cell_geometry<K>& fillet = cells[c];
      std::cout << "fillet " << c << ": radius " << std::abs(fillet.blend_radius)
                << (fillet.blend_radius > 0 ? " (convex)" : " (concave)") << ", length " << fillet.spine_length << ", joins";
      for(std::size_t f : fillet.joined_faces)
        if(f != PL::Cell_geometry<K>::no_cell) std::cout << " face patch " << f << " (" << PL::surface_type_name(cells[f].surface) << ")";
      std::cout << "\n";
    }
    // the creases: face patches beside each other (each pair once)
    for(std::size_t c = 0; c < cells.size(); ++c)
      for(const auto& n : cells[c].neighbors)
        if(cells[c].type == PL::Cell_type::FACE_PATCH && cells[n.cell].type == PL::Cell_type::FACE_PATCH && c < n.cell)
          std::cout << "crease between face patches " << c << " and " << n.cell << ": length " << n.length << ", angle "
                    << n.angle * 180 / CGAL_PI << " degrees\n";
  }
  catch(const PL::Invalid_input& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
