// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline on a CGAL::Polyhedron_3 over another kernel (Simple_cartesian), with
// region maps that are plain std::maps: the functions are generic over FaceListGraph and
// the kernel, and give the B-rep's cells there too.

#include "cad_parts.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <string>

namespace {

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef boost::graph_traits<Polyhedron>::face_descriptor face_descriptor;

TEST(Polyhedron, WholePipelineGivesTheCellsOfTheBrep)
{
  // the B-rep of small_box: 6 planes, 12 fillets, 8 corner blends
  const cad::Part part = cad::load("small_box"); // the ground truth, by face in file order
  Polyhedron mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(SMPL_TEST_DATA_DIR) + "/small_box.off", mesh));
  CGAL::set_halfedgeds_items_id(mesh);
  ASSERT_EQ(num_faces(mesh), part.mesh.number_of_faces());

  std::map<face_descriptor, std::size_t> region;
  const PL::Feature_graph<Polyhedron> graph = PL::compute_feature_graph(mesh, boost::make_assoc_property_map(region));
  EXPECT_EQ(graph.regions.size(), 6u);
  EXPECT_EQ(graph.number_of_feature_edges(), 12u);
  EXPECT_EQ(graph.nodes.size(), 8u);
  const auto layout = PL::compute_patch_layout(mesh, graph);
  EXPECT_EQ(layout.number_of_cells(PL::Cell_type::FACE_PATCH), 6u);
  EXPECT_EQ(layout.number_of_cells(PL::Cell_type::FILLET), 12u);
  EXPECT_EQ(layout.number_of_cells(PL::Cell_type::NODE_PATCH), 8u);

  std::map<face_descriptor, std::size_t> cell;
  std::map<face_descriptor, PL::Cell_type> type;
  PL::label_faces_with_patch_layout(mesh, graph, layout, boost::make_assoc_property_map(cell), boost::make_assoc_property_map(type));
  // each face's cell type against its B-rep surface's class, by area as the cells are scored
  double right = 0, all = 0;
  std::size_t i = 0;
  for(face_descriptor f : faces(mesh))
  {
    const int c = part.brep_class[i++];
    if(c == cad::CUT_OPEN) continue;
    const auto h = halfedge(f, mesh);
    const double a = std::sqrt(CGAL::squared_area(source(h, mesh)->point(), target(h, mesh)->point(), target(next(h, mesh), mesh)->point()));
    all += a;
    if(int(type.at(f)) == c) right += a;
  }
  EXPECT_GE(right / all, 0.97) << "share of the area whose cell type is its B-rep class";
}

} // namespace
