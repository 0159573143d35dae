// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Creases in the pipeline, against known geometry: regions that end at the creases,
// curvatures that do not cross them, feature-graph edges that know their kind, and
// layouts whose creases are curves on the mesh edges, with no fillet and no node patch.

#include "brep_scoring.h"
#include "cad_parts.h"
#include "pipeline_run.h"

#include <CGAL/Surface_mesh_patch_layout/detect_creases.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/generators.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace {

namespace PL = CGAL::Surface_mesh_patch_layout;
using cad::Mesh;
typedef cad::K K;
typedef Mesh::Face_index face_descriptor;

Mesh twelve_triangle_box()
{
  Mesh m;
  CGAL::make_hexahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0),
                        K::Point_3(0, 1, 1), K::Point_3(0, 0, 1), K::Point_3(1, 0, 1), K::Point_3(1, 1, 1), m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

// The faces labelled by the layout, scored against the part's B-rep.
scoring::Partition_score labelled_score(const cad::Part& p, const cad::Pipeline_run& r)
{
  std::vector<std::size_t> patch(p.mesh.number_of_faces());
  std::vector<PL::Cell_type> type(p.mesh.number_of_faces());
  PL::label_faces_with_patch_layout(p.mesh, r.graph, r.layout, boost::make_iterator_property_map(patch.begin(), get(boost::face_index, p.mesh)),
                                    boost::make_iterator_property_map(type.begin(), get(boost::face_index, p.mesh)));
  std::vector<int> t(type.size());
  for(std::size_t i = 0; i < type.size(); ++i) t[i] = int(type[i]);
  std::vector<std::size_t> source(p.mesh.number_of_faces());
  for(std::size_t i = 0; i < source.size(); ++i) source[i] = i;
  return scoring::score_partition(p.mesh, p.mesh, source, p.surface, p.brep_class, patch, &t);
}

// The mesh cut along the layout (no curve piece left out), its cells scored against the
// part's B-rep.
scoring::Partition_score cut_score(const cad::Part& p, const cad::Pipeline_run& r)
{
  Mesh cut = p.mesh;
  auto patch = cut.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = cut.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = cut.add_property_map<face_descriptor, std::size_t>("f:source").first;
  EXPECT_EQ(PL::split_along_patch_layout(cut, r.graph, r.layout, patch, type, source), 0u);
  std::vector<std::size_t> patches, sources;
  std::vector<int> types;
  for(face_descriptor f : cut.faces()) { patches.push_back(patch[f]); types.push_back(int(type[f])); sources.push_back(source[f]); }
  return scoring::score_partition(p.mesh, cut, sources, p.surface, p.brep_class, patches, &types);
}

// The layout of `r`, as labelled faces and as the cut mesh, matches every B-rep surface of
// the part one to one with at least `type_share` of the area typed as the B-rep types it.
void expect_every_surface_matched(const cad::Part& p, const cad::Pipeline_run& r, double type_share)
{
  for(const scoring::Partition_score& s : {labelled_score(p, r), cut_score(p, r)})
  {
    EXPECT_GE(s.type_share, type_share);
    EXPECT_EQ(s.matched, s.surfaces);
  }
}

// Every cycle of every cell closes: each curve ends at the offset node where the next begins.
template <class Layout>
bool cycles_close(const Layout& layout)
{
  for(const auto& cell : layout.cells)
    for(const auto& cycle : cell.boundary)
    {
      if(cycle.size() == 1 && layout.curves[cycle[0].curve].closed) continue;
      for(std::size_t k = 0; k < cycle.size(); ++k)
      {
        const auto& a = layout.curves[cycle[k].curve];
        const auto& b = layout.curves[cycle[(k + 1) % cycle.size()].curve];
        const std::size_t a_end = cycle[k].reversed ? a.start : a.end;
        const std::size_t b_start = cycle[(k + 1) % cycle.size()].reversed ? b.end : b.start;
        if(a_end == Layout::none || a_end != b_start) return false;
      }
    }
  return true;
}

TEST(CreasesInLayout, TwelveTriangleBoxIsSixFacesTwelveCreasesEightCorners)
{
  const Mesh m = twelve_triangle_box();
  const cad::Pipeline_run r = cad::layout_of(m);
  EXPECT_EQ(r.graph.regions.size(), 6u);
  EXPECT_EQ(r.graph.number_of_creases(), 12u);
  EXPECT_EQ(r.graph.number_of_feature_edges(), 12u);
  EXPECT_EQ(r.graph.number_of_corners(), 8u);
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 6u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 0u);
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  // the two triangles of each side of the box are one region, the six sides six regions
  std::map<std::size_t, std::set<std::size_t>> normals_of_region;
  for(face_descriptor f : m.faces())
  {
    const K::Vector_3 n = CGAL::Polygon_mesh_processing::compute_face_normal(f, m);
    const std::size_t axis = std::abs(n.x()) > 0.5 ? 0 : (std::abs(n.y()) > 0.5 ? 1 : 2);
    normals_of_region[r.region[std::size_t(f)]].insert(2 * axis + (n[int(axis)] > 0));
  }
  EXPECT_EQ(normals_of_region.size(), 6u);
  for(const auto& n : normals_of_region) EXPECT_EQ(n.second.size(), 1u);
  // the corners are points: the four crease curves of each face patch meet at offset nodes
  EXPECT_TRUE(cycles_close(r.layout));
  std::size_t crease_curves = 0;
  for(const auto& c : r.layout.curves) crease_curves += c.type == PL::Layout_curve_type::CREASE;
  EXPECT_EQ(crease_curves, 24u); // each crease bounds the face patch on either side
}

TEST(CreasesInLayout, SharpBoxHasItsSixFacesAndCreasesOnTheBrepEdges)
{
  const cad::Part p = cad::load("small_sharp_box");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.graph.regions.size(), 6u);
  EXPECT_EQ(r.graph.number_of_creases(), 12u);
  EXPECT_EQ(r.graph.number_of_corners(), 8u);
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 6u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 0u);
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  EXPECT_TRUE(cycles_close(r.layout));
  // every mesh edge of a crease lies on a B-rep edge: its faces are on two B-rep faces
  for(const auto& e : r.graph.edges)
  {
    if(!e.crease) continue;
    for(auto h : e.halfedges) EXPECT_NE(p.surface[std::size_t(p.mesh.face(h))], p.surface[std::size_t(p.mesh.face(p.mesh.opposite(h)))]);
  }
  const scoring::Partition_score s = labelled_score(p, r);
  EXPECT_EQ(s.type_share, 1.);
  EXPECT_EQ(s.matched, s.surfaces);
}

TEST(CreasesInLayout, FilletsEndOnTheCreasesOfTheTopAndBottom)
{
  // a box whose four vertical edges are filleted and whose top and bottom edges are sharp:
  // every fillet ends on a crease at both ends, and no node patch is made
  const cad::Part p = cad::load("box_vertical_fillets");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.graph.regions.size(), 6u);
  EXPECT_EQ(r.graph.number_of_creases(), 8u);
  EXPECT_EQ(r.graph.number_of_feature_edges() - r.graph.number_of_creases(), 4u);
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 6u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 4u);
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  EXPECT_TRUE(cycles_close(r.layout));
  // labelled, and cut along the layout (the cells as exact face sets): the same answer
  expect_every_surface_matched(p, r, 0.97);
}

TEST(CreasesInLayout, NoisyChamferedBlockKeepsItsFaces)
{
  // planes, chamfers and fillets; vertex noise of 5 % of an edge. The top outline is
  // filleted and the vertical edges below it are sharp: at each of the eight corners of
  // the outline a crease runs into the meeting of two fillets, which the B-rep mitres
  const cad::Part p = cad::load("chamfered_block_noisy");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), std::size_t(p.count(cad::PLANE)));
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), std::size_t(p.count(cad::FILLET)));
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  EXPECT_TRUE(cycles_close(r.layout));
  const scoring::Partition_score s = labelled_score(p, r);
  EXPECT_GE(s.type_share, 0.95);
  EXPECT_EQ(s.matched, s.surfaces);
}

TEST(CreasesInLayout, FilletsMeetAtASeamWhereACreaseRunsIntoThem)
{
  // a box whose top outline is filleted and whose vertical edges are sharp, meshed at 2.5
  // edges per fillet radius: at each top corner two fillets meet above a crease, along a
  // seam that continues the crease (the B-rep mitres them); no node patch
  const cad::Part p = cad::load("top_filleted_box_coarse");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.graph.number_of_creases(), 8u); // the four vertical edges and the bottom outline
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 6u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 4u);
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  EXPECT_TRUE(cycles_close(r.layout));
  // the seams: node curves between two fillets, on the B-rep's boundary between them
  std::vector<K::Segment_3> brep_seams;
  for(auto h : p.mesh.halfedges())
  {
    const face_descriptor a = p.mesh.face(h), b = p.mesh.face(p.mesh.opposite(h));
    if(a != Mesh::null_face() && b != Mesh::null_face() && p.brep_class[a] == cad::FILLET && p.brep_class[b] == cad::FILLET &&
       p.surface[a] != p.surface[b])
      brep_seams.emplace_back(p.mesh.point(p.mesh.source(h)), p.mesh.point(p.mesh.target(h)));
  }
  ASSERT_FALSE(brep_seams.empty());
  const double h = scoring::mean_edge_length(p.mesh);
  std::size_t seams = 0;
  for(const auto& c : r.layout.curves)
  {
    if(c.type != PL::Layout_curve_type::NODE || c.fillet == PL::Patch_layout<Mesh, K::FT>::none) continue;
    ++seams;
    EXPECT_NE(c.edge, c.fillet);
    for(const auto& l : c.locations)
    {
      const K::Point_3 q = CGAL::Polygon_mesh_processing::construct_point(l, p.mesh);
      double d = std::numeric_limits<double>::infinity();
      for(const auto& s : brep_seams) d = std::min(d, std::sqrt(CGAL::squared_distance(q, s)));
      EXPECT_LT(d, 1.5 * h) << "seam of node " << c.node;
    }
  }
  EXPECT_EQ(seams, 4u);
  // labelled, and cut along the layout (the cells as exact face sets): the same answer
  expect_every_surface_matched(p, r, 0.97);
}

TEST(CreasesInLayout, RoundedEndsAreFacesThatMeetTheSidesAtTangentSeams)
{
  // small_obround_plate: a plate 0.5 thick around the segment (0, 0)-(2, 0) with
  // half-cylinder ends of radius 0.8 that run on tangentially into its flat sides, a hole
  // of radius 0.3 at each end, the top outline filleted (radius 0.15), the bottom outline
  // and the hole rims sharp. Each end turns half a turn: a face of the part, not a blend
  // between the sides, and nothing lies between it and a side but a tangent seam (the
  // vertical B-rep edges at x = 0 and x = 2, y = +-0.8, below the fillet). The holes
  // (curvature 1/0.3) are only 2 times less curved than the fillets, too little to tell a
  // wall from a blend by curvature, but they turn a full turn, which no blend does: they
  // are faces of their own too.
  const cad::Part p = cad::load("small_obround_plate");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_TRUE(cycles_close(r.layout));
  const double h = scoring::mean_edge_length(p.mesh);
  auto seam_distance = [&](const K::Point_3& q) {
    double d = std::numeric_limits<double>::infinity();
    for(double x : {0., 2.})
      for(double y : {-0.8, 0.8})
        d = std::min(d, std::sqrt(CGAL::squared_distance(q, K::Segment_3(K::Point_3(x, y, 0), K::Point_3(x, y, 0.35)))));
    return d;
  };
  // the seams: crease edges of the graph on those four lines from the bottom up to the
  // fillet, where they may go on between the regions of the side and the end (the fillet's
  // lower half is split between them) in the plane where the B-rep splits the fillet
  // (x = 0 or x = 2), but not beyond the fillet's middle
  std::size_t seams = 0;
  for(std::size_t e = 0; e < r.graph.edges.size(); ++e)
  {
    if(!r.graph.edges[e].crease) continue;
    bool on_seam = true;
    double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
    for(auto v : r.graph.edge_vertices(e, p.mesh))
    {
      const K::Point_3 q = p.mesh.point(v);
      z_min = std::min(z_min, q.z());
      z_max = std::max(z_max, q.z());
      if(q.z() < 0.35) on_seam = on_seam && seam_distance(q) < 1.5 * h;
      else on_seam = on_seam && std::min(std::abs(q.x()), std::abs(q.x() - 2)) < 1.5 * h && std::abs(q.y()) < 0.8 + h;
    }
    seams += on_seam && z_min < 1.5 * h && z_max > 0.35 - 1.5 * h && z_max < 0.5 - 0.15 * (1 - std::sqrt(0.5)) + h;
  }
  EXPECT_EQ(seams, 4u);
  EXPECT_EQ(r.graph.curved_walls, 4u);
  // every surface matched one to one, labelled and cut along the layout: the faces (the
  // planes, the two ends, the two holes) and the fillets, which meet along the seams'
  // continuation with no node patch between them
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  expect_every_surface_matched(p, r, 0.99);
}

TEST(CreasesInLayout, KnuckleThatTurnsPastHalfATurnIsAFace)
{
  // make_sharp_parts.py hinge_plate: a plate 4 x 3 x 0.5 with a knuckle along its edge
  // y = 3, a cylinder of radius 0.6 about the plate's mid-plane, joined to the plate's top
  // and bottom by fillets of radius 0.25 (2.4 times as curved as the knuckle, too little
  // to tell a wall from a blend by curvature); every other edge sharp. The knuckle turns
  // about 290 degrees between its fillets, more than any blend between two faces: it is a
  // face, and the fillets join it to the plate.
  const cad::Part p = cad::load("hinge_plate");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_TRUE(cycles_close(r.layout));
  EXPECT_EQ(r.graph.curved_walls, 1u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), std::size_t(p.count(cad::FILLET)));
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  expect_every_surface_matched(p, r, 0.99);
  EXPECT_GE(labelled_score(p, r).blend_f1, 0.95);
}

TEST(CreasesInLayout, QuarterRoundCornersWithFilletsOfTheirOwnAreFaces)
{
  // make_sharp_parts.py small_rounded_rectangle_plate: a 3 x 2 plate, 0.5 thick, whose
  // outline has corners rounded by quarter cylinders of radius 0.6, tangent to its sides;
  // the top outline filleted (radius 0.12, five times as curved), the bottom sharp. A
  // quarter turn is a fillet's turn, but a fillet runs along its arcs: each corner is a
  // face of the outline, as the B-rep has it, and the fillets run around it.
  const cad::Part p = cad::load("small_rounded_rectangle_plate");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_TRUE(cycles_close(r.layout));
  EXPECT_EQ(r.graph.curved_walls, 4u);
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), p.count(cad::PLANE));
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  expect_every_surface_matched(p, r, 0.97);
}

TEST(CreasesInLayout, NoisyPartWithoutFilletsKeepsItsPlanes)
{
  // a plate with a chamfered top outline and no fillet, vertex noise of 5 % of an edge:
  // the noise is all the curvature there is, and no plane may split or get a fillet
  const cad::Part p = cad::load("chamfered_plate_noisy");
  const cad::Pipeline_run r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.graph.regions.size(), std::size_t(p.count(cad::PLANE)));
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 0u);
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 0u);
  const scoring::Partition_score s = labelled_score(p, r);
  EXPECT_GE(s.type_share, 0.99);
  EXPECT_EQ(s.matched, s.surfaces);
}

TEST(CreasesInLayout, PlaneBesideACreaseIsFlatUpToIt)
{
  // the curvatures of the sharp box, with and without its creases: a plane has k = 0
  Mesh m = cad::load("small_sharp_box").mesh;
  auto is_crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  ASSERT_GT(PL::detect_creases(m, is_crease), 0u);
  typedef PL::Principal_curvatures<K> Curvatures;
  std::vector<Curvatures> across(m.number_of_faces()), beside(m.number_of_faces());
  PL::estimate_face_principal_curvatures(m, boost::make_iterator_property_map(across.begin(), get(boost::face_index, m)));
  PL::estimate_face_principal_curvatures(m, boost::make_iterator_property_map(beside.begin(), get(boost::face_index, m)),
                                         CGAL::parameters::edge_is_feature_map(is_crease));
  double largest_across = 0, largest_beside = 0;
  for(std::size_t i = 0; i < across.size(); ++i)
  {
    largest_across = (std::max)(largest_across, std::abs(CGAL::to_double(across[i].k_max)));
    largest_beside = (std::max)(largest_beside, std::abs(CGAL::to_double(beside[i].k_max)));
  }
  const double h = scoring::mean_edge_length(m);
  EXPECT_GT(largest_across * h, 0.1); // the tensor across a crease sees it
  EXPECT_LT(largest_beside * h, 1e-6); // beside it, every face is flat
}

TEST(CreasesInLayout, CylinderBesideACreaseKeepsItsCurvature)
{
  // a closed cylinder of radius 1: its side meets its flat caps at sharp rims
  const int around = 64, rings = 20;
  const double r = 1, height = 2;
  Mesh m;
  std::vector<std::vector<Mesh::Vertex_index>> ring(rings + 1);
  for(int j = 0; j <= rings; ++j)
    for(int i = 0; i < around; ++i)
    {
      const double a = 2 * M_PI * i / around;
      ring[j].push_back(m.add_vertex(K::Point_3(r * std::cos(a), r * std::sin(a), height * j / rings)));
    }
  for(int j = 0; j < rings; ++j)
    for(int i = 0; i < around; ++i)
    {
      const int k = (i + 1) % around;
      m.add_face(ring[j][i], ring[j][k], ring[j + 1][k]);
      m.add_face(ring[j][i], ring[j + 1][k], ring[j + 1][i]);
    }
  const auto bottom = m.add_vertex(K::Point_3(0, 0, 0)), top = m.add_vertex(K::Point_3(0, 0, height));
  for(int i = 0; i < around; ++i)
  {
    const int k = (i + 1) % around;
    m.add_face(bottom, ring[0][k], ring[0][i]);
    m.add_face(top, ring[rings][i], ring[rings][k]);
  }
  ASSERT_TRUE(CGAL::is_closed(m));
  auto is_crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  EXPECT_EQ(PL::detect_creases(m, is_crease), std::size_t(2 * around)); // the two rims
  typedef PL::Principal_curvatures<K> Curvatures;
  std::vector<Curvatures> beside(m.number_of_faces());
  PL::estimate_face_principal_curvatures(m, boost::make_iterator_property_map(beside.begin(), get(boost::face_index, m)),
                                         CGAL::parameters::edge_is_feature_map(is_crease));
  // every face of the side, those at the rims too, has k_max = 1/r within 10 %
  for(face_descriptor f : m.faces())
  {
    if(std::size_t(f) >= std::size_t(2 * around * rings)) break; // the caps come last
    EXPECT_NEAR(std::abs(CGAL::to_double(beside[std::size_t(f)].k_max)), 1 / r, 0.1 / r) << "face " << std::size_t(f);
  }
}

TEST(CreasesInLayout, GivenCreasesReplaceTheDetectedOnes)
{
  Mesh m = cad::load("small_sharp_box").mesh;
  // none given: the pipeline of a part without creases (its edges become fillets)
  auto none = m.add_property_map<Mesh::Edge_index, bool>("e:none", false).first;
  const cad::Pipeline_run without = cad::layout_of(m, CGAL::parameters::edge_is_feature_map(none));
  EXPECT_EQ(without.graph.number_of_creases(), 0u);
  EXPECT_GT(without.cells(PL::Cell_type::FILLET), 0u);
  // the detected ones, given: the same graph as detecting them
  auto detected = m.add_property_map<Mesh::Edge_index, bool>("e:detected", false).first;
  PL::detect_creases(m, detected);
  const cad::Pipeline_run given = cad::feature_graph_of(m, CGAL::parameters::edge_is_feature_map(detected));
  const cad::Pipeline_run found = cad::feature_graph_of(m);
  EXPECT_EQ(given.region, found.region);
  EXPECT_EQ(given.graph.number_of_creases(), 12u);
  // and an angle of 180 degrees finds none
  EXPECT_EQ(cad::feature_graph_of(m, CGAL::parameters::sharpness_angle(180)).graph.number_of_creases(), 0u);
}

TEST(CreasesInLayout, FacesJoinedByABlendOneEdgeLongKeepTheirCreaseBoundaries)
{
  // A box with filleted vertical edges and sharp top and bottom outlines, its creases
  // given but for one mesh edge in the middle of a top edge: the graph has a feature edge
  // one mesh edge long there, whose two nodes lie an edge apart, and the top face is
  // bounded otherwise by one crease edge running round it from one node to the other.
  // The top face keeps its face patch: the crease bounds it, not the short fillet's ends.
  cad::Part p = cad::load("box_vertical_fillets");
  Mesh& m = p.mesh;
  auto crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  ASSERT_GT(PL::detect_creases(m, crease), 0u);
  // the crease edge nearest to the middle of the top edge along x at the least y
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
  const K::Point_3 middle(0.5 * (box.xmin() + box.xmax()), box.ymin(), box.zmax());
  Mesh::Edge_index gap;
  double nearest = std::numeric_limits<double>::infinity();
  for(Mesh::Edge_index e : m.edges())
  {
    const double d = CGAL::squared_distance(CGAL::midpoint(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))), middle);
    if(crease[e] && d < nearest) { nearest = d; gap = e; }
  }
  ASSERT_LT(nearest, 0.01 * CGAL::square(box.xmax() - box.xmin()));
  crease[gap] = false;
  const cad::Pipeline_run r = cad::layout_of(m, CGAL::parameters::edge_is_feature_map(crease));
  EXPECT_EQ(r.graph.regions.size(), p.count(cad::PLANE));
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), p.count(cad::PLANE));
  EXPECT_TRUE(cycles_close(r.layout));
  const scoring::Partition_score s = labelled_score(p, r);
  EXPECT_GE(s.type_share, 0.99);
  EXPECT_EQ(s.matched, s.surfaces);
}

class NoCreaseInTheGraph : public ::testing::TestWithParam<const char*> {};

// Parts whose every edge is filleted, clean and noisy: the graph has no crease.
TEST_P(NoCreaseInTheGraph, WhereEveryEdgeIsFilleted)
{
  EXPECT_EQ(cad::feature_graph_of(cad::load(GetParam()).mesh).graph.number_of_creases(), 0u);
}
INSTANTIATE_TEST_SUITE_P(Parts, NoCreaseInTheGraph,
                         ::testing::Values("demo_box", "small_bracket", "mixed_radii_box", "small_box_noisy", "small_slot_noisy",
                                           "fine_noisy_box"),
                         test_names::By_parameter());

} // namespace
