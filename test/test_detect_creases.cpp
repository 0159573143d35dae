// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Creases against the B-rep: a crease is a mesh edge between two B-rep faces that meet at
// an angle (two surfaces the fillet operation did not make, class 0 in the ground truth).

#include "cad_parts.h"

#include <CGAL/Surface_mesh_patch_layout/detect_creases.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/generators.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace {

namespace PL = CGAL::Surface_mesh_patch_layout;
using cad::Mesh;
typedef cad::K K;

struct Crease_count
{
  std::size_t brep = 0, found = 0, missed = 0, inside_a_surface = 0, edges = 0;
};

// The creases found on the part against its B-rep: those on a B-rep edge between two
// faces of class 0, those missed there, and those inside one B-rep surface (wrong
// whatever the surface).
Crease_count count_creases(const cad::Part& p)
{
  Mesh m = p.mesh;
  auto is_crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  Crease_count c;
  c.found = PL::detect_creases(m, is_crease);
  for(auto e : m.edges())
  {
    const auto h = m.halfedge(e);
    const auto f = m.face(h), g = m.face(m.opposite(h));
    if(f == Mesh::null_face() || g == Mesh::null_face()) continue;
    ++c.edges;
    const bool on_brep_crease = p.surface[f] != p.surface[g] && p.brep_class[f] == cad::PLANE && p.brep_class[g] == cad::PLANE;
    if(on_brep_crease) { ++c.brep; if(!is_crease[e]) ++c.missed; }
    if(is_crease[e] && p.surface[f] == p.surface[g]) ++c.inside_a_surface;
  }
  return c;
}

TEST(Creases, TwelveTriangleBoxHasItsTwelveEdges)
{
  Mesh m;
  CGAL::make_hexahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0),
                        K::Point_3(0, 1, 1), K::Point_3(0, 0, 1), K::Point_3(1, 0, 1), K::Point_3(1, 1, 1), m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  ASSERT_EQ(m.number_of_faces(), 12u);
  auto is_crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  EXPECT_EQ(PL::detect_creases(m, is_crease), 12u);
  for(auto e : m.edges())
  {
    const auto h = m.halfedge(e);
    const K::Vector_3 d = m.point(m.target(h)) - m.point(m.source(h));
    const bool box_edge = (d.x() == 0) + (d.y() == 0) + (d.z() == 0) == 2; // along an axis; the diagonals are not
    EXPECT_EQ(is_crease[e], box_edge);
  }
}

TEST(Creases, SharpBoxHasItsEdgesOnly)
{
  const Crease_count c = count_creases(cad::load("small_sharp_box"));
  EXPECT_GT(c.brep, 300u);
  EXPECT_EQ(c.missed, 0u);
  EXPECT_EQ(c.inside_a_surface, 0u);
  EXPECT_EQ(c.found, c.brep);
}

TEST(Creases, NoisyChamferedBlockHasItsEdges)
{
  // planes and chamfers with sharp edges between them, fillets elsewhere; vertex noise of
  // 5 % of an edge
  const Crease_count c = count_creases(cad::load("chamfered_block_noisy"));
  EXPECT_GT(c.brep, 400u);
  EXPECT_EQ(c.missed, 0u);
  EXPECT_LE(c.inside_a_surface, c.edges / 1000) << "creases inside a B-rep surface, of " << c.edges << " edges";
}

class NoCreasesOnPart : public ::testing::TestWithParam<const char*> {};

// Parts whose every edge is filleted, meshed from 2.2 to 5 edges per fillet radius (some
// as strips of triangles along the fillets, each strip planar), clean or noisy: no B-rep
// edge is a crease. On the noisy ones a few mesh edges of a fillet may turn as much as
// a crease by noise: at most one edge in a thousand.
TEST_P(NoCreasesOnPart, WhereEveryEdgeIsFilleted)
{
  const cad::Part p = cad::load(GetParam());
  const Crease_count c = count_creases(p);
  EXPECT_EQ(c.brep, 0u);
  EXPECT_LE(c.found, c.edges / 1000) << "creases on a part without any, of " << c.edges << " edges";
}
INSTANTIATE_TEST_SUITE_P(Parts, NoCreasesOnPart,
                         ::testing::Values("small_box", "small_bracket", "small_slot", "small_tapered", "coarse_tapered",
                                           "mixed_radii_box", "small_pocket", "holed_plate", "small_box_noisy", "small_slot_noisy"),
                         test_names::By_parameter());

TEST(Creases, ScaledPartHasTheSameCreases)
{
  // scale-free: the part scaled by 100 has the same creases
  const cad::Part p = cad::load("chamfered_block_noisy");
  Mesh scaled = p.mesh;
  for(auto v : scaled.vertices()) scaled.point(v) = CGAL::ORIGIN + (scaled.point(v) - CGAL::ORIGIN) * 100;
  Mesh original = p.mesh;
  auto in_original = original.add_property_map<Mesh::Edge_index, bool>("e:c", false).first;
  auto in_scaled = scaled.add_property_map<Mesh::Edge_index, bool>("e:c", false).first;
  PL::detect_creases(original, in_original);
  PL::detect_creases(scaled, in_scaled);
  std::size_t differ = 0;
  for(auto e : original.edges()) differ += in_original[e] != in_scaled[e];
  EXPECT_EQ(differ, 0u);
}

TEST(Creases, AngleOutOfRangeIsRefused)
{
  Mesh m = cad::load("small_sharp_box").mesh;
  auto is_crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  for(double angle : {0., -5., 180., std::nan("")})
    EXPECT_THROW(PL::detect_creases(m, is_crease, CGAL::parameters::sharpness_angle(angle)), PL::Invalid_input) << angle;
  // a larger angle finds the box's edges still (they turn by 90 degrees), a smaller one too
  EXPECT_EQ(PL::detect_creases(m, is_crease, CGAL::parameters::sharpness_angle(80)), PL::detect_creases(m, is_crease));
}

} // namespace
