// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The patch_layout tool's reading and repair (examples/patch_layout/read_input.h): the
// mesh it builds in one pass is the one CGAL's polygon_soup_to_polygon_mesh() builds
// from the same soup, its STL readers give the solid in the file, and its soup checks
// find what is not an oriented manifold.

#include "read_input.h"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

typedef tool::Mesh Mesh;

std::string data(const char* name) { return std::string(SMPL_TEST_DATA_DIR) + "/" + name; }

// The mesh CGAL builds from the file's soup in the tool's memory order.
Mesh built_by_cgal(const std::string& path)
{
  std::vector<tool::K::Point_3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  EXPECT_TRUE(CGAL::IO::read_polygon_soup(path, points, triangles));
  CGAL::Surface_mesh_patch_layout::sort_polygon_soup_spatially(points, triangles);
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}

void expect_same_mesh(const std::string& path)
{
  const tool::Input_mesh in = tool::read_input(path);
  const Mesh expected = built_by_cgal(path);
  const Mesh& m = in.mesh;
  ASSERT_TRUE(m.is_valid(false));
  ASSERT_EQ(m.number_of_vertices(), expected.number_of_vertices());
  ASSERT_EQ(m.number_of_halfedges(), expected.number_of_halfedges());
  ASSERT_EQ(m.number_of_faces(), expected.number_of_faces());
  for(auto v : m.vertices())
  {
    ASSERT_EQ(m.point(v), expected.point(v));
    // into v, and on the border where v is
    ASSERT_EQ(m.target(m.halfedge(v)), v);
    ASSERT_EQ(m.is_border(m.halfedge(v)), expected.is_border(expected.halfedge(v)));
  }
  for(auto h : m.halfedges())
  {
    ASSERT_EQ(m.target(h), expected.target(h));
    ASSERT_EQ(m.next(h), expected.next(h));
    ASSERT_EQ(m.face(h), expected.face(h));
  }
  for(auto f : m.faces()) ASSERT_EQ(m.halfedge(f), expected.halfedge(f));
  // every face named by the polygon of the file it is: the file's faces are all triangles
  std::vector<bool> named(m.number_of_faces(), false);
  for(std::size_t f : in.input_face) named.at(f) = true;
  EXPECT_EQ(std::count(named.begin(), named.end(), true), std::ptrdiff_t(m.number_of_faces()));
}

TEST(ToolInput, BuildsTheMeshOfCgalOnAClosedPart) { expect_same_mesh(data("demo_box.off")); }

TEST(ToolInput, BuildsTheMeshOfCgalOnAPartWithBorder) { expect_same_mesh(data("small_tray.off")); }

// a regular tetrahedron with outward faces
const double tet[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
const int tet_faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};

void expect_tetrahedron(const tool::Input_mesh& in)
{
  EXPECT_EQ(in.mesh.number_of_vertices(), 4u);
  EXPECT_EQ(in.mesh.number_of_faces(), 4u);
  EXPECT_TRUE(in.mesh.is_valid(false));
  EXPECT_TRUE(CGAL::is_closed(in.mesh));
  // outward: the volume is positive
  double volume = 0;
  for(auto f : in.mesh.faces())
  {
    const auto h = in.mesh.halfedge(f);
    const auto &a = in.mesh.point(in.mesh.source(h)), &b = in.mesh.point(in.mesh.target(h)),
               &c = in.mesh.point(in.mesh.target(in.mesh.next(h)));
    volume += CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN)) / 6;
  }
  EXPECT_NEAR(volume, 8. / 3., 1e-12);
}

TEST(ToolInput, ReadsBinaryStl)
{
  const std::string path = (std::filesystem::temp_directory_path() / "smpl_tetrahedron_binary.stl").string();
  {
    std::ofstream os(path, std::ios::binary);
    const char header[80] = "solid but binary: the size tells";
    os.write(header, 80);
    const std::uint32_t n = 4;
    os.write(reinterpret_cast<const char*>(&n), 4);
    for(const auto& f : tet_faces)
    {
      float record[12] = {0, 0, 0};
      for(int k = 0; k < 3; ++k)
        for(int d = 0; d < 3; ++d) record[3 + 3 * k + d] = float(tet[f[k]][d]);
      os.write(reinterpret_cast<const char*>(record), sizeof record);
      const std::uint16_t attribute = 0;
      os.write(reinterpret_cast<const char*>(&attribute), 2);
    }
  }
  const tool::Input_mesh in = tool::read_input(path);
  expect_tetrahedron(in);
  // STL repeats the corners of every triangle: joined, but not a repair of the file
  EXPECT_EQ(in.repairs.merged_duplicate_points, 0u);
  std::filesystem::remove(path);
}

TEST(ToolInput, ReadsAsciiStl)
{
  const std::string path = (std::filesystem::temp_directory_path() / "smpl_tetrahedron_ascii.stl").string();
  {
    std::ofstream os(path);
    os << "solid tet\n";
    for(const auto& f : tet_faces)
    {
      os << "  facet normal 0 0 0\n    outer loop\n";
      for(int k = 0; k < 3; ++k) os << "      vertex " << tet[f[k]][0] << ' ' << tet[f[k]][1] << " +" << tet[f[k]][2] << "\n";
      os << "    endloop\n  endfacet\n";
    }
    os << "endsolid tet\n";
  }
  expect_tetrahedron(tool::read_input(path));
  std::ofstream(path) << "solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n";
  EXPECT_THROW(tool::read_input(path), tool::Input_error);
  std::filesystem::remove(path);
}

TEST(ToolInput, MergesPointsAtTheSamePositionOnly)
{
  typedef tool::K::Point_3 P;
  std::vector<P> points = {P(0, 0, 0), P(-0., 0, 0), P(1, 2, 3), P(std::nextafter(1., 2.), 2, 3), P(1, 2, 3)};
  std::vector<std::size_t> corners = {0, 1, 2, 3, 4};
  EXPECT_EQ(tool::merge_duplicate_points(points, corners), 2u);
  EXPECT_EQ(points.size(), 3u);
  EXPECT_EQ(corners, (std::vector<std::size_t>{0, 0, 1, 2, 1}));
}

tool::Triangle_soup soup_of(std::size_t points, std::vector<std::array<std::size_t, 3>> triangles)
{
  tool::Triangle_soup s;
  for(std::size_t i = 0; i < points; ++i) s.points.emplace_back(double(i), 0, 0);
  s.triangles = std::move(triangles);
  s.origin.resize(s.triangles.size());
  return s;
}

TEST(ToolInput, FindsWhatIsNotAnOrientedManifold)
{
  const std::vector<std::array<std::size_t, 3>> tetrahedron = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  auto check = [](const tool::Triangle_soup& s, bool manifold, std::size_t non_manifold_edges) {
    const tool::Corners_of_points c(s);
    EXPECT_EQ(tool::is_oriented_manifold(s, c), manifold);
    EXPECT_EQ(tool::count_non_manifold_edges(s, c), non_manifold_edges);
  };
  check(soup_of(4, tetrahedron), true, 0);
  check(soup_of(4, {{0, 1, 2}, {0, 3, 1}}), true, 0); // two triangles with a border
  auto flipped = tetrahedron;
  std::swap(flipped[3][1], flipped[3][2]);
  check(soup_of(4, flipped), false, 0);
  auto fin = tetrahedron;
  fin.push_back({0, 1, 4}); // a third face at the edge 0-1
  check(soup_of(5, fin), false, 1);
  auto bowtie = tetrahedron; // a second tetrahedron at vertex 0
  for(auto t : tetrahedron)
  {
    for(auto& v : t) v = v == 0 ? 0 : v + 3;
    bowtie.push_back(t);
  }
  check(soup_of(7, bowtie), false, 0);
}

} // namespace
