// The feature graph (initial regions, two-stage growing, nodes and edges) against the
// B-rep ground truth of the shipped CAD parts, its invariants, and its documented rules
// on synthetic cases.

#include "analytic_surfaces.h"
#include "cad_parts.h"
#include "pipeline_run.h"

#include <CGAL/Surface_mesh_patch_layout/extract_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/detect_creases.h>
#include <CGAL/Surface_mesh_patch_layout/initial_regions.h>
#include <CGAL/Surface_mesh_patch_layout/internal/curved_walls.h>
#include <CGAL/Surface_mesh_patch_layout/region_growing.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/generators.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
using cad::Mesh;
typedef cad::K K;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef PL::Feature_graph<Mesh> Graph;
typedef PL::Principal_curvatures<K> Curvatures;

namespace {

typedef cad::Pipeline_run Result;

// Every face in exactly one region, regions connected, edges separating their regions
// and running from node to node, nodes where three regions meet or on the border,
// boundary cycles closed.
void expect_invariants(const Mesh& m, const Result& r)
{
  const Graph& g = r.graph;
  for(face_descriptor f : m.faces()) ASSERT_LT(r.region[f], g.regions.size());

  // connected regions: one flood fill per region reaches all its faces
  std::vector<char> seen(m.number_of_faces(), 0);
  std::vector<std::size_t> fills(g.regions.size(), 0);
  for(face_descriptor f : m.faces())
  {
    if(seen[f]) continue;
    ++fills[r.region[f]];
    std::vector<face_descriptor> stack(1, f);
    seen[f] = 1;
    while(!stack.empty())
    {
      const face_descriptor x = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(m.halfedge(x), m))
      {
        const face_descriptor y = m.face(m.opposite(h));
        if(y != Mesh::null_face() && !seen[y] && r.region[y] == r.region[x]) { seen[y] = 1; stack.push_back(y); }
      }
    }
  }
  for(std::size_t i = 0; i < fills.size(); ++i) EXPECT_EQ(fills[i], 1u) << "region " << i << " is not connected";

  for(std::size_t e = 0; e < g.edges.size(); ++e)
  {
    const Graph::Edge& edge = g.edges[e];
    ASSERT_FALSE(edge.halfedges.empty());
    for(std::size_t k = 0; k < edge.halfedges.size(); ++k)
    {
      const halfedge_descriptor h = edge.halfedges[k];
      ASSERT_EQ(r.region[m.face(h)], edge.left_region);
      const face_descriptor o = m.face(m.opposite(h));
      if(edge.is_border()) ASSERT_EQ(o, Mesh::null_face());
      else { ASSERT_NE(o, Mesh::null_face()); ASSERT_EQ(r.region[o], edge.right_region); }
      if(k > 0) ASSERT_EQ(m.source(h), m.target(edge.halfedges[k - 1]));
    }
    if(edge.is_closed())
      EXPECT_EQ(m.target(edge.halfedges.back()), m.source(edge.halfedges.front()));
    else
    {
      EXPECT_EQ(g.nodes[edge.source_node].vertex, m.source(edge.halfedges.front()));
      EXPECT_EQ(g.nodes[edge.target_node].vertex, m.target(edge.halfedges.back()));
    }
  }
  for(const Graph::Node& n : g.nodes)
    EXPECT_TRUE(n.regions.size() >= 3 || n.on_border) << "node with " << n.regions.size() << " regions";

  for(std::size_t i = 0; i < g.regions.size(); ++i)
  {
    for(const auto& cycle : g.regions[i].boundary_cycles)
    {
      ASSERT_FALSE(cycle.empty());
      auto first_vertex = [&](const Graph::Edge_use& u) {
        const Graph::Edge& e = g.edges[u.edge];
        return u.reversed ? m.target(e.halfedges.back()) : m.source(e.halfedges.front());
      };
      auto last_vertex = [&](const Graph::Edge_use& u) {
        const Graph::Edge& e = g.edges[u.edge];
        return u.reversed ? m.source(e.halfedges.front()) : m.target(e.halfedges.back());
      };
      for(std::size_t k = 0; k < cycle.size(); ++k)
      {
        const Graph::Edge& e = g.edges[cycle[k].edge];
        EXPECT_EQ(cycle[k].reversed ? e.right_region : e.left_region, i);
        EXPECT_EQ(last_vertex(cycle[k]), first_vertex(cycle[(k + 1) % cycle.size()]));
      }
    }
  }
}

// The B-rep plane each region stands for: the surface of most of its initial faces.
std::vector<int> plane_of_region(const cad::Part& p, const Graph& g)
{
  std::vector<int> plane(g.regions.size(), -1);
  for(std::size_t i = 0; i < g.regions.size(); ++i)
  {
    std::map<int, std::size_t> votes;
    for(face_descriptor f : g.regions[i].initial_faces) ++votes[p.surface[f]];
    std::size_t best = 0;
    for(const auto& v : votes) if(v.second > best) { best = v.second; plane[i] = v.first; }
  }
  return plane;
}

// Checks the graph against the B-rep: one region per plane, one feature edge per fillet
// between the regions of the two planes it joins, one node per node blend, on it.
void expect_matches_brep(const cad::Part& p, const Result& r)
{
  const Graph& g = r.graph;
  EXPECT_EQ(g.regions.size(), p.count(cad::PLANE));
  EXPECT_EQ(g.number_of_feature_edges(), p.count(cad::FILLET));
  EXPECT_EQ(g.nodes.size(), p.count(cad::NODE_BLEND));

  const std::vector<int> plane = plane_of_region(p, g);
  const std::map<int, int> cls = p.class_of_surface();
  std::set<int> planes(plane.begin(), plane.end());
  EXPECT_EQ(planes.size(), g.regions.size()) << "two regions stand for the same plane";
  for(std::size_t i = 0; i < plane.size(); ++i) EXPECT_EQ(cls.at(plane[i]), int(cad::PLANE));

  // planes each fillet touches, from the mesh adjacency of the ground truth
  std::map<int, std::set<int>> fillet_planes;
  for(halfedge_descriptor h : p.mesh.halfedges())
  {
    const face_descriptor a = p.mesh.face(h), b = p.mesh.face(p.mesh.opposite(h));
    if(a == Mesh::null_face() || b == Mesh::null_face()) continue;
    if(p.brep_class[a] == cad::FILLET && p.brep_class[b] == cad::PLANE) fillet_planes[p.surface[a]].insert(p.surface[b]);
  }
  std::set<std::pair<int, int>> edge_planes;
  for(const Graph::Edge& e : g.edges)
    if(!e.is_border())
      edge_planes.insert(std::minmax(plane[e.left_region], plane[e.right_region]));
  for(const auto& fp : fillet_planes)
  {
    ASSERT_EQ(fp.second.size(), 2u) << "fillet " << fp.first;
    const std::pair<int, int> key = std::minmax(*fp.second.begin(), *fp.second.rbegin());
    EXPECT_TRUE(edge_planes.count(key)) << "no feature edge for fillet " << fp.first;
  }
  // each node near a node blend (within three mean edge lengths of one of its faces),
  // and no two nodes nearest to the same blend
  double h = 0;
  for(auto e : p.mesh.edges()) h += std::sqrt(CGAL::squared_distance(p.mesh.point(p.mesh.source(p.mesh.halfedge(e))),
                                                                   p.mesh.point(p.mesh.target(p.mesh.halfedge(e)))));
  h /= double(p.mesh.number_of_edges());
  std::set<int> blends_with_node;
  for(const Graph::Node& n : g.nodes)
  {
    double best = std::numeric_limits<double>::infinity();
    int nearest = -1;
    for(face_descriptor f : p.mesh.faces())
    {
      if(p.brep_class[f] != cad::NODE_BLEND) continue;
      for(vertex_descriptor v : vertices_around_face(p.mesh.halfedge(f), p.mesh))
      {
        const double d = std::sqrt(CGAL::squared_distance(p.mesh.point(v), p.mesh.point(n.vertex)));
        if(d < best) { best = d; nearest = p.surface[f]; }
      }
    }
    EXPECT_LT(best, 3 * h) << "node " << n.vertex << " is not near a node blend";
    EXPECT_TRUE(blends_with_node.insert(nearest).second) << "two nodes at node blend " << nearest;
  }
  EXPECT_EQ(blends_with_node.size(), p.count(cad::NODE_BLEND));
}

} // namespace

class FeatureGraphOnPart : public ::testing::TestWithParam<const char*> {};

TEST_P(FeatureGraphOnPart, MatchesBrepWithDefaults)
{
  const cad::Part p = cad::load(GetParam());
  const Result r = cad::feature_graph_of(p.mesh);
  expect_invariants(p.mesh, r);
  expect_matches_brep(p, r);
}

// The parts can be replaced at compile time, e.g. to run the same checks on other data.
#ifndef SMPL_FEATURE_GRAPH_PARTS
#define SMPL_FEATURE_GRAPH_PARTS "small_box", "small_box_noisy", "small_bracket", "small_slot", "small_tapered", "demo_box"
#endif
INSTANTIATE_TEST_SUITE_P(Parts, FeatureGraphOnPart, ::testing::Values(SMPL_FEATURE_GRAPH_PARTS), test_names::By_parameter());

TEST(FeatureGraph, OpenTrayHasOneRegionPerPlaneAndBorderEdges)
{
  // The blends cut open by the border have no defined answer. What we decide: every
  // remaining plane is one region, every uncut fillet a feature edge, and a cut-open
  // blend is either split between its planes' regions or (where the cut leaves a
  // boundary between two regions) an edge that ends on a border node.
  const cad::Part p = cad::load("small_tray");
  const Result r = cad::feature_graph_of(p.mesh);
  expect_invariants(p.mesh, r);
  EXPECT_EQ(r.graph.regions.size(), p.count(cad::PLANE));
  EXPECT_GE(r.graph.number_of_feature_edges(), p.count(cad::FILLET));
  EXPECT_LE(r.graph.number_of_feature_edges(), p.count(cad::FILLET) + p.count(cad::CUT_OPEN));
  std::size_t border_edges = 0, border_nodes = 0;
  for(const auto& e : r.graph.edges) border_edges += e.is_border();
  for(const auto& n : r.graph.nodes) border_nodes += n.on_border;
  EXPECT_GT(border_edges, 0u);
  EXPECT_GT(border_nodes, 0u);
  for(const auto& n : r.graph.nodes)
    if(!n.on_border) EXPECT_GE(n.regions.size(), 3u);
}

TEST(FeatureGraph, CurvedWallOfAHoleIsARegionOfItsOwn)
{
  // holed_plate: a plate 4 x 3 x 0.8 with a hole of radius 0.6 through its centre (axis
  // x = 2, y = 1.5), fillets of radius 0.15. The hole's wall (curvature 1/0.6, a quarter
  // of the fillets') is a face of the part: an initial region of its own, besides the six
  // planes, and the rims are feature edges around it.
  const cad::Part p = cad::load("holed_plate");
  // the B-rep wall: the surface whose faces lie at the hole's radius, between the rims
  std::map<int, double> area_at_radius;
  auto radius_of = [&](face_descriptor f) {
    const K::Point_3 c = CGAL::centroid(p.mesh.point(p.mesh.source(p.mesh.halfedge(f))), p.mesh.point(p.mesh.target(p.mesh.halfedge(f))),
                                        p.mesh.point(p.mesh.target(p.mesh.next(p.mesh.halfedge(f)))));
    return std::hypot(c.x() - 2, c.y() - 1.5);
  };
  for(face_descriptor f : p.mesh.faces())
    if(std::abs(radius_of(f) - 0.6) < 0.01) area_at_radius[p.surface[f]] += CGAL::Polygon_mesh_processing::face_area(f, p.mesh);
  int wall = -1;
  for(const auto& sa : area_at_radius) if(wall < 0 || sa.second > area_at_radius[wall]) wall = sa.first;
  ASSERT_GE(wall, 0);

  const Result r = cad::feature_graph_of(p.mesh);
  expect_invariants(p.mesh, r);
  ASSERT_EQ(r.graph.regions.size(), p.count(cad::PLANE) + 1);
  // the wall's region: the one whose initial faces lie on the wall
  double wall_area = 0;
  std::map<std::size_t, double> initial_on_wall; // region -> area of its initial faces on the wall
  for(face_descriptor f : p.mesh.faces())
    if(p.surface[f] == wall) wall_area += CGAL::Polygon_mesh_processing::face_area(f, p.mesh);
  std::size_t wall_region = PL::no_region;
  for(std::size_t k = 0; k < r.graph.regions.size(); ++k)
  {
    double on = 0, off = 0;
    for(face_descriptor f : r.graph.regions[k].initial_faces)
      (p.surface[f] == wall ? on : off) += CGAL::Polygon_mesh_processing::face_area(f, p.mesh);
    if(on > off) { EXPECT_EQ(wall_region, PL::no_region) << "two regions on the wall"; wall_region = k; initial_on_wall[k] = on; }
    else EXPECT_LT(on, 0.01 * wall_area) << "a plane's region reaches into the wall";
  }
  ASSERT_NE(wall_region, PL::no_region);
  EXPECT_GT(initial_on_wall[wall_region], 0.8 * wall_area);
  // its two rims: closed feature edges without nodes, at the wall's ends
  std::size_t rims = 0;
  for(const auto& e : r.graph.edges)
    if(e.left_region == wall_region || e.right_region == wall_region)
    {
      EXPECT_TRUE(e.is_closed());
      ++rims;
    }
  EXPECT_EQ(rims, 2u);

  // without the detection, the wall is grown into from the top and bottom faces
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const Graph off = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh)),
                                              CGAL::parameters::detect_curved_walls(false));
  EXPECT_EQ(off.regions.size(), p.count(cad::PLANE));
}

TEST(FeatureGraph, StripTurnIsTheAngleItsNormalsSweepAboutTheAxis)
{
  // unit normals of a cylinder about `axis` over an arc of `degrees`, equal areas; and of a
  // torus quarter (a fillet round a hole's rim: from the hole's wall to the plate's top)
  namespace I = PL::internal;
  const I::Vec3 axis = I::normalized(I::Vec3(1, 2, 3)), u = I::normalized(I::cross(axis, I::Vec3(0, 0, 1))), v = I::cross(axis, u);
  auto strip_turn_deg = [&](double degrees, bool torus) {
    std::vector<I::Vec3f> normal;
    std::vector<float> area;
    std::vector<std::size_t> members;
    for(int i = 0; i < 360; ++i)
      for(int j = 0; j < (torus ? 10 : 1); ++j)
      {
        const double t = (i + 0.5) / 360 * degrees * M_PI / 180, up = torus ? (j + 0.5) / 10 * M_PI / 2 : 0;
        const I::Vec3 n = (u * std::cos(t) + v * std::sin(t)) * std::cos(up) + axis * std::sin(up);
        members.push_back(normal.size());
        normal.push_back(I::Vec3f(n));
        area.push_back(1.f);
      }
    return I::strip_turn(members, normal, area) * 180 / M_PI;
  };
  // between the 1st and the 99th percentile: 98 % of the arc
  EXPECT_NEAR(strip_turn_deg(90, false), 0.98 * 90, 0.5);
  EXPECT_NEAR(strip_turn_deg(200, false), 0.98 * 200, 0.5);
  EXPECT_NEAR(strip_turn_deg(360, false), 0.98 * 360, 1);
  // a half turn (a full round between parallel faces) is not past half a turn and the
  // margin; 200 degrees is
  EXPECT_LT(strip_turn_deg(180, false) * M_PI / 180, M_PI + I::wall_past_half_turn_margin);
  EXPECT_GT(strip_turn_deg(200, false) * M_PI / 180, M_PI + I::wall_past_half_turn_margin);
  // a torus is no cylinder: its normals leave the plane across any axis
  EXPECT_EQ(strip_turn_deg(360, true), 0.);
}

TEST(FeatureGraph, ScaleInvariant)
{
  for(const char* name : {"small_box", "small_bracket"})
  {
    const cad::Part p = cad::load(name);
    const Result ref = cad::feature_graph_of(p.mesh);
    for(double s : {1000., 0.001})
    {
      Mesh scaled = p.mesh;
      for(vertex_descriptor v : scaled.vertices())
        scaled.point(v) = CGAL::ORIGIN + (scaled.point(v) - CGAL::ORIGIN) * s;
      const Result r = cad::feature_graph_of(scaled);
      EXPECT_EQ(r.graph.regions.size(), ref.graph.regions.size()) << name << " x" << s;
      EXPECT_EQ(r.graph.edges.size(), ref.graph.edges.size()) << name << " x" << s;
      EXPECT_EQ(r.graph.nodes.size(), ref.graph.nodes.size()) << name << " x" << s;
      EXPECT_NEAR(r.graph.flatness_threshold * s, ref.graph.flatness_threshold, 1e-6 * ref.graph.flatness_threshold);
      std::size_t same = 0;
      for(std::size_t i = 0; i < r.region.size(); ++i) same += (r.region[i] == ref.region[i]);
      EXPECT_GE(double(same), 0.999 * double(r.region.size())) << name << " x" << s;
    }
  }
}

// The stages keep the curvatures they read in single precision: the same curvatures
// stored in single precision give the same regions and graph as stored in double.
TEST(FeatureGraph, SinglePrecisionCurvatureMapChangesNoResult)
{
  for(const char* name : {"small_box", "small_sharp_box", "holed_plate"})
  {
    const cad::Part p = cad::load(name);
    const Mesh& m = p.mesh;
    const auto fim = get(boost::face_index, m);
    std::vector<PL::Principal_curvatures<K>> doubles(m.number_of_faces());
    const auto in_double = boost::make_iterator_property_map(doubles.begin(), fim);
    PL::estimate_face_principal_curvatures(m, in_double);
    const PL::Single_precision_curvature_map<K, decltype(fim)> in_single(m.number_of_faces(), fim);
    PL::estimate_face_principal_curvatures(m, in_single);
    for(face_descriptor f : m.faces())
    {
      const PL::Principal_curvatures<K> c = get(in_single, f), d = doubles[f.idx()];
      ASSERT_NEAR(c.k_max, d.k_max, 1e-6 * std::abs(d.k_max) + 1e-30) << name;
      ASSERT_NEAR(c.k_min, d.k_min, 1e-6 * std::abs(d.k_max) + 1e-30) << name;
      ASSERT_NEAR(CGAL::to_double(c.d_min * d.d_min), 1., 1e-6) << name;
    }
    std::vector<std::size_t> r_double(m.number_of_faces()), r_single(m.number_of_faces());
    const Graph g_double = PL::compute_feature_graph(m, boost::make_iterator_property_map(r_double.begin(), fim),
                                                     CGAL::parameters::face_curvature_map(in_double));
    const Graph g_single = PL::compute_feature_graph(m, boost::make_iterator_property_map(r_single.begin(), fim),
                                                     CGAL::parameters::face_curvature_map(in_single));
    EXPECT_EQ(r_single, r_double) << name;
    EXPECT_EQ(g_single.edges.size(), g_double.edges.size()) << name;
    EXPECT_EQ(g_single.nodes.size(), g_double.nodes.size()) << name;
  }
}

TEST(FeatureGraph, RobustToAddedNoise)
{
  // Gaussian vertex noise of 2% of the fillet radius on top of the shipped noisy box.
  cad::Part p = cad::load("small_bracket");
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.02 * 0.25);
  for(vertex_descriptor v : p.mesh.vertices())
    p.mesh.point(v) = p.mesh.point(v) + K::Vector_3(noise(rng), noise(rng), noise(rng));
  const Result r = cad::feature_graph_of(p.mesh);
  expect_invariants(p.mesh, r);
  expect_matches_brep(p, r);
}

namespace {

// A flat strip of `n` x 1 squares along x (two triangles each), with the curvature of
// each face given by `curvature(column)`.
struct Strip
{
  Mesh mesh;
  std::vector<PL::Principal_curvatures<K>> curv;
  std::vector<std::size_t> column; // of each face
};

template <class Curvature>
Strip make_strip(std::size_t n, const Curvature& curvature)
{
  Strip s;
  CGAL::make_grid(n, 1, s.mesh, [](std::size_t i, std::size_t j) { return K::Point_3(double(i), double(j), 0); }, true);
  for(face_descriptor f : s.mesh.faces())
  {
    double x = 0;
    for(vertex_descriptor v : vertices_around_face(s.mesh.halfedge(f), s.mesh)) x += s.mesh.point(v).x() / 3;
    s.column.push_back(std::size_t(x));
    s.curv.push_back(curvature(std::size_t(x)));
  }
  return s;
}

PL::Principal_curvatures<K> frame(double k_max, double k_min)
{
  PL::Principal_curvatures<K> c;
  c.k_max = k_max; c.k_min = k_min; c.d_max = K::Vector_3(1, 0, 0); c.d_min = K::Vector_3(0, 1, 0);
  return c;
}

std::vector<std::size_t> regions_of(const Strip& s, double tau, double t)
{
  std::vector<std::size_t> region(s.mesh.number_of_faces());
  auto fcm = boost::make_iterator_property_map(s.curv.begin(), get(boost::face_index, s.mesh));
  auto map = boost::make_iterator_property_map(region.begin(), get(boost::face_index, s.mesh));
  PL::compute_feature_graph(s.mesh, map, CGAL::parameters::face_curvature_map(fcm).flatness_threshold(tau)
                                           .stability_threshold(t).minimum_region_area(0.5));
  return region;
}

// A plane meshed as a grid of unit cells, but for a block of `columns` x `rows` cells 0.1
// wide (the columns and rows through it are as fine across): its faces are flat, and so
// are the two coarse columns at the left end; every other face is curved (k_max = 1). The
// block is a flat component of far less area than four squared mean edge lengths.
struct Graded_grid
{
  Mesh mesh;
  std::vector<Curvatures> curv;
  std::vector<bool> in_block, in_left; // of each face
};

Graded_grid graded_grid(std::size_t columns, std::size_t rows)
{
  auto spacing = [](std::size_t fine) {
    std::vector<double> c = {0, 1, 2, 3};
    for(std::size_t k = 1; k <= fine; ++k) c.push_back(3 + 0.1 * double(k));
    for(int k = 1; k <= 3; ++k) c.push_back(c.back() + 1);
    return c;
  };
  const std::vector<double> x = spacing(columns), y = spacing(rows);
  Graded_grid g;
  CGAL::make_grid(x.size() - 1, y.size() - 1, g.mesh, [&](std::size_t i, std::size_t j) { return K::Point_3(x[i], y[j], 0); },
                  true);
  const double block_x = 3 + 0.1 * double(columns), block_y = 3 + 0.1 * double(rows);
  for(face_descriptor f : g.mesh.faces())
  {
    K::Vector_3 c(0, 0, 0);
    for(vertex_descriptor v : vertices_around_face(g.mesh.halfedge(f), g.mesh)) c = c + (g.mesh.point(v) - CGAL::ORIGIN) / 3;
    const bool block = c.x() > 3 && c.x() < block_x && c.y() > 3 && c.y() < block_y, left = c.x() < 2;
    g.in_block.push_back(block);
    g.in_left.push_back(left);
    g.curv.push_back(frame(block || left ? 0 : 1, 0));
  }
  return g;
}

template <class NamedParameters>
std::vector<std::size_t> initial_regions_of(const Graded_grid& g, const NamedParameters& np, std::size_t& count)
{
  std::vector<std::size_t> region(g.mesh.number_of_faces());
  auto fcm = boost::make_iterator_property_map(g.curv.begin(), get(boost::face_index, g.mesh));
  count = PL::detect_initial_regions(g.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, g.mesh)),
                                     np.face_curvature_map(fcm).flatness_threshold(0.5));
  return region;
}

} // namespace

TEST(InitialRegions, FlatComponentOfSmallFacesIsKeptByItsFaceCount)
{
  // a mesh graded towards a small feature: the block of 5 x 3 fine cells (30 triangles,
  // area 0.15) is far below 4 h^2 but has more than 10 faces
  const Graded_grid g = graded_grid(5, 3);
  const double h = PL::internal::mean_edge_length(g.mesh, get(CGAL::vertex_point, g.mesh));
  ASSERT_LT(0.15, 0.1 * 4 * h * h) << "the premise: the block is far smaller than the default area";
  std::size_t count = 0;
  const std::vector<std::size_t> r = initial_regions_of(g, CGAL::parameters::default_values(), count);
  EXPECT_EQ(count, 2u);
  std::set<std::size_t> block, left;
  for(std::size_t i = 0; i < r.size(); ++i)
  {
    if(g.in_block[i]) block.insert(r[i]);
    if(g.in_left[i]) left.insert(r[i]);
    if(!g.in_block[i] && !g.in_left[i]) { EXPECT_EQ(r[i], PL::no_region); }
  }
  ASSERT_EQ(block.size(), 1u);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_NE(*block.begin(), PL::no_region);
  EXPECT_NE(*block.begin(), *left.begin());
  // a minimum_region_area given is an area only: the block is below it
  const std::vector<std::size_t> given = initial_regions_of(g, CGAL::parameters::minimum_region_area(4 * h * h), count);
  EXPECT_EQ(count, 1u);
  for(std::size_t i = 0; i < given.size(); ++i)
    if(g.in_block[i]) { EXPECT_EQ(given[i], PL::no_region); }
}

TEST(InitialRegions, FlatComponentOfFewSmallFacesIsNoise)
{
  // 2 x 2 fine cells: 8 triangles, fewer than 10, and of little area
  const Graded_grid g = graded_grid(2, 2);
  std::size_t count = 0;
  const std::vector<std::size_t> r = initial_regions_of(g, CGAL::parameters::default_values(), count);
  EXPECT_EQ(count, 1u);
  for(std::size_t i = 0; i < r.size(); ++i)
  {
    if(g.in_block[i]) { EXPECT_EQ(r[i], PL::no_region); }
    if(g.in_left[i]) { EXPECT_EQ(r[i], 0u); }
  }
}

TEST(RegionGrowing, StableStageSplitsAtTheRidgeOfKmax)
{
  // flat | stable faces whose |k_max| peaks at column 7 | flat: the two regions meet there
  const Strip s = make_strip(12, [](std::size_t c) {
    if(c == 0 || c == 11) return frame(0, 0);
    return frame(3 - std::abs(double(c) - 7) * 0.5, 0); // anisotropy >= t everywhere
  });
  const std::vector<std::size_t> r = regions_of(s, 0.25, 0.3);
  const std::size_t left = r[0];
  for(std::size_t i = 0; i < r.size(); ++i)
  {
    if(s.column[i] < 7) EXPECT_EQ(r[i], left) << "column " << s.column[i];
    if(s.column[i] > 7) EXPECT_NE(r[i], left) << "column " << s.column[i];
  }
}

TEST(RegionGrowing, UnstableStageSplitsAtTheRidgeOfGaussianCurvature)
{
  // flat | unstable faces (k_max = k_min) whose |K_G| peaks at column 3 | flat
  const Strip s = make_strip(12, [](std::size_t c) {
    if(c == 0 || c == 11) return frame(0, 0);
    const double k = 2 - std::abs(double(c) - 3) * 0.25;
    return frame(k, k);
  });
  const std::vector<std::size_t> r = regions_of(s, 0.2, 1.0);
  for(std::size_t i = 0; i < r.size(); ++i)
  {
    if(s.column[i] < 3) EXPECT_EQ(r[i], r[0]);
    if(s.column[i] > 3) EXPECT_NE(r[i], r[0]);
  }
}

TEST(RegionGrowing, StableFacesBehindUnstableOnesAreReached)
{
  // flat | unstable | stable: the stable faces are reached only through unstable ones
  const Strip s = make_strip(9, [](std::size_t c) {
    if(c < 3) return frame(0, 0);
    if(c < 6) return frame(2, 2);
    return frame(3, 0);
  });
  const std::vector<std::size_t> r = regions_of(s, 0.5, 1.0);
  for(std::size_t x : r) EXPECT_EQ(x, 0u);
}

TEST(RegionGrowing, ComponentWithoutFlatFaceIsOneRegion)
{
  // a box part and, beside it, a sphere: the sphere has no flat face
  cad::Part p = cad::load("small_box");
  Mesh sphere = analytic::Sphere().mesh(2000);
  for(vertex_descriptor v : sphere.vertices()) sphere.point(v) = sphere.point(v) + K::Vector_3(10, 0, 0);
  p.mesh.join(sphere);
  const Result r = cad::feature_graph_of(p.mesh);
  expect_invariants(p.mesh, r);
  ASSERT_EQ(r.graph.regions.size(), 7u);
  EXPECT_TRUE(r.graph.regions[6].initial_faces.empty());
  for(face_descriptor f : p.mesh.faces())
    if(std::size_t(f) >= p.brep_class.size()) EXPECT_EQ(r.region[f], 6u);
}

TEST(RegionGrowing, NoFlatFaceAtAllGivesOneRegionPerComponent)
{
  const Mesh torus = analytic::Torus().mesh(5000);
  const Result r = cad::feature_graph_of(torus);
  EXPECT_EQ(r.graph.regions.size(), 1u);
  EXPECT_TRUE(r.graph.nodes.empty());
  EXPECT_TRUE(r.graph.edges.empty());
}

TEST(FeatureGraph, UserPartitionWithLoopsAndBorders)
{
  // An open cylinder cut by a plane z = 2: two regions, one closed feature edge between
  // them and two closed border edges; each region has two boundary cycles.
  const Mesh m = analytic::Cylinder().mesh(4000);
  std::vector<std::size_t> region(m.number_of_faces());
  for(face_descriptor f : m.faces())
    region[f] = CGAL::centroid(m.point(m.source(m.halfedge(f))), m.point(m.target(m.halfedge(f))),
                               m.point(m.target(m.next(m.halfedge(f))))).z() < 2 ? 0 : 1;
  const Graph g = PL::extract_feature_graph_from_partition(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m)));
  Result r{g, region};
  expect_invariants(m, r);
  EXPECT_TRUE(g.nodes.empty());
  ASSERT_EQ(g.edges.size(), 3u);
  EXPECT_EQ(g.number_of_feature_edges(), 1u);
  for(const auto& e : g.edges) EXPECT_TRUE(e.is_closed());
  EXPECT_EQ(g.regions[0].boundary_cycles.size(), 2u);
  EXPECT_EQ(g.regions[1].boundary_cycles.size(), 2u);
}

TEST(FeatureGraph, UserPartitionOfAGridIntoQuadrants)
{
  // 4 x 4 grid split into quadrants: one interior node where four regions meet, four
  // border nodes, four feature edges, four border edges.
  Mesh m;
  CGAL::make_grid(4, 4, m, [](std::size_t i, std::size_t j) { return K::Point_3(double(i), double(j), 0); }, true);
  std::vector<std::size_t> region(m.number_of_faces());
  for(face_descriptor f : m.faces())
  {
    K::Point_3 c = CGAL::centroid(m.point(m.source(m.halfedge(f))), m.point(m.target(m.halfedge(f))),
                                  m.point(m.target(m.next(m.halfedge(f)))));
    region[f] = (c.x() < 2 ? 0 : 1) + (c.y() < 2 ? 0 : 2);
  }
  const Graph g = PL::extract_feature_graph_from_partition(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m)));
  Result r{g, region};
  expect_invariants(m, r);
  EXPECT_EQ(g.nodes.size(), 5u);
  EXPECT_EQ(g.number_of_feature_edges(), 4u);
  EXPECT_EQ(g.edges.size(), 8u);
  std::size_t inner = 0;
  for(const auto& n : g.nodes) if(!n.on_border) { ++inner; EXPECT_EQ(n.regions.size(), 4u); EXPECT_EQ(n.edges.size(), 4u); }
  EXPECT_EQ(inner, 1u);
}

TEST(FeatureGraph, PartitionMustCoverEveryFace)
{
  Mesh m;
  CGAL::make_grid(2, 2, m, [](std::size_t i, std::size_t j) { return K::Point_3(double(i), double(j), 0); }, true);
  std::vector<std::size_t> region(m.number_of_faces(), 0);
  region[3] = PL::no_region;
  EXPECT_THROW(PL::extract_feature_graph_from_partition(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m))),
               PL::Invalid_input);
}

// Thresholds outside their ranges are refused with a message that names the parameter,
// by every function that reads them; values inside are taken.
TEST(FeatureGraph, RefusesRegionParametersOutsideTheirRanges)
{
  namespace NP = CGAL::parameters;
  const cad::Part p = cad::load("small_box");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  auto rm = boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh));
  auto message = [](auto&& call) -> std::string {
    try { call(); }
    catch(const PL::Invalid_input& e) { return e.what(); }
    return "";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for(const double tau : {-1., 0., 1e9, nan})
  {
    EXPECT_NE(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::flatness_threshold(tau)); }).find("flatness_threshold"),
              std::string::npos) << tau;
    EXPECT_NE(message([&] { PL::detect_initial_regions(p.mesh, rm, NP::flatness_threshold(tau)); }).find("flatness_threshold"),
              std::string::npos) << tau;
  }
  for(const double t : {-1., 1e9, nan})
  {
    EXPECT_NE(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::stability_threshold(t)); }).find("stability_threshold"),
              std::string::npos) << t;
    EXPECT_NE(message([&] { PL::grow_regions(p.mesh, rm, NP::stability_threshold(t)); }).find("stability_threshold"),
              std::string::npos) << t;
  }
  EXPECT_NE(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::minimum_region_area(-1.)); }).find("minimum_region_area"),
            std::string::npos);
  EXPECT_NE(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::ball_radius(1e9)); }).find("ball_radius"),
            std::string::npos);
  // inside the ranges: a threshold a user would pick by hand (0.3 / r for the fillets of
  // radius 0.4), no instability, no minimum area
  EXPECT_EQ(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::flatness_threshold(0.75)); }), "");
  EXPECT_EQ(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::stability_threshold(0.)); }), "");
  EXPECT_EQ(message([&] { PL::compute_feature_graph(p.mesh, rm, NP::minimum_region_area(0.)); }), "");
}

// The former name still builds the same graph (deprecated, so that existing code keeps compiling).
TEST(FeatureGraph, FormerNameOfExtractFromPartitionGivesTheSameGraph)
{
  Mesh m;
  CGAL::make_grid(4, 4, m, [](std::size_t i, std::size_t j) { return K::Point_3(double(i), double(j), 0); }, true);
  std::vector<std::size_t> region(m.number_of_faces());
  for(auto f : m.faces()) region[f.idx()] = f.idx() < m.number_of_faces() / 2 ? 0 : 1;
  auto rm = boost::make_iterator_property_map(region.begin(), get(boost::face_index, m));
  const Graph now = PL::extract_feature_graph_from_partition(m, rm);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  const Graph before = PL::extract_feature_graph(m, rm);
#pragma GCC diagnostic pop
  ASSERT_EQ(now.regions.size(), 2u);
  EXPECT_EQ(before.regions.size(), now.regions.size());
  EXPECT_EQ(before.edges.size(), now.edges.size());
  EXPECT_EQ(before.nodes.size(), now.nodes.size());
  EXPECT_EQ(before.face_regions, now.face_regions);
}

#ifdef CGAL_LINKED_WITH_TBB
// The parallel passes of crease detection, face curvatures (cut along the creases) and
// the feature graph give the sequential results bit for bit, on parts with creases,
// curved walls and noise.
TEST(FeatureGraph, ParallelEqualsSequential)
{
  for(const char* name : {"chamfered_block_noisy", "small_slot", "small_rounded_rectangle_plate"})
  {
    SCOPED_TRACE(name);
    const cad::Part p = cad::load(name);
    const auto par = CGAL::parameters::concurrency_tag(CGAL::Parallel_tag());
    std::vector<bool> crease_seq(p.mesh.number_of_edges()), crease_par(p.mesh.number_of_edges());
    const auto eim = get(boost::edge_index, p.mesh);
    const std::size_t creases = PL::detect_creases(p.mesh, boost::make_iterator_property_map(crease_seq.begin(), eim));
    EXPECT_EQ(PL::detect_creases(p.mesh, boost::make_iterator_property_map(crease_par.begin(), eim), par), creases);
    EXPECT_EQ(crease_seq, crease_par);

    std::vector<Curvatures> seq(p.mesh.number_of_faces()), parallel(p.mesh.number_of_faces());
    const auto fim = get(boost::face_index, p.mesh);
    const auto crease_map = boost::make_iterator_property_map(crease_seq.begin(), eim);
    const double r = PL::estimate_face_principal_curvatures(p.mesh, boost::make_iterator_property_map(seq.begin(), fim),
                                                            CGAL::parameters::edge_is_feature_map(crease_map));
    EXPECT_EQ(PL::estimate_face_principal_curvatures(p.mesh, boost::make_iterator_property_map(parallel.begin(), fim),
                                                     par.edge_is_feature_map(crease_map)), r);
    for(std::size_t i = 0; i < seq.size(); ++i)
    {
      ASSERT_EQ(seq[i].k_max, parallel[i].k_max) << "face " << i;
      ASSERT_EQ(seq[i].k_min, parallel[i].k_min) << "face " << i;
      ASSERT_EQ(seq[i].d_max, parallel[i].d_max) << "face " << i;
    }

    std::vector<std::size_t> region_seq(p.mesh.number_of_faces()), region_par(p.mesh.number_of_faces());
    const Graph a = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region_seq.begin(), fim));
    const Graph b = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region_par.begin(), fim), par);
    EXPECT_GT(a.regions.size(), 1u);
    EXPECT_EQ(region_seq, region_par);
    EXPECT_EQ(a.face_regions, b.face_regions);
    EXPECT_EQ(a.creases, b.creases);
    EXPECT_EQ(a.edges.size(), b.edges.size());
    EXPECT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(a.flatness_threshold, b.flatness_threshold);
    EXPECT_EQ(a.stability_threshold, b.stability_threshold);
  }
}
#endif
