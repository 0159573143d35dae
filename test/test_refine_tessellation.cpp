// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// refine_tessellation() and is_coarse_tessellation() on tessellations as a CAD system
// exports them, against the analytic surfaces they were made from.

#include "cad_parts.h"

#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/refine_tessellation.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
using cad::K;
using cad::Mesh;

namespace {

const double radius = 1, height = 2;
const int sectors = 16; // facets that turn by 22.5 degrees

// A closed cylinder as an STL export has it: the side as one strip of two triangles per
// sector between the rims, each cap as a fan of long triangles from one rim vertex.
Mesh exported_cylinder(int sectors = ::sectors)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> bottom, top;
  for(int k = 0; k < sectors; ++k)
  {
    const double a = 2 * M_PI * k / sectors;
    bottom.push_back(m.add_vertex(K::Point_3(radius * std::cos(a), radius * std::sin(a), 0)));
    top.push_back(m.add_vertex(K::Point_3(radius * std::cos(a), radius * std::sin(a), height)));
  }
  for(int k = 0; k < sectors; ++k)
  {
    const int l = (k + 1) % sectors;
    m.add_face(bottom[k], bottom[l], top[l]);
    m.add_face(bottom[k], top[l], top[k]);
  }
  for(int k = 1; k + 1 < sectors; ++k)
  {
    m.add_face(bottom[0], bottom[k + 1], bottom[k]);
    m.add_face(top[0], top[k], top[k + 1]);
  }
  return m;
}

double distance_to_axis(const K::Point_3& p) { return std::hypot(p.x(), p.y()); }

} // namespace

TEST(RefineTessellation, ExportedCylinderIsACoarseTessellation)
{
  EXPECT_TRUE(PL::is_coarse_tessellation(exported_cylinder()));
}

TEST(RefineTessellation, MeshesForSimulationAreNot)
{
  EXPECT_FALSE(PL::is_coarse_tessellation(cad::load("demo_box").mesh));
  EXPECT_FALSE(PL::is_coarse_tessellation(cad::load("chamfered_plate_noisy").mesh));
}

// The refined mesh lies on the cylinder the facets stand for (not on the facets, which
// fall short of it by up to 1 - cos(11.25 degrees) = 1.9 % of the radius), its caps stay
// planes, its rims circles, and each face names the input face it lies on.
TEST(RefineTessellation, ExportedCylinderComesBackRound)
{
  const Mesh input = exported_cylinder();
  Mesh refined;
  // the default edge length: the chords of the rims, 2 sin(11.25 degrees) = 0.39 (the
  // 5th percentile of the edge lengths), so about area / (sqrt(3) / 4 0.39^2) faces
  const double area = 2 * M_PI * radius * height + 2 * M_PI * radius * radius;
  const double chord = 2 * radius * std::sin(M_PI / sectors);
  PL::refine_tessellation(input, refined);
  EXPECT_GT(double(refined.number_of_faces()), 0.5 * area / (std::sqrt(3.) / 4 * chord * chord));
  EXPECT_LT(double(refined.number_of_faces()), 2 * area / (std::sqrt(3.) / 4 * chord * chord));

  // finer, to see the surface
  const auto source = PL::refine_tessellation(input, refined, CGAL::parameters::target_edge_length(0.1 * radius));
  ASSERT_EQ(source.size(), refined.number_of_faces());
  EXPECT_FALSE(PL::is_coarse_tessellation(refined));
  // the facets' area falls 0.6 % short of the cylinder's; the refined mesh's by the chords of its edges
  EXPECT_NEAR(CGAL::to_double(CGAL::Polygon_mesh_processing::area(refined)), area, 0.002 * area);

  double worst_side = 0, worst_cap = 0, worst_rim = 0;
  for(Mesh::Vertex_index v : refined.vertices())
  {
    const K::Point_3& p = refined.point(v);
    const bool on_cap = std::abs(p.z()) < 1e-9 || std::abs(p.z() - height) < 1e-9;
    const bool on_rim = on_cap && distance_to_axis(p) > radius * std::cos(M_PI / sectors) - 1e-9;
    if(on_rim) worst_rim = (std::max)(worst_rim, std::abs(distance_to_axis(p) - radius));
    else if(on_cap) worst_cap = (std::max)(worst_cap, distance_to_axis(p) > radius ? 1. : 0.);
    else worst_side = (std::max)(worst_side, std::abs(distance_to_axis(p) - radius));
    // nothing off the caps' planes but the side
    if(!on_cap) EXPECT_TRUE(p.z() > 0 && p.z() < height) << p;
  }
  EXPECT_LT(worst_side, 0.002 * radius);
  EXPECT_LT(worst_rim, 0.002 * radius);
  EXPECT_EQ(worst_cap, 0.);

  // each refined face lies on its source face's side of the part: a cap or the side
  for(Mesh::Face_index f : refined.faces())
  {
    const auto h = refined.halfedge(f);
    const K::Point_3 c = CGAL::centroid(refined.point(refined.source(h)), refined.point(refined.target(h)),
                                        refined.point(refined.target(refined.next(h))));
    const Mesh::Face_index s = source[std::size_t(f)];
    const auto hs = input.halfedge(s);
    const double zs = (input.point(input.source(hs)).z() + input.point(input.target(hs)).z() +
                       input.point(input.target(input.next(hs))).z()) / 3;
    const bool source_is_cap = std::abs(zs) < 1e-9 || std::abs(zs - height) < 1e-9;
    const bool face_is_cap = std::abs(c.z()) < 1e-9 || std::abs(c.z() - height) < 1e-9;
    EXPECT_EQ(source_is_cap, face_is_cap) << c;
  }
}

TEST(RefineTessellation, EdgeLengthAndLimits)
{
  const Mesh input = exported_cylinder();
  Mesh refined;
  PL::refine_tessellation(input, refined, CGAL::parameters::target_edge_length(0.1));
  const std::size_t fine = refined.number_of_faces();
  PL::refine_tessellation(input, refined, CGAL::parameters::target_edge_length(0.2));
  // a quarter as many faces at twice the edge length, up to the rims' rounding
  EXPECT_NEAR(double(refined.number_of_faces()), 0.25 * double(fine), 0.1 * double(fine));
  PL::refine_tessellation(input, refined, CGAL::parameters::maximum_number_of_faces(2000));
  EXPECT_LT(refined.number_of_faces(), 2600u);

  EXPECT_THROW(PL::refine_tessellation(input, refined, CGAL::parameters::target_edge_length(-1)), PL::Invalid_input);
  EXPECT_THROW(PL::refine_tessellation(input, refined, CGAL::parameters::target_edge_length(0)), PL::Invalid_input);
  Mesh same = input;
  EXPECT_THROW(PL::refine_tessellation(same, same), PL::Invalid_input);
  EXPECT_THROW(PL::refine_tessellation(Mesh(), refined), PL::Invalid_input);
}

// A fine export (facets that turn by 2 degrees, chords of r / 29) needs no finer refinement
// than a coarse one: the default edge is a quarter of the radius the facets stand for, not
// the chord, and the refined mesh still lies on the cylinder.
TEST(RefineTessellation, FineExportIsRefinedAtAQuarterOfItsRadius)
{
  const Mesh input = exported_cylinder(180);
  ASSERT_TRUE(PL::is_coarse_tessellation(input));
  Mesh refined;
  PL::refine_tessellation(input, refined);
  double sum = 0, worst = 0;
  for(Mesh::Edge_index e : refined.edges())
    sum += std::sqrt(CGAL::squared_distance(refined.point(refined.source(refined.halfedge(e))),
                                            refined.point(refined.target(refined.halfedge(e)))));
  const double mean_edge = sum / double(refined.number_of_edges());
  for(Mesh::Vertex_index v : refined.vertices())
  {
    const K::Point_3& p = refined.point(v);
    if(p.z() > 1e-9 && p.z() < height - 1e-9) worst = std::max(worst, std::abs(distance_to_axis(p) - radius));
  }
  EXPECT_GT(mean_edge, 0.15 * radius);
  EXPECT_LT(mean_edge, 0.3 * radius);
  EXPECT_LT(worst, 0.01 * radius);
}
