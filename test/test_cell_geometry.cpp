// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// fit_cell_geometry() against known geometry: analytic surfaces of known parameters,
// and the B-rep surfaces of the shipped parts (their fillet radii, hole radii and axis-
// aligned planes are those scripts/make_parts.py built them with).

#include "analytic_surfaces.h"
#include "brep_scoring.h"
#include "cad_parts.h"
#include "pipeline_run.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/internal/fillet_spine.h>
#include <CGAL/Surface_mesh_patch_layout/internal/radius_line.h>
#include <CGAL/Surface_mesh_patch_layout/internal/tangent_blend.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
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

TEST(CellGeometry, CylindersAndConesMeshedAsOneStripBetweenTheirRims)
{
  // As CAD systems export them: 32 segments round, no vertex between the rims. The
  // vertices lie on two coaxial circles, which a sphere passes through too.
  auto strip = [](double r0, double r1, double height) {
    return grid_mesh(32, 1, true, [&](double u, double v) {
      const double r = r0 + (r1 - r0) * v, phi = 2 * M_PI * u;
      return K::Point_3(r * std::cos(phi), r * std::sin(phi), height * v);
    }, 11);
  };
  for(const double height : {1.15, 0.3})
  {
    const Geometry g = fit_whole(strip(0.7, 0.7, height));
    EXPECT_EQ(g.surface, PL::Surface_type::CYLINDER) << "height " << height;
    EXPECT_NEAR(g.radius, 0.7, 0.007);
    EXPECT_LT(angle_deg(g.axis, K::Vector_3(0, 0, 1)), 0.2);
  }
  for(const double half_angle : {45., 20.})
  {
    // its radius grows from 0.55 to 0.7 over the height that makes the half-angle; the
    // apex is on the axis where the radius would be 0
    const double height = 0.15 / std::tan(half_angle * M_PI / 180);
    const Geometry g = fit_whole(strip(0.55, 0.7, height));
    EXPECT_EQ(g.surface, PL::Surface_type::CONE) << "half-angle " << half_angle;
    EXPECT_NEAR(g.half_angle * 180 / M_PI, half_angle, 0.5);
    EXPECT_LT(angle_deg(g.axis, K::Vector_3(0, 0, 1)), 0.5);
    const double apex_z = -0.55 / std::tan(half_angle * M_PI / 180);
    EXPECT_LT(std::sqrt(CGAL::to_double(CGAL::squared_distance(g.point, K::Point_3(0, 0, apex_z)))), 0.02);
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
      if(run.layout.cells[n.cell].type == PL::Cell_type::FACE_PATCH) faces.push_back(n.cell);
    ASSERT_EQ(faces.size(), 2u) << "fillet " << i;
    const K::Vector_3 n0 = cells[faces[0]].axis, n1 = cells[faces[1]].axis;
    EXPECT_NEAR(angle_deg(n0, n1), 90, 0.2);
    EXPECT_NEAR(angle_deg(n0, g.axis), 90, 0.2);
    EXPECT_NEAR(angle_deg(n1, g.axis), 90, 0.2);
    // and the neighbourhood is symmetric
    for(std::size_t f : faces)
    {
      const auto& back = cells[f].neighbors;
      EXPECT_TRUE(std::any_of(back.begin(), back.end(), [&](const PL::Cell_neighbor<double>& x) { return x.cell == i; }));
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

namespace {

// A part cut along its layout, its cells fitted, and per cell the B-rep surface that
// covers most of its area.
struct Fitted_layout
{
  cad::Part part;
  cad::Pipeline_run run;
  Mesh cut;
  std::vector<Geometry> cells;
  std::vector<int> surface_of_cell;
};

Fitted_layout fitted_layout(const std::string& name)
{
  Fitted_layout f;
  f.part = cad::load(name);
  f.run = cad::layout_of(f.part.mesh);
  f.cut = f.part.mesh;
  auto patch = f.cut.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto type = f.cut.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
  auto source = f.cut.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
  EXPECT_EQ(PL::split_along_patch_layout(f.cut, f.run.graph, f.run.layout, patch, type, source), 0u);
  f.cells = PL::fit_cell_geometry(f.cut, patch, type, f.run.layout.cells.size());
  std::vector<std::map<int, double>> area(f.cells.size());
  for(auto fd : f.cut.faces())
    area[patch[fd]][f.part.surface[source[fd]]] += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(fd, f.cut));
  for(const auto& a : area)
    f.surface_of_cell.push_back(a.empty() ? -1 : std::max_element(a.begin(), a.end(), [](const auto& x, const auto& y) {
                                                    return x.second < y.second; })->first);
  return f;
}

// The FILLET cells of `f` whose B-rep surface is a fillet (class 1) of `brep`, with it.
std::vector<std::pair<std::size_t, const scoring::Brep_surface*>>
fillets_of_brep_fillets(const Fitted_layout& f, const std::map<int, scoring::Brep_surface>& brep)
{
  std::vector<std::pair<std::size_t, const scoring::Brep_surface*>> out;
  for(std::size_t c = 0; c < f.cells.size(); ++c)
  {
    const auto b = brep.find(f.surface_of_cell[c]);
    if(f.cells[c].type == PL::Cell_type::FILLET && b != brep.end() && b->second.cls == 1) out.emplace_back(c, &b->second);
  }
  return out;
}

} // namespace

TEST(CellGeometry, TopologyOfTheBoxAsItsBrep)
{
  // a box 4 x 3 x 2 with every edge filleted at radius 0.4: every face patch is bounded by
  // four fillets, every fillet by face patch, node patch, face patch, node patch, every
  // node patch by three fillets (face patches and corner blends touch at points); the
  // fillets run along the box's edges (their spines at 0.4 from two of its faces), 3.2,
  // 2.2 or 1.2 long between the corner blends
  const Fitted_layout f = fitted_layout("small_box");
  const double r = 0.4, size[3] = {4, 3, 2};
  std::size_t fillets = 0;
  for(std::size_t c = 0; c < f.cells.size(); ++c)
  {
    const Geometry& g = f.cells[c];
    ASSERT_EQ(g.boundary.size(), 1u) << "cell " << c << ": a disc";
    const auto& loop = g.boundary.front();
    const std::size_t runs = g.type == PL::Cell_type::FACE_PATCH ? 4 : g.type == PL::Cell_type::FILLET ? 4 : 3;
    ASSERT_EQ(loop.size(), runs) << "cell " << c;
    for(std::size_t k = 0; k < runs; ++k)
    {
      const PL::Cell_type here = f.cells[loop[k].cell].type, after = f.cells[loop[(k + 1) % runs].cell].type;
      if(g.type == PL::Cell_type::FILLET) EXPECT_NE(here, after) << "fillet " << c << ": face and node patches in turn";
      else EXPECT_EQ(here, PL::Cell_type::FILLET) << "cell " << c;
    }
    if(g.type != PL::Cell_type::FILLET) continue;
    ++fillets;
    for(std::size_t face : g.joined_faces)
    {
      ASSERT_NE(face, Geometry::no_cell);
      EXPECT_EQ(f.cells[face].type, PL::Cell_type::FACE_PATCH);
    }
    // the fillet is tangent to the faces it joins, up to the turn of the faces beside the
    // cut (a face turns by an edge over the radius, 14 degrees here), far from a crease
    for(const auto& n : g.neighbors)
      if(n.cell == g.joined_faces[0] || n.cell == g.joined_faces[1]) EXPECT_LT(std::abs(n.angle), 25 * M_PI / 180) << c;
    const double length = g.spine_length;
    EXPECT_TRUE(std::abs(length - 3.2) < 0.064 || std::abs(length - 2.2) < 0.044 || std::abs(length - 1.2) < 0.024)
        << "fillet " << c << " is " << length << " long";
    ASSERT_GE(g.spine.size(), 3u);
    for(const K::Point_3& p : g.spine)
    {
      int at_radius = 0;
      for(int a = 0; a < 3; ++a)
        if(std::abs(p[a] - r) < 0.01 || std::abs(p[a] - (size[a] - r)) < 0.01) ++at_radius;
      EXPECT_GE(at_radius, 2) << "fillet " << c << ": a spine point off the edge's axis";
    }
    EXPECT_NEAR(g.end_radii[0], r, 0.02 * r) << c;
    EXPECT_NEAR(g.end_radii[1], r, 0.02 * r) << c;
    EXPECT_NEAR(g.radius_range[0], r, 0.02 * r) << c;
    EXPECT_NEAR(g.radius_range[1], r, 0.02 * r) << c;
  }
  EXPECT_EQ(fillets, 12u);

  // the neighbours are the B-rep's adjacencies: surfaces sharing mesh edges (beyond a
  // point contact of an edge or so)
  std::map<std::pair<int, int>, double> shared;
  const double h = 0.1; // the part's mesh size
  for(auto e : f.part.mesh.edges())
  {
    const auto hd = f.part.mesh.halfedge(e);
    const int a = f.part.surface[std::size_t(f.part.mesh.face(hd))], b = f.part.surface[std::size_t(f.part.mesh.face(f.part.mesh.opposite(hd)))];
    if(a != b) shared[std::minmax(a, b)] += std::sqrt(CGAL::to_double(CGAL::squared_distance(f.part.mesh.point(f.part.mesh.source(hd)),
                                                                                            f.part.mesh.point(f.part.mesh.target(hd)))));
  }
  for(std::size_t c = 0; c < f.cells.size(); ++c)
    for(std::size_t d = c + 1; d < f.cells.size(); ++d)
    {
      double length = 0;
      for(const auto& n : f.cells[c].neighbors)
        if(n.cell == d) length = n.length;
      const auto it = shared.find(std::minmax(f.surface_of_cell[c], f.surface_of_cell[d]));
      const double brep = it == shared.end() ? 0. : it->second;
      if(brep > 1.5 * h) EXPECT_GT(length, 0) << "cells " << c << " and " << d << " are B-rep neighbours";
      if(length > 1.5 * h) EXPECT_GT(brep, 0) << "cells " << c << " and " << d << " are no B-rep neighbours";
    }
}

TEST(CellGeometry, CreasesOfTheSharpBox)
{
  // a box 4 x 3 x 2 with sharp edges: every face patch meets four others at convex right
  // angles along the box's edges
  const Fitted_layout f = fitted_layout("small_sharp_box");
  ASSERT_EQ(f.cells.size(), 6u);
  std::multiset<long> lengths;
  for(std::size_t c = 0; c < f.cells.size(); ++c)
  {
    EXPECT_EQ(f.cells[c].surface, PL::Surface_type::PLANE);
    ASSERT_EQ(f.cells[c].neighbors.size(), 4u) << c;
    for(const auto& n : f.cells[c].neighbors)
    {
      EXPECT_NEAR(n.angle, M_PI / 2, M_PI / 180) << "crease " << c << "-" << n.cell;
      if(c < n.cell) lengths.insert(std::lround(10 * n.length));
    }
  }
  EXPECT_EQ(lengths, (std::multiset<long>{20, 20, 20, 20, 30, 30, 30, 30, 40, 40, 40, 40}));
}

// A plate whose every third edge has a fillet whose radius varies from 0.1 or 0.12 to 0.35
// (scripts/make_parts.py), at three mesh sizes: the smallest radius 3.3 edges
// (fine_tapered), 2.4 (small_tapered) and 2.2 edges (coarse_tapered); the vertex normals of
// a fillet two edges wide turn too little across it.
struct Tapered_part
{
  const char* name;
  double h; // the part's mesh size (scripts/make_parts.py)
};

class EndRadiiOfVariableRadiusFillets : public ::testing::TestWithParam<Tapered_part>
{
};

TEST_P(EndRadiiOfVariableRadiusFillets, AreTheBrepRadiiWhereTheSpineEnds)
{
  // the B-rep radii along each fillet surface (its sections' circles), and those of the
  // constant ones, from its B-rep model (data/NAME.brep): each end radius against the
  // B-rep's radius where the cell's spine ends
  const Tapered_part part = GetParam();
  const auto brep = scoring::read_brep(std::string(SMPL_TEST_DATA_DIR) + "/" + part.name + ".brep");
  ASSERT_FALSE(brep.empty());
  const Fitted_layout f = fitted_layout(part.name);
  std::size_t variable = 0, constant = 0;
  for(std::size_t c = 0; c < f.cells.size(); ++c)
  {
    const Geometry& g = f.cells[c];
    const auto b = brep.find(f.surface_of_cell[c]);
    if(g.type != PL::Cell_type::FILLET || b == brep.end()) continue;
    const double e0 = b->second.end_radius[0], e1 = b->second.end_radius[1];
    if(std::abs(e0 - e1) < 0.05 * std::max(e0, e1))
    {
      ++constant;
      EXPECT_NEAR(std::abs(g.blend_radius), b->second.radius, 0.02 * b->second.radius) << c;
      continue;
    }
    ++variable;
    ASSERT_GE(g.spine.size(), 2u) << "fillet " << c;
    ASSERT_GE(b->second.profile_centre.size(), 2u) << "surface " << b->first;
    const double r0 = scoring::radius_near(b->second, g.spine.front()), r1 = scoring::radius_near(b->second, g.spine.back());
    EXPECT_NEAR(std::abs(g.end_radii[0]), r0, 0.05 * r0) << "fillet " << c;
    EXPECT_NEAR(std::abs(g.end_radii[1]), r1, 0.05 * r1) << "fillet " << c;
    // the spine's ends lie on the surface's line of centres (within an edge or so)
    EXPECT_LT(scoring::profile_distance(b->second, g.spine.front()), 2 * part.h) << "fillet " << c;
    EXPECT_LT(scoring::profile_distance(b->second, g.spine.back()), 2 * part.h) << "fillet " << c;
    EXPECT_LE(std::abs(g.radius_range[0]), std::abs(g.radius_range[1]));
    EXPECT_LE(std::abs(g.radius_range[0]), std::min(std::abs(g.end_radii[0]), std::abs(g.end_radii[1])));
    EXPECT_GE(std::abs(g.radius_range[1]), std::max(std::abs(g.end_radii[0]), std::abs(g.end_radii[1])));
  }
  EXPECT_EQ(variable, 4u);
  EXPECT_EQ(constant, 8u);
}

INSTANTIATE_TEST_SUITE_P(CellGeometry, EndRadiiOfVariableRadiusFillets,
                         ::testing::Values(Tapered_part{"fine_tapered", 0.03}, Tapered_part{"small_tapered", 0.05},
                                           Tapered_part{"coarse_tapered", 0.045}),
                         [](const ::testing::TestParamInfo<Tapered_part>& info) { return std::string(info.param.name); });

class ConstantRadiusFillets : public ::testing::TestWithParam<const char*>
{
};

TEST_P(ConstantRadiusFillets, HaveTheBrepRadiusAtBothEnds)
{
  // parts whose fillets have one radius each, meshed with noise of 5 and 7 % of an edge: a
  // block with chamfered and filleted edges and a plate with a hole: no fillet is read
  // as one whose radius varies, both its end radii within 5 % of the B-rep's (data/NAME.brep)
  const auto brep = scoring::read_brep(std::string(SMPL_TEST_DATA_DIR) + "/" + GetParam() + ".brep");
  ASSERT_FALSE(brep.empty());
  const Fitted_layout f = fitted_layout(GetParam());
  const auto fillets = fillets_of_brep_fillets(f, brep);
  for(const auto& fillet : fillets)
  {
    const Geometry& g = f.cells[fillet.first];
    const scoring::Brep_surface& b = *fillet.second;
    const double r = b.radius;
    ASSERT_LT(std::abs(b.end_radius[0] - b.end_radius[1]), 1e-6 * r) << "surface " << f.surface_of_cell[fillet.first];
    EXPECT_NEAR(std::abs(g.end_radii[0]), r, 0.05 * r) << "fillet " << fillet.first << " ends " << g.end_radii[0] << " " << g.end_radii[1];
    EXPECT_NEAR(std::abs(g.end_radii[1]), r, 0.05 * r) << "fillet " << fillet.first << " ends " << g.end_radii[0] << " " << g.end_radii[1];
  }
  EXPECT_GE(fillets.size(), 6u);
}

INSTANTIATE_TEST_SUITE_P(CellGeometry, ConstantRadiusFillets, ::testing::Values("chamfered_block_noisy", "holed_plate_noisy"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

class FilletsOneOrTwoEdgesWide : public ::testing::TestWithParam<const char*>
{
};

TEST_P(FilletsOneOrTwoEdgesWide, HaveTheBrepRadius)
{
  // parts whose fillets (of one radius each) are 1.5 to 3 edges wide, so that their cells
  // reach a face row onto the faces they join: every fillet's radius within 1 % of the
  // B-rep's (data/NAME.brep)
  const auto brep = scoring::read_brep(std::string(SMPL_TEST_DATA_DIR) + "/" + GetParam() + ".brep");
  ASSERT_FALSE(brep.empty());
  const Fitted_layout f = fitted_layout(GetParam());
  const auto fillets = fillets_of_brep_fillets(f, brep);
  for(const auto& fillet : fillets)
    EXPECT_NEAR(std::abs(f.cells[fillet.first].blend_radius), fillet.second->radius, 0.01 * fillet.second->radius)
        << "fillet " << fillet.first;
  EXPECT_GE(fillets.size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(CellGeometry, FilletsOneOrTwoEdgesWide,
                         ::testing::Values("small_obround_plate", "small_rounded_rectangle_plate", "graded_pad_plate",
                                           "coarse_box"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

TEST(CellGeometry, FilletTangentToTwoPlanesFromAShortArc)
{
  // planes z = 0 and one turned by 45 degrees about the x axis, meeting along it, and a
  // convex fillet of radius 0.2 between them: its centre line is 0.2 below both. Sampled
  // at three angles of its eighth of a turn and one row on each plane beyond its tangency
  // lines, as a fillet cell one face row wider than the fillet is; the vertices on the
  // faces say nothing of the radius, and the tangent fit leaves them out
  using PL::internal::Vec3;
  const double r = 0.2, turn = CGAL_PI / 4;
  PL::internal::Primitive_fit top, chamfer;
  top.valid = chamfer.valid = true;
  top.point = Vec3(0, 0, 0);
  top.axis = Vec3(0, 0, 1);
  chamfer.point = Vec3(0, 0, 0);
  chamfer.axis = Vec3(0, std::sin(turn), std::cos(turn));
  // in the section across x: the centre, 0.2 below both planes, and the arc from the
  // tangency line on the top plane (angle 0, straight above the centre) to the one on the
  // chamfer (angle 45 degrees)
  const double cy = -r * std::tan(turn / 2), cz = -r;
  auto on_arc = [&](double a) { return std::array<double, 2>{{cy + r * std::sin(a), cz + r * std::cos(a)}}; };
  PL::internal::Surface_samples s;
  for(int i = 0; i <= 10; ++i)
  {
    const double x = 0.1 * i;
    std::vector<std::array<double, 2>> section = {on_arc(0), on_arc(turn / 2), on_arc(turn)};
    section.push_back({{cy - 0.1, 0.}}); // on the top plane, beyond the arc
    const std::array<double, 2> end = on_arc(turn); // on the chamfer, beyond the arc
    section.push_back({{end[0] + 0.1 * std::cos(turn), end[1] - 0.1 * std::sin(turn)}});
    for(const auto& yz : section)
    {
      s.point.emplace_back(x, yz[0], yz[1]);
      s.point_weight.push_back(1.);
    }
  }
  PL::internal::Primitive_fit free;
  free.valid = true;
  free.kind = PL::internal::Fitted_kind::CYLINDER;
  free.axis = Vec3(1, 0, 0);
  free.point = Vec3(0, cy, cz - 0.02); // a free fit 10 % too large
  free.radius = 1.1 * r;
  const PL::internal::Primitive_fit t = PL::internal::tangent_refit(free, top, chamfer, s, 1e-3);
  ASSERT_TRUE(t.valid);
  EXPECT_NEAR(t.radius, r, 1e-9);
  EXPECT_NEAR(std::abs(t.axis.x), 1., 1e-12);
  EXPECT_NEAR(t.point.y, cy, 1e-9);
  EXPECT_NEAR(t.point.z, cz, 1e-9);
  // planes that do not meet (parallel) fix no fillet between them
  EXPECT_FALSE(PL::internal::tangent_refit(free, top, top, s, 1e-3).valid);
}

TEST(CellGeometry, FilletTangentToAPlaneAndACylinderAboutItsNormal)
{
  // a boss of radius 1 about z on the plane z = 0, and the concave fillet of radius 0.1
  // around its foot: a torus of major radius 1.1 about z whose tube centre is 0.1 above the
  // plane. Samples on the quarter arc and on the two faces beyond it
  using PL::internal::Vec3;
  const double R = 1, r = 0.1;
  PL::internal::Primitive_fit plane, boss;
  plane.valid = boss.valid = true;
  plane.point = Vec3(0, 0, 0);
  plane.axis = Vec3(0, 0, 1);
  boss.kind = PL::internal::Fitted_kind::CYLINDER;
  boss.point = Vec3(0, 0, 0.5);
  boss.axis = Vec3(0, 0, -1);
  boss.radius = R;
  PL::internal::Surface_samples s;
  for(int i = 0; i < 24; ++i)
  {
    const double phi = 2 * CGAL_PI * i / 24;
    const Vec3 out(std::cos(phi), std::sin(phi), 0);
    for(int k = 0; k <= 4; ++k)
    {
      const double a = CGAL_PI / 2 * k / 4; // from the cylinder (a = 0) to the plane
      s.point.push_back(out * (R + r - r * std::cos(a)) + Vec3(0, 0, r - r * std::sin(a)));
      s.point_weight.push_back(1.);
    }
    s.point.push_back(out * (R + r + 0.05)); // on the plane
    s.point.push_back(out * R + Vec3(0, 0, r + 0.05)); // on the boss
    s.point_weight.insert(s.point_weight.end(), 2, 1.);
  }
  PL::internal::Primitive_fit free;
  free.valid = true;
  free.kind = PL::internal::Fitted_kind::TORUS;
  free.point = Vec3(0, 0, 0.1);
  free.axis = Vec3(0, 0, 1);
  free.radius = 1.1;
  free.minor_radius = 0.108;
  const PL::internal::Primitive_fit t = PL::internal::tangent_refit(free, plane, boss, s, 1e-3);
  ASSERT_TRUE(t.valid);
  EXPECT_EQ(t.kind, PL::internal::Fitted_kind::TORUS);
  EXPECT_NEAR(t.minor_radius, r, 1e-9);
  EXPECT_NEAR(t.radius, R + r, 1e-9);
  EXPECT_NEAR(t.point.z, r, 1e-9);
  // a cylinder whose axis is not the plane's normal: no face of revolution about one axis
  boss.axis = Vec3(1, 0, 0);
  EXPECT_FALSE(PL::internal::tangent_refit(free, plane, boss, s, 1e-3).valid);
}

TEST(CellGeometry, SectionRadiusOfATaperingPieceFromItsPositions)
{
  // a quarter of a canal surface along x whose radius grows as 0.1 + 0.3 x and whose
  // centre drifts as (0.3 x, 0.3 x) across it (as a fillet's centre moves out from the two
  // faces it joins with its radius), sampled at seven places along x in [-0.05, 0.05] and seven angles: its radius
  // at the pieces' mean point, x = 0, is 0.1 whatever the drift and the slope
  std::vector<PL::internal::Vec3> p;
  std::vector<double> w;
  for(int i = -3; i <= 3; ++i)
    for(int k = 0; k <= 6; ++k)
    {
      const double x = 0.05 * i / 3, angle = CGAL_PI / 2 * k / 6, r = 0.1 + 0.3 * x;
      p.emplace_back(x, 0.3 * x + r * std::cos(angle), 0.3 * x + r * std::sin(angle));
      w.push_back(1.);
    }
  EXPECT_NEAR(PL::internal::local_section_radius(p, w, PL::internal::Vec3(1, 0, 0)), 0.1, 1e-6);
  // points at one place along the tangent: the circle through them
  std::vector<PL::internal::Vec3> q;
  for(int k = 0; k <= 6; ++k) q.emplace_back(0., 0.2 * std::cos(CGAL_PI / 2 * k / 6), 0.2 * std::sin(CGAL_PI / 2 * k / 6));
  EXPECT_NEAR(PL::internal::local_section_radius(q, std::vector<double>(q.size(), 1.), PL::internal::Vec3(1, 0, 0)), 0.2, 1e-6);
  // collinear points fix no circle
  std::vector<PL::internal::Vec3> line;
  for(int k = 0; k <= 6; ++k) line.emplace_back(0.01 * k, 0.1 * k, 0.);
  EXPECT_EQ(PL::internal::local_section_radius(line, std::vector<double>(line.size(), 1.), PL::internal::Vec3(1, 0, 0)), 0.);
}

TEST(CellGeometry, RadiusProfilesRecoverAParabolaAndALineBesideAnOutlier)
{
  // radii along a fillet of the law 0.2 + 0.1 x - 0.3 x^2, one of them 0.05 off (a station
  // in a corner blend): the robust parabola is the law, its bend far beyond its error;
  // through samples of a line the parabola's bend is nothing
  std::vector<PL::internal::Radius_sample> bent, straight;
  for(int i = 0; i <= 10; ++i)
  {
    const double x = 0.1 * i;
    bent.push_back({x, 0.2 + 0.1 * x - 0.3 * x * x + (i == 7 ? 0.05 : 0.), 1.});
    straight.push_back({x, 0.2 + 0.1 * x + (i == 7 ? 0.05 : 0.), 1.});
  }
  const auto parabola = PL::internal::fit_radius_polynomial<2>(bent);
  ASSERT_TRUE(parabola.valid);
  EXPECT_NEAR(parabola.c[0], 0.2, 1e-6);
  EXPECT_NEAR(parabola.c[1], 0.1, 1e-6);
  EXPECT_NEAR(parabola.c[2], -0.3, 1e-6);
  EXPECT_GT(std::abs(parabola.c[2]), 3 * parabola.error[2]);
  const auto line = PL::internal::fit_radius_line(straight);
  ASSERT_TRUE(line.valid);
  EXPECT_NEAR(line(0.), 0.2, 1e-6);
  EXPECT_NEAR(line.slope(), 0.1, 1e-6);
  const auto flat = PL::internal::fit_radius_polynomial<2>(straight);
  ASSERT_TRUE(flat.valid);
  EXPECT_NEAR(flat.c[2], 0., 1e-6);
  // too few samples, or all at one place, fix no line
  EXPECT_FALSE(PL::internal::fit_radius_line({{0., 0.1, 1.}, {1., 0.2, 1.}}).valid);
  EXPECT_FALSE(PL::internal::fit_radius_line({{0.5, 0.1, 1.}, {0.5, 0.2, 1.}, {0.5, 0.3, 1.}}).valid);
}

TEST(CellGeometry, FacePatchesThatReachIntoBlendsAreTheirPlanes)
{
  // the tray without its bottom: the blends along the removed face are cut open (class 4),
  // and the side walls' face patches run into them; every face patch is still the plane
  // of its B-rep face (the fits leave the blend out), along a coordinate axis
  const Fitted_layout f = fitted_layout("small_tray");
  std::size_t planes = 0;
  bool reaches_into_a_blend = false;
  for(std::size_t c = 0; c < f.cells.size(); ++c)
  {
    const Geometry& g = f.cells[c];
    if(g.type != PL::Cell_type::FACE_PATCH) continue;
    ++planes;
    EXPECT_EQ(g.surface, PL::Surface_type::PLANE) << "face patch " << c;
    double best = 90;
    for(const K::Vector_3& d : {K::Vector_3(1, 0, 0), K::Vector_3(0, 1, 0), K::Vector_3(0, 0, 1)})
      best = std::min(best, angle_deg(g.axis, d));
    EXPECT_LT(best, 0.2) << "face patch " << c;
    EXPECT_LE(g.outlier_share, 0.5) << c;
    reaches_into_a_blend = reaches_into_a_blend || g.outlier_share > 0.1;
  }
  EXPECT_EQ(planes, 9u);
  EXPECT_TRUE(reaches_into_a_blend) << "no wall reaches into the cut-open blends: the test tests nothing";
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(CellGeometry, ParallelEqualsSequential)
{
  // every cell is fitted on its own: the same results in either mode, bit for bit
  const Fitted_layout f = fitted_layout("fine_tapered");
  Mesh cut = f.cut;
  // the cut's maps (add_property_map returns the existing one)
  const auto patch = cut.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  const auto type = cut.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
  const std::vector<Geometry> par = PL::fit_cell_geometry(cut, patch, type, f.run.layout.cells.size(),
                                                          CGAL::parameters::concurrency_tag(CGAL::Parallel_tag()));
  ASSERT_EQ(par.size(), f.cells.size());
  for(std::size_t c = 0; c < par.size(); ++c)
  {
    const Geometry &a = par[c], &b = f.cells[c];
    EXPECT_EQ(a.type, b.type) << c;
    EXPECT_EQ(a.surface, b.surface) << c;
    EXPECT_EQ(a.point, b.point) << c;
    EXPECT_EQ(a.axis, b.axis) << c;
    EXPECT_EQ(a.radius, b.radius) << c;
    EXPECT_EQ(a.rms_distance, b.rms_distance) << c;
    EXPECT_EQ(a.blend_radius, b.blend_radius) << c;
    EXPECT_EQ(a.end_radii, b.end_radii) << c;
    EXPECT_EQ(a.radius_range, b.radius_range) << c;
    EXPECT_EQ(a.spine, b.spine) << c;
    EXPECT_EQ(a.joined_faces, b.joined_faces) << c;
    ASSERT_EQ(a.neighbors.size(), b.neighbors.size()) << c;
    for(std::size_t k = 0; k < a.neighbors.size(); ++k)
    {
      EXPECT_EQ(a.neighbors[k].cell, b.neighbors[k].cell) << c;
      EXPECT_EQ(a.neighbors[k].length, b.neighbors[k].length) << c;
    }
  }
}
#endif
