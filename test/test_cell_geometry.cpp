// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fit_cell_geometry() against known geometry: analytic surfaces of known parameters,
// and the B-rep surfaces of the shipped parts (their fillet radii, hole radii and axis-
// aligned planes are those scripts/make_parts.py built them with).

#include "analytic_surfaces.h"
#include "cad_parts.h"
#include "pipeline_run.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace {

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef cad::K K;
typedef cad::Mesh Mesh;
typedef PL::Cell_geometry<K> Geometry;

// A jittered grid over (u, v) in [0, 1]^2, mapped by `at`; `closed_u` joins u = 1 to u = 0.
template <class At>
Mesh grid_mesh(int nu, int nv, bool closed_u, const At& at, unsigned seed)
{
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int columns = closed_u ? nu : nu + 1;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i < columns; ++i)
    {
      const bool inner_v = j > 0 && j < nv, inner_u = closed_u || (i > 0 && i < nu);
      const double u = (i + (inner_u ? jitter(rng) : 0.)) / nu, w = (j + (inner_v ? jitter(rng) : 0.)) / nv;
      v.push_back(m.add_vertex(at(u, w)));
    }
  auto id = [&](int i, int j) { return v[std::size_t(j * columns + (i % columns))]; };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

// The fit of the whole mesh as one cell of type `type`.
Geometry fit_whole(const Mesh& m, PL::Cell_type type = PL::Cell_type::FACE_PATCH)
{
  std::vector<std::size_t> cell(m.number_of_faces(), 0);
  std::vector<PL::Cell_type> types(m.number_of_faces(), type);
  const auto fim = get(boost::face_index, m);
  const auto fits = PL::fit_cell_geometry(m, boost::make_iterator_property_map(cell.begin(), fim),
                                          boost::make_iterator_property_map(types.begin(), fim), 1);
  return fits.at(0);
}

double angle_deg(const K::Vector_3& a, const K::Vector_3& b)
{
  const double c = std::abs(CGAL::to_double(a * b)) / std::sqrt(CGAL::to_double(a.squared_length() * b.squared_length()));
  return std::acos(std::min(1., c)) * 180 / M_PI;
}

TEST(CellGeometry, TiltedPlaneIsAPlaneWithItsNormal)
{
  const K::Vector_3 n(1, 2, 3);
  const K::Vector_3 a(2, -1, 0), b = CGAL::cross_product(n, a);
  const Mesh m = grid_mesh(30, 20, false, [&](double u, double v) { return CGAL::ORIGIN + 3 * u * a + 2 * v * b / std::sqrt(b.squared_length()); }, 5);
  const Geometry g = fit_whole(m);
  EXPECT_EQ(g.surface, PL::Surface_type::PLANE);
  EXPECT_LT(angle_deg(g.axis, n), 0.2);
  EXPECT_LT(g.max_distance, 1e-9);
}

TEST(CellGeometry, CylinderSphereTorusAndConeOfKnownParameters)
{
  {
    analytic::Cylinder c;
    c.r = 0.7;
    const Geometry g = fit_whole(c.mesh(6000));
    EXPECT_EQ(g.surface, PL::Surface_type::CYLINDER);
    EXPECT_NEAR(g.radius, 0.7, 0.007);
    EXPECT_LT(angle_deg(g.axis, K::Vector_3(0, 0, 1)), 0.2);
  }
  {
    analytic::Sphere s;
    s.r = 1.3;
    const Geometry g = fit_whole(s.mesh(6000));
    EXPECT_EQ(g.surface, PL::Surface_type::SPHERE);
    EXPECT_NEAR(g.radius, 1.3, 0.013);
    EXPECT_LT(std::sqrt(CGAL::to_double((g.point - CGAL::ORIGIN).squared_length())), 0.01);
  }
  {
    analytic::Torus t;
    t.R = 2;
    t.r = 0.5;
    // a fillet along a circular edge is a torus: the ball radius is the minor radius
    const Geometry g = fit_whole(t.mesh(8000), PL::Cell_type::FILLET);
    EXPECT_EQ(g.surface, PL::Surface_type::TORUS);
    EXPECT_NEAR(g.radius, 2, 0.02);
    EXPECT_NEAR(g.minor_radius, 0.5, 0.005);
    EXPECT_NEAR(std::abs(g.blend_radius), 0.5, 0.005);
    EXPECT_LT(angle_deg(g.axis, K::Vector_3(0, 0, 1)), 0.2);
  }
  {
    // a truncated cone of half-angle 30 degrees around the x axis, apex at (1, 2, 3)
    const double half = 30 * M_PI / 180;
    const K::Point_3 apex(1, 2, 3);
    const Mesh m = grid_mesh(60, 20, true, [&](double u, double v) {
      const double t = 1 + 2 * v, rho = t * std::tan(half), phi = 2 * M_PI * u;
      return K::Point_3(apex.x() + t, apex.y() + rho * std::cos(phi), apex.z() + rho * std::sin(phi));
    }, 7);
    const Geometry g = fit_whole(m);
    EXPECT_EQ(g.surface, PL::Surface_type::CONE);
    EXPECT_NEAR(g.half_angle * 180 / M_PI, 30, 0.5);
    EXPECT_LT(angle_deg(g.axis, K::Vector_3(1, 0, 0)), 0.5);
    EXPECT_LT(std::sqrt(CGAL::to_double(CGAL::squared_distance(g.point, apex))), 0.02);
  }
}

// Every B-rep surface of a shipped part fitted as one cell: planes along the axes, fillets
// of the part's radius.
struct Brep_fits
{
  std::map<int, int> class_of;
  std::map<int, Geometry> fit;
};

Brep_fits fit_brep_surfaces(const cad::Part& p)
{
  Brep_fits out;
  out.class_of = p.class_of_surface();
  std::size_t n = 0;
  for(int s : p.surface) n = std::max(n, std::size_t(s) + 1);
  std::vector<std::size_t> cell(p.surface.begin(), p.surface.end());
  std::vector<PL::Cell_type> types(p.surface.size());
  for(std::size_t i = 0; i < types.size(); ++i)
    types[i] = p.brep_class[i] == cad::FILLET ? PL::Cell_type::FILLET
             : p.brep_class[i] == cad::NODE_BLEND ? PL::Cell_type::NODE_PATCH : PL::Cell_type::FACE_PATCH;
  const auto fim = get(boost::face_index, p.mesh);
  const auto fits = PL::fit_cell_geometry(p.mesh, boost::make_iterator_property_map(cell.begin(), fim),
                                          boost::make_iterator_property_map(types.begin(), fim), n);
  for(const auto& sc : out.class_of) out.fit[sc.first] = fits.at(std::size_t(sc.first));
  return out;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0. : v[v.size() / 2];
}

// The relative errors of the fillet radii against `radius`, and checks that every plane of
// the part is a plane along a coordinate axis.
std::vector<double> check_planes_and_fillets(const std::string& name, double radius, bool all_convex)
{
  const cad::Part p = cad::load(name);
  const Brep_fits b = fit_brep_surfaces(p);
  std::vector<double> error;
  for(const auto& sc : b.class_of)
  {
    const Geometry& g = b.fit.at(sc.first);
    if(sc.second == cad::FILLET)
    {
      error.push_back(std::abs(std::abs(g.blend_radius) - radius) / radius);
      if(all_convex) EXPECT_GT(g.blend_radius, 0) << name << " surface " << sc.first << ": every fillet of a box is convex";
    }
    if(sc.second == cad::PLANE && g.surface == PL::Surface_type::PLANE)
    {
      double best = 90;
      for(const K::Vector_3& d : {K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0), K::Vector_3(0, 0, 1)})
        best = std::min(best, angle_deg(g.axis, d));
      EXPECT_LT(best, 0.2) << name << " surface " << sc.first;
    }
  }
  return error;
}

TEST(CellGeometry, FilletRadiiAndPlaneNormalsOfShippedParts)
{
  // clean meshes: the median fillet within 2 % of the B-rep radius
  for(const auto& part : std::vector<std::pair<std::string, double>>{{"small_box", 0.4}, {"small_slot", 0.15},
                                                                       {"holed_plate", 0.15}, {"thin_plate", 0.2}})
  {
    const bool box = part.first == "small_box" || part.first == "thin_plate"; // a slot and a hole have concave fillets
    const std::vector<double> error = check_planes_and_fillets(part.first, part.second, box);
    ASSERT_FALSE(error.empty()) << part.first;
    EXPECT_LT(median(error), 0.02) << part.first;
  }
  // noisy ones: within 5 %
  for(const auto& part : std::vector<std::pair<std::string, double>>{{"small_box_noisy", 0.4}, {"fine_noisy_box", 0.3}})
  {
    const std::vector<double> error = check_planes_and_fillets(part.first, part.second, true);
    ASSERT_FALSE(error.empty()) << part.first;
    EXPECT_LT(median(error), 0.05) << part.first;
  }
}

TEST(CellGeometry, SurfaceTypesOfTheHoledPlate)
{
  // a plate 0.8 thick with a hole of radius 0.6 along z, every edge filleted with radius
  // 0.15: planes, the hole's wall (a cylinder), the fillets around its two rims (tori of
  // major radius 0.75 and minor radius 0.15), those along the straight edges (cylinders
  // of radius 0.15) and the corner blends (spheres of radius 0.15)
  const cad::Part p = cad::load("holed_plate");
  const Brep_fits b = fit_brep_surfaces(p);
  std::size_t walls = 0, rims = 0, corners = 0;
  for(const auto& sc : b.class_of)
  {
    const Geometry& g = b.fit.at(sc.first);
    if(sc.second == cad::PLANE) EXPECT_EQ(g.surface, PL::Surface_type::PLANE) << sc.first;
    if(sc.second == cad::FILLET)
    {
      EXPECT_EQ(g.surface, PL::Surface_type::CYLINDER) << sc.first;
      EXPECT_NEAR(g.radius, 0.15, 0.0015) << sc.first;
    }
    if(g.surface == PL::Surface_type::CYLINDER && std::abs(g.radius - 0.6) < 0.006)
    {
      ++walls;
      EXPECT_LT(angle_deg(g.axis, K::Vector_3(0, 0, 1)), 0.2);
    }
    if(g.surface == PL::Surface_type::TORUS)
    {
      ++rims;
      EXPECT_NEAR(g.radius, 0.75, 0.0075) << sc.first;
      EXPECT_NEAR(g.minor_radius, 0.15, 0.0015) << sc.first;
      EXPECT_LT(angle_deg(g.axis, K::Vector_3(0, 0, 1)), 0.2);
    }
    if(g.surface == PL::Surface_type::SPHERE)
    {
      ++corners;
      EXPECT_NEAR(g.radius, 0.15, 0.0015) << sc.first;
    }
  }
  EXPECT_EQ(walls, 1u);
  EXPECT_EQ(rims, 2u);
  EXPECT_EQ(corners, 8u);
}

TEST(CellGeometry, LayoutCellsOfABoxAndTheirNeighbours)
{
  // the cut layout of the box: every fillet a cylinder of the B-rep radius between two
  // face patches at right angles to each other and to its axis
  const cad::Part p = cad::load("small_box");
  cad::Pipeline_run run = cad::layout_of(p.mesh);
  Mesh cut = p.mesh;
  auto patch = cut.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto type = cut.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
  auto source = cut.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
  ASSERT_EQ(PL::split_along_patch_layout(cut, run.graph, run.layout, patch, type, source), 0u);
  const auto cells = PL::fit_cell_geometry(cut, patch, type, run.layout.cells.size());
  ASSERT_EQ(cells.size(), run.layout.cells.size());
  std::size_t fillets = 0;
  for(std::size_t i = 0; i < cells.size(); ++i)
  {
    const Geometry& g = cells[i];
    if(run.layout.cells[i].type == PL::Cell_type::FACE_PATCH) EXPECT_EQ(g.surface, PL::Surface_type::PLANE) << i;
    if(run.layout.cells[i].type != PL::Cell_type::FILLET) continue;
    ++fillets;
    EXPECT_EQ(g.surface, PL::Surface_type::CYLINDER) << i;
    EXPECT_NEAR(g.blend_radius, 0.4, 0.008) << i;
    std::vector<std::size_t> faces;
    for(const auto& n : g.neighbors)
      if(run.layout.cells[n.first].type == PL::Cell_type::FACE_PATCH) faces.push_back(n.first);
    ASSERT_EQ(faces.size(), 2u) << "fillet " << i;
    const K::Vector_3 n0 = cells[faces[0]].axis, n1 = cells[faces[1]].axis;
    EXPECT_NEAR(angle_deg(n0, n1), 90, 0.2);
    EXPECT_NEAR(angle_deg(n0, g.axis), 90, 0.2);
    EXPECT_NEAR(angle_deg(n1, g.axis), 90, 0.2);
    // and the neighbourhood is symmetric
    for(std::size_t f : faces)
    {
      const auto& back = cells[f].neighbors;
      EXPECT_TRUE(std::any_of(back.begin(), back.end(), [&](const std::pair<std::size_t, double>& x) { return x.first == i; }));
    }
  }
  EXPECT_EQ(fillets, 12u);
}

TEST(CellGeometry, RefusesLabelsBeyondTheCellsAndABadTolerance)
{
  analytic::Sphere s;
  const Mesh m = s.mesh(500);
  std::vector<std::size_t> cell(m.number_of_faces(), 0);
  cell[3] = 2;
  std::vector<PL::Cell_type> types(m.number_of_faces(), PL::Cell_type::FACE_PATCH);
  const auto fim = get(boost::face_index, m);
  const auto cm = boost::make_iterator_property_map(cell.begin(), fim);
  const auto tm = boost::make_iterator_property_map(types.begin(), fim);
  EXPECT_THROW(PL::fit_cell_geometry(m, cm, tm, 2), PL::Invalid_input);
  EXPECT_NO_THROW(PL::fit_cell_geometry(m, cm, tm, 3));
  EXPECT_THROW(PL::fit_cell_geometry(m, cm, tm, 3, CGAL::parameters::fitting_tolerance(0.)), PL::Invalid_input);
  EXPECT_THROW(PL::fit_cell_geometry(m, cm, tm, 3, CGAL::parameters::fitting_tolerance(-1.)), PL::Invalid_input);
  // a cell with no face keeps the defaults
  const auto fits = PL::fit_cell_geometry(m, cm, tm, 3);
  EXPECT_EQ(fits[1].number_of_faces, 0u);
  EXPECT_EQ(fits[2].number_of_faces, 1u);
}

} // namespace
