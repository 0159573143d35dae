// Bad input gets a documented exception with a message; valid but unusual input gets a
// valid layout (the invariants of layout_invariants.h), with the structure its geometry
// has where the geometry defines one.

#include "analytic_surfaces.h"
#include "brep_scoring.h"
#include "cad_parts.h"
#include "pipeline_run.h"
#include "layout_invariants.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/extract_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <string>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
using cad::Mesh;
typedef cad::K K;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;

namespace {

typedef cad::Pipeline_run Result;

// The message of the Invalid_input that running the pipeline on m throws ("" if none).
std::string invalid_input_message(const Mesh& m)
{
  try { cad::layout_of(m); }
  catch(const PL::Invalid_input& e) { return e.what(); }
  return "";
}

Mesh tetrahedron()
{
  Mesh m;
  const auto a = m.add_vertex(K::Point_3(0, 0, 0)), b = m.add_vertex(K::Point_3(1, 0, 0)),
             c = m.add_vertex(K::Point_3(0, 1, 0)), d = m.add_vertex(K::Point_3(0, 0, 1));
  m.add_face(a, c, b); m.add_face(a, b, d); m.add_face(a, d, c); m.add_face(b, c, d);
  return m;
}

void expect_counts(const Result& r, std::size_t regions, std::size_t edges, std::size_t nodes, const std::string& what)
{
  EXPECT_EQ(r.graph.regions.size(), regions) << what;
  EXPECT_EQ(r.graph.number_of_feature_edges(), edges) << what;
  EXPECT_EQ(r.graph.nodes.size(), nodes) << what;
}

} // namespace

// ---- bad input: a documented exception, with a message saying what is wrong ----------

TEST(BadInput, EmptyMesh)
{
  EXPECT_NE(invalid_input_message(Mesh()).find("no faces"), std::string::npos);
}

TEST(BadInput, RemovedElementsNotCollected)
{
  // a part with one face removed but no collect_garbage():
  // the indices of the remaining elements run past their count
  cad::Part p = cad::load("small_box");
  Mesh m = p.mesh;
  const Mesh::Face_index f = *m.faces().begin();
  CGAL::Euler::remove_face(m.halfedge(f), m);
  EXPECT_NE(invalid_input_message(m).find("collect_garbage"), std::string::npos);
  m.collect_garbage();
  EXPECT_EQ(invalid_input_message(m).find("collect_garbage"), std::string::npos);
}

TEST(BadInput, NotATriangleMesh)
{
  Mesh m;
  const auto a = m.add_vertex(K::Point_3(0, 0, 0)), b = m.add_vertex(K::Point_3(1, 0, 0)),
             c = m.add_vertex(K::Point_3(1, 1, 0)), d = m.add_vertex(K::Point_3(0, 1, 0));
  m.add_face(a, b, c, d);
  EXPECT_NE(invalid_input_message(m).find("not a triangle mesh"), std::string::npos);
}

TEST(BadInput, NonFiniteCoordinates)
{
  for(double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
  {
    Mesh m = tetrahedron();
    m.point(*m.vertices().begin()) = K::Point_3(bad, 0, 0);
    EXPECT_NE(invalid_input_message(m).find("non-finite"), std::string::npos);
  }
}

TEST(BadInput, IsolatedVertices)
{
  Mesh m = tetrahedron();
  m.add_vertex(K::Point_3(5, 5, 5));
  EXPECT_NE(invalid_input_message(m).find("isolated"), std::string::npos);
}

TEST(BadInput, ZeroAreaFace)
{
  // a cap: face (0, 2, 1) of the tetrahedron split at the midpoint m of edge 1-2
  Mesh m;
  const auto a = m.add_vertex(K::Point_3(0, 0, 0)), b = m.add_vertex(K::Point_3(1, 0, 0)),
             c = m.add_vertex(K::Point_3(0, 1, 0)), d = m.add_vertex(K::Point_3(0, 0, 1)),
             mid = m.add_vertex(K::Point_3(0.5, 0.5, 0));
  m.add_face(a, c, mid); m.add_face(mid, c, b); m.add_face(mid, b, a);
  m.add_face(a, b, d); m.add_face(a, d, c); m.add_face(b, c, d);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_NE(invalid_input_message(m).find("zero area"), std::string::npos);
}

TEST(BadInput, NonManifoldVertex)
{
  // two open fans of two triangles each around one vertex (a pinched vertex)
  Mesh m;
  const auto o = m.add_vertex(K::Point_3(0, 0, 0));
  const auto a = m.add_vertex(K::Point_3(1, 0, 0)), b = m.add_vertex(K::Point_3(1, 1, 0)), c = m.add_vertex(K::Point_3(0, 1, 0));
  const auto e = m.add_vertex(K::Point_3(-1, 0, 0.5)), f = m.add_vertex(K::Point_3(-1, -1, 0.5)), g = m.add_vertex(K::Point_3(0, -1, 0.5));
  m.add_face(o, a, b); m.add_face(o, b, c);
  m.add_face(o, e, f); m.add_face(o, f, g);
  ASSERT_EQ(m.number_of_faces(), 4u);
  const std::string message = invalid_input_message(m);
  EXPECT_NE(message.find("non-manifold"), std::string::npos) << message;
}

TEST(BadInput, BrokenConnectivityIsRefusedNotFollowed)
{
  // a vertex whose halfedge does not point to it: circulating around it would never
  // come back (the fuzzer found such a mesh, left by a repair): refused, no hang
  Mesh m = tetrahedron();
  const Mesh::Vertex_index v = *m.vertices().begin();
  Mesh::Halfedge_index other;
  for(auto h : m.halfedges()) if(m.target(h) != v) { other = h; break; }
  m.set_halfedge(v, other);
  const std::string message = invalid_input_message(m);
  EXPECT_NE(message.find("connectivity of the mesh is broken"), std::string::npos) << message;
}

TEST(BadInput, ExtremeScalesGiveTheSameLayout)
{
  const cad::Part p = cad::load("small_box");
  for(double scale : {1e8, 1e-8})
  {
    Mesh m = p.mesh;
    for(vertex_descriptor v : m.vertices()) m.point(v) = K::Point_3(m.point(v).x() * scale, m.point(v).y() * scale, m.point(v).z() * scale);
    const Result r = cad::layout_of(m);
    const std::string what = "scale " + std::to_string(scale);
    expect_counts(r, 6, 12, 8, what);
    EXPECT_EQ(r.layout.cells.size(), 26u) << what;
    invariants::expect_layout_invariants(m, r.graph, r.layout, what);
  }
}

// ---- valid but unusual input ------------------------------------------------------------

TEST(UnusualInput, SeveralConnectedComponentsAreEachLaidOut)
{
  const cad::Part p = cad::load("small_box");
  Mesh m = p.mesh;
  Mesh moved = p.mesh;
  for(vertex_descriptor v : moved.vertices()) moved.point(v) = moved.point(v) + K::Vector_3(10, 0, 0);
  CGAL::copy_face_graph(moved, m);
  const Result r = cad::layout_of(m);
  expect_counts(r, 12, 24, 16, "two boxes");
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 12u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 24u);
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), 16u);
  invariants::expect_layout_invariants(m, r.graph, r.layout, "two boxes");
}

TEST(UnusualInput, FaceWithAHole)
{
  // a plate with a pocket: the top face has an outer and an inner boundary
  const cad::Part p = cad::load("small_pocket");
  const Result r = cad::layout_of(p.mesh);
  expect_counts(r, 11, 24, 16, "pocket");
  std::size_t with_hole = 0;
  for(const auto& region : r.graph.regions) if(region.boundary_cycles.size() == 2) ++with_hole;
  EXPECT_EQ(with_hole, 1u);
  EXPECT_EQ(r.layout.cells.size(), 51u);
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "pocket");
}

// ---- hip roofs: the blends at the two ends of a short ridge ---------------------------

namespace {

// The faces of the part labelled by their cell (label_faces), and the cell types.
struct Labels
{
  std::vector<std::size_t> patch;
  std::vector<PL::Cell_type> type;
};

Labels label(const cad::Part& p, const Result& r)
{
  Labels l;
  l.patch.resize(p.mesh.number_of_faces());
  l.type.resize(p.mesh.number_of_faces());
  PL::label_faces_with_patch_layout(p.mesh, r.graph, r.layout, boost::make_iterator_property_map(l.patch.begin(), get(boost::face_index, p.mesh)),
                                    boost::make_iterator_property_map(l.type.begin(), get(boost::face_index, p.mesh)));
  return l;
}

double type_share(const cad::Part& p, const Labels& l)
{
  std::vector<std::size_t> source(p.mesh.number_of_faces());
  std::iota(source.begin(), source.end(), std::size_t(0));
  std::vector<int> t(l.type.size());
  for(std::size_t i = 0; i < l.type.size(); ++i) t[i] = int(l.type[i]);
  return scoring::score_partition(p.mesh, p.mesh, source, p.surface, p.brep_class, l.patch, &t).type_share;
}

// Every B-rep plane matched by a cell with area IoU above 0.8.
void expect_planes_matched(const cad::Part& p, const Labels& l)
{
  std::map<int, double> plane_area;
  std::map<std::size_t, double> patch_area;
  std::map<std::pair<int, std::size_t>, double> both;
  for(face_descriptor f : p.mesh.faces())
  {
    const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, p.mesh));
    patch_area[l.patch[f]] += a;
    if(p.brep_class[f] != cad::PLANE) continue;
    plane_area[p.surface[f]] += a;
    both[std::make_pair(p.surface[f], l.patch[f])] += a;
  }
  for(const auto& plane : plane_area)
  {
    double best = 0;
    for(const auto& b : both)
      if(b.first.first == plane.first)
        best = std::max(best, b.second / (plane.second + patch_area[b.first.second] - b.second));
    EXPECT_GT(best, 0.8) << p.name << ": B-rep plane " << plane.first;
  }
}

// The B-rep blends of the roof's top (every vertex above z = 1.9, the eaves are at 1 and
// the ridge at about 1.98): the ridge fillet and the node blends at its two ends.
std::set<int> ridge_blends(const cad::Part& p)
{
  std::map<int, double> lowest;
  for(face_descriptor f : p.mesh.faces())
  {
    if(p.brep_class[f] == cad::PLANE) continue;
    double& z = lowest.emplace(p.surface[f], std::numeric_limits<double>::infinity()).first->second;
    for(vertex_descriptor v : CGAL::vertices_around_face(p.mesh.halfedge(f), p.mesh)) z = std::min(z, p.mesh.point(v).z());
  }
  std::set<int> out;
  for(const auto& s : lowest) if(s.second > 1.9) out.insert(s.first);
  return out;
}

// The feature-graph nodes at the ridge's ends (above z = 1.9).
std::vector<std::size_t> ridge_nodes(const Mesh& m, const Result& r)
{
  std::vector<std::size_t> out;
  for(std::size_t n = 0; n < r.graph.nodes.size(); ++n)
    if(m.point(r.graph.nodes[n].vertex).z() > 1.9) out.push_back(n);
  return out;
}

// The offset nodes that node curves of two different nodes end at.
std::size_t offset_nodes_of_two_nodes(const Result& r)
{
  std::map<std::size_t, std::set<std::size_t>> nodes_around;
  for(const auto& c : r.layout.curves)
    if(c.type == PL::Layout_curve_type::NODE) { nodes_around[c.start].insert(c.node); nodes_around[c.end].insert(c.node); }
  std::size_t shared = 0;
  for(const auto& o : nodes_around) if(o.second.size() > 1) ++shared;
  return shared;
}

} // namespace

TEST(UnusualInput, ShortRidgeKeepsTheCornersOfItsFaces)
{
  // A hip roof whose ridge (0.2 long, under three edges) is shorter than its fillets'
  // radius (0.3): the node blends at its ends nearly touch. Each long roof face has its
  // own corner at each end of the ridge, the ridge's length apart; at each eave corner
  // four faces meet at one vertex of the B-rep, one node of four regions.
  const cad::Part p = cad::load("small_hip_roof");
  const Result r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.graph.regions.size(), 9u);
  std::size_t four_region_nodes = 0;
  for(const auto& n : r.graph.nodes) if(n.regions.size() == 4) ++four_region_nodes;
  EXPECT_EQ(four_region_nodes, 4u) << "the eave corners";
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "hip roof");
  // the ridge's length from the B-rep: the extent of the ridge fillet along the ridge (x)
  double ridge_from = std::numeric_limits<double>::infinity(), ridge_to = -ridge_from;
  const std::set<int> top = ridge_blends(p);
  ASSERT_EQ(top.size(), 3u) << "the ridge fillet and its two node blends";
  for(face_descriptor f : p.mesh.faces())
    if(top.count(p.surface[f]) && p.brep_class[f] == cad::FILLET)
      for(vertex_descriptor v : CGAL::vertices_around_face(p.mesh.halfedge(f), p.mesh))
      {
        ridge_from = std::min(ridge_from, p.mesh.point(v).x());
        ridge_to = std::max(ridge_to, p.mesh.point(v).x());
      }
  EXPECT_NEAR(ridge_to - ridge_from, 0.2, 1e-3);
  // in each of the two faces along the ridge, the offset nodes of its two nodes
  const std::vector<std::size_t> ends = ridge_nodes(p.mesh, r);
  ASSERT_EQ(ends.size(), 2u);
  const auto& r0 = r.graph.nodes[ends[0]].regions;
  const auto& r1 = r.graph.nodes[ends[1]].regions;
  std::vector<std::size_t> long_faces;
  std::set_intersection(r0.begin(), r0.end(), r1.begin(), r1.end(), std::back_inserter(long_faces));
  ASSERT_EQ(long_faces.size(), 2u);
  const double h = 0.075; // the mesh size
  for(std::size_t face : long_faces)
  {
    std::vector<K::Point_3> corners[2];
    for(const auto& o : r.layout.offset_nodes)
      for(int k = 0; k < 2; ++k)
        if(o.node == ends[k] && o.region == face && o.edge == r.layout.none)
          corners[k].push_back(CGAL::Polygon_mesh_processing::construct_point(o.location, p.mesh));
    ASSERT_EQ(corners[0].size(), 1u);
    ASSERT_EQ(corners[1].size(), 1u);
    EXPECT_NEAR(std::sqrt(CGAL::squared_distance(corners[0][0], corners[1][0])), ridge_to - ridge_from, 0.5 * h) << "region " << face;
  }
  EXPECT_EQ(offset_nodes_of_two_nodes(r), 0u);
  // against the B-rep: the type of nearly all of the surface, one face patch per plane
  // (SplitAlongPatchLayout matches every surface, the ridge's blends too)
  const Labels l = label(p, r);
  EXPECT_GE(type_share(p, l), 0.97);
  expect_planes_matched(p, l);
}

TEST(UnusualInput, NodesWhoseOffsetNodesCoincide)
{
  // The same roof with a ridge 0.02 long, a quarter of an edge: its two nodes are one
  // point at the resolution of the mesh, and so are their offset nodes in the two long
  // faces (paper, figure 9); the ridge fillet and its two node blends make one node patch.
  const cad::Part p = cad::load("short_ridge_roof");
  const Result r = cad::layout_of(p.mesh);
  EXPECT_EQ(r.graph.regions.size(), 9u);
  ASSERT_EQ(ridge_nodes(p.mesh, r).size(), 2u);
  EXPECT_GE(offset_nodes_of_two_nodes(r), 2u) << "offset nodes shared by the node curves of the ridge's two nodes";
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "short ridge");
  const Labels l = label(p, r);
  const std::set<int> top = ridge_blends(p);
  ASSERT_EQ(top.size(), 3u) << "the ridge fillet and its two node blends";
  std::map<std::size_t, double> area_in; // of the three, per cell
  double area = 0;
  for(face_descriptor f : p.mesh.faces())
    if(top.count(p.surface[f]))
    {
      const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, p.mesh));
      area += a;
      if(l.type[f] == PL::Cell_type::NODE_PATCH) area_in[l.patch[f]] += a;
    }
  double most = 0;
  for(const auto& c : area_in) most = std::max(most, c.second);
  EXPECT_GT(most, 0.8 * area) << "the ridge's blends in one node patch";
  EXPECT_GE(type_share(p, l), 0.97);
  expect_planes_matched(p, l);
}

TEST(UnusualInput, TinyEdgeBetweenTwoNodesIsOneNodePatch)
{
  // At the eave corners of a roof pitched at 45 degrees four B-rep faces meet at one
  // vertex, but the regions grown on the mesh meet at two vertices an edge apart: two
  // nodes and an edge shorter than two edge lengths between them. The edge's direction is
  // noise; it gets no fillet, the offset nodes of its two nodes are one on both sides,
  // and the two nodes have one node patch (SplitAlongPatchLayout matches every surface).
  const cad::Part p = cad::load("steep_hip_roof");
  const Result r = cad::layout_of(p.mesh);
  const double h = 0.075; // the mesh size
  std::size_t tiny = 0;
  for(std::size_t e = 0; e < r.graph.edges.size(); ++e)
  {
    const auto& edge = r.graph.edges[e];
    if(edge.is_border() || edge.is_closed()) continue;
    const auto vs = r.graph.edge_vertices(e, p.mesh);
    double length = 0;
    for(std::size_t k = 0; k + 1 < vs.size(); ++k) length += std::sqrt(CGAL::squared_distance(p.mesh.point(vs[k]), p.mesh.point(vs[k + 1])));
    if(length > h) continue;
    ++tiny;
    EXPECT_NE(std::find(r.layout.edges_not_offset.begin(), r.layout.edges_not_offset.end(), e), r.layout.edges_not_offset.end())
      << "edge " << e << " (" << length << " long) is offset";
  }
  ASSERT_GE(tiny, 2u) << "the premise: eave corners as two nodes and a tiny edge";
  EXPECT_GE(offset_nodes_of_two_nodes(r), 2 * tiny);
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "steep hip roof");
}

TEST(UnusualInput, PlaneStripsTwoEdgesWideAreFacePatches)
{
  // thin_walls' slot side walls are plane strips 0.1 tall (two edges) between a convex
  // and a concave fillet of radius 0.3: the blurred curvature of every face of theirs is
  // above tau. Their faces that lie in the plane with all their neighbours (touching one
  // another only at corners) make their initial regions: one per B-rep plane, in it.
  const cad::Part p = cad::load("thin_walls");
  std::vector<std::size_t> initial(p.mesh.number_of_faces());
  const std::size_t n = PL::detect_initial_regions(p.mesh, boost::make_iterator_property_map(initial.begin(), get(boost::face_index, p.mesh)));
  EXPECT_EQ(n, p.count(cad::PLANE));
  std::map<std::size_t, std::set<int>> surfaces_of_region;
  std::map<int, std::set<std::size_t>> regions_of_plane;
  for(face_descriptor f : p.mesh.faces())
  {
    if(initial[f] == PL::no_region) continue;
    surfaces_of_region[initial[f]].insert(p.surface[f]);
    if(p.brep_class[f] == cad::PLANE) regions_of_plane[p.surface[f]].insert(initial[f]);
  }
  for(const auto& r : surfaces_of_region) EXPECT_EQ(r.second.size(), 1u) << "initial region " << r.first << " spans B-rep surfaces";
  EXPECT_EQ(regions_of_plane.size(), p.count(cad::PLANE));
  for(const auto& plane : regions_of_plane) EXPECT_EQ(plane.second.size(), 1u) << "B-rep plane " << plane.first;
  // and each plane is a face patch
  const Result r = cad::layout_of(p.mesh);
  const Labels l = label(p, r);
  EXPECT_GE(type_share(p, l), 0.97);
  expect_planes_matched(p, l);
}

// Every B-rep face of `p` (class 0) has exactly one initial region, and every initial
// region lies on one B-rep surface.
void expect_one_initial_region_per_face(const cad::Part& p)
{
  const Result r = cad::feature_graph_of(p.mesh);
  std::map<std::size_t, std::set<int>> surfaces_of_region;
  std::map<int, std::set<std::size_t>> regions_of_face;
  for(std::size_t k = 0; k < r.graph.regions.size(); ++k)
    for(face_descriptor f : r.graph.regions[k].initial_faces)
    {
      surfaces_of_region[k].insert(p.surface[f]);
      if(p.brep_class[f] == cad::PLANE) regions_of_face[p.surface[f]].insert(k);
    }
  for(const auto& s : surfaces_of_region) EXPECT_EQ(s.second.size(), 1u) << "initial region " << s.first << " spans B-rep surfaces";
  EXPECT_EQ(regions_of_face.size(), p.count(cad::PLANE));
  for(const auto& face : regions_of_face) EXPECT_EQ(face.second.size(), 1u) << "B-rep face " << face.first;
}

TEST(UnusualInput, PlaneBetweenACreaseAndAFilletIsAnInitialRegion)
{
  // stepped_shaft_coarse (cadgen's set dev2, at 1.7 edges per fillet radius): the step
  // face at x = 4 (B-rep surface 8) is an annulus between a crease (its rim) and a
  // fillet, a few edges wide: no face of it has a blurred curvature below tau. Its faces
  // that lie in the plane with their neighbours across the edges that are no crease make
  // its initial region; so every face of the part (planes, cylinders, a cone) has one.
  expect_one_initial_region_per_face(cad::load("stepped_shaft_coarse"));
}

TEST(UnusualInput, WallsOfAPadOnAGradedMeshAreInitialRegions)
{
  // graded_pad_plate: a pad's walls run from a crease at the plate up to a fillet of a
  // fifth of the mean edge length, and the mesh is fine along the fillet, coarse below:
  // each wall is about one face high. A few of its faces are flat, not joined across
  // edges and far below the default area; the others lie in the wall's plane with their
  // neighbours. Together, joined across corners, they are the wall's initial region.
  const cad::Part p = cad::load("graded_pad_plate");
  ASSERT_EQ(p.count(cad::PLANE), 11u);
  expect_one_initial_region_per_face(p);
}

TEST(UnusualInput, SharpEdgesWithoutFillets)
{
  const cad::Part p = cad::load("small_sharp_box");
  const Result r = cad::layout_of(p.mesh);
  expect_counts(r, 6, 12, 8, "sharp box");
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 6u);
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "sharp box");
}

TEST(UnusualInput, NoFlatFaceIsOnePatch)
{
  // a sphere and a torus are single B-rep faces: one region, one face patch
  for(const auto& named : {std::make_pair(std::string("sphere"), analytic::Sphere().mesh(20000)),
                           std::make_pair(std::string("torus"), analytic::Torus().mesh(20000))})
  {
    const Result r = cad::layout_of(named.second);
    expect_counts(r, 1, 0, 0, named.first);
    EXPECT_EQ(r.layout.cells.size(), 1u) << named.first;
    invariants::expect_layout_invariants(named.second, r.graph, r.layout, named.first);
  }
}

TEST(UnusualInput, FlatEverywhereIsOnePatchInsideItsBorder)
{
  // a square of a regular grid, slightly jittered
  Mesh m;
  const int n = 40;
  std::vector<vertex_descriptor> v;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const bool inside = i > 0 && j > 0 && i < n && j < n;
      v.push_back(m.add_vertex(K::Point_3(i + (inside ? jitter(rng) : 0), j + (inside ? jitter(rng) : 0), 0)));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      const auto a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i + 1], d = v[(j + 1) * (n + 1) + i];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  const Result r = cad::layout_of(m);
  expect_counts(r, 1, 0, 0, "square");
  EXPECT_EQ(r.layout.cells.size(), 1u);
  invariants::expect_layout_invariants(m, r.graph, r.layout, "square");
}

TEST(UnusualInput, VeryCoarseMeshKeepsItsFaces)
{
  // about two triangles across a fillet (edges 0.3, radius 0.4): the faces' flat parts
  // are a few triangles each, far fewer than a noisy mesh needs to tell a face from noise,
  // but on a clean mesh they are faces all the same: the box keeps its six faces, twelve
  // fillets and eight node blends, as its B-rep has them
  const cad::Part p = cad::load("coarse_box");
  const Result r = cad::layout_of(p.mesh);
  expect_counts(r, 6, 12, 8, "coarse box");
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), p.count(cad::PLANE));
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), p.count(cad::FILLET));
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), p.count(cad::NODE_BLEND));
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "coarse box");
}

TEST(UnusualInput, ThinPlateShortEdges)
{
  // side faces three fillet radii high: short vertical feature edges between close nodes
  const cad::Part p = cad::load("thin_plate");
  const Result r = cad::layout_of(p.mesh);
  expect_counts(r, 6, 12, 8, "thin plate");
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "thin plate");
}

TEST(UnusualInput, FeatureEdgesThatAreClosedLoops)
{
  // a disc: two rims without nodes. Its cylinder side (curvature 1/1.5, a tenth of the
  // fillets') is a curved wall, a face of its own: three regions, two loops. Without the
  // wall detection, or with a tau below that curvature, the side joins the flat faces:
  // one loop between them; with tau above it, it is a face again.
  const cad::Part p = cad::load("small_disc");
  const Result defaults = cad::layout_of(p.mesh);
  EXPECT_EQ(defaults.graph.nodes.size(), 0u);
  EXPECT_EQ(defaults.graph.regions.size(), 3u);
  EXPECT_EQ(defaults.graph.number_of_feature_edges(), 2u);
  for(const auto& e : defaults.graph.edges) EXPECT_TRUE(e.is_closed());
  EXPECT_EQ(defaults.cells(PL::Cell_type::FACE_PATCH), 3u);
  EXPECT_EQ(defaults.cells(PL::Cell_type::FILLET), 2u);
  invariants::expect_layout_invariants(p.mesh, defaults.graph, defaults.layout, "disc");
  const Result no_walls = cad::layout_of(p.mesh, CGAL::parameters::detect_curved_walls(false));
  EXPECT_EQ(no_walls.graph.nodes.size(), 0u);
  EXPECT_EQ(no_walls.graph.regions.size(), 2u);
  ASSERT_GE(no_walls.graph.number_of_feature_edges(), 1u);
  for(const auto& e : no_walls.graph.edges) EXPECT_TRUE(e.is_closed());
  invariants::expect_layout_invariants(p.mesh, no_walls.graph, no_walls.layout, "disc without walls");
  const Result r = cad::layout_of(p.mesh, CGAL::parameters::flatness_threshold(1.0));
  expect_counts(r, 3, 2, 0, "disc, tau 1");
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), 3u);
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), 2u);
  invariants::expect_layout_invariants(p.mesh, r.graph, r.layout, "disc, tau 1");
}

TEST(UnusualInput, TwoRegionsSharingSeveralEdges)
{
  // A user graph on the box: the front face, and the band over top, back and bottom as
  // one region: they share two feature edges (front-top and front-bottom), separated by
  // the left and right faces.
  const cad::Part p = cad::load("small_box");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const auto g0 = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh)));
  // the regions by their mean normal
  std::map<std::size_t, K::Vector_3> normal;
  for(face_descriptor f : p.mesh.faces())
  {
    auto it = normal.emplace(region[f], CGAL::NULL_VECTOR).first; // a default Vector_3 is uninitialised
    it->second = it->second + CGAL::Polygon_mesh_processing::compute_face_normal(f, p.mesh);
  }
  auto region_facing = [&](const K::Vector_3& d) {
    std::size_t best = 0; double bd = -1e300;
    for(const auto& rn : normal) { const double c = rn.second * d / std::sqrt(rn.second.squared_length()); if(c > bd) { bd = c; best = rn.first; } }
    return best;
  };
  const std::size_t top = region_facing(K::Vector_3(0, 0, 1)), back = region_facing(K::Vector_3(0, 1, 0)),
                    bottom = region_facing(K::Vector_3(0, 0, -1));
  for(std::size_t& r : region) if(r == back || r == bottom) r = top;
  std::vector<std::size_t> compact(g0.regions.size(), 0);
  for(std::size_t r = 0, k = 0; r < g0.regions.size(); ++r) if(r != back && r != bottom) compact[r] = k++;
  for(std::size_t& r : region) r = compact[r];
  const auto graph = PL::extract_feature_graph_from_partition(p.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh)));
  ASSERT_EQ(graph.regions.size(), 4u);
  std::map<std::pair<std::size_t, std::size_t>, int> edges_between;
  for(const auto& e : graph.edges) if(!e.is_border()) ++edges_between[std::minmax(e.left_region, e.right_region)];
  int most = 0;
  for(const auto& eb : edges_between) most = std::max(most, eb.second);
  EXPECT_EQ(most, 2); // the front and the band
  const auto layout = PL::compute_patch_layout(p.mesh, graph);
  invariants::expect_layout_invariants(p.mesh, graph, layout, "band");
}

// ---- noise: Gaussian vertex noise of 0.5 %, 1 % and 2 % of the fillet radius ----------

struct Noisy_case
{
  const char* part;
  double fillet_radius;
  std::size_t cells;
};

std::string name_of(const Noisy_case& c) { return test_names::identifier(c.part); }

class NoisyPart : public ::testing::TestWithParam<std::tuple<Noisy_case, double>> {};

TEST_P(NoisyPart, KeepsTheSameCells)
{
  const Noisy_case c = std::get<0>(GetParam());
  const double sigma = std::get<1>(GetParam()) * c.fillet_radius;
  const cad::Part p = cad::load(c.part);
  Mesh m = p.mesh;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0., sigma);
  for(vertex_descriptor v : m.vertices()) m.point(v) = m.point(v) + K::Vector_3(noise(rng), noise(rng), noise(rng));
  const Result r = cad::layout_of(m);
  const Result clean = cad::layout_of(p.mesh);
  EXPECT_EQ(r.layout.cells.size(), c.cells);
  EXPECT_EQ(r.cells(PL::Cell_type::FACE_PATCH), clean.cells(PL::Cell_type::FACE_PATCH));
  EXPECT_EQ(r.cells(PL::Cell_type::FILLET), clean.cells(PL::Cell_type::FILLET));
  EXPECT_EQ(r.cells(PL::Cell_type::NODE_PATCH), clean.cells(PL::Cell_type::NODE_PATCH));
  invariants::expect_layout_invariants(m, r.graph, r.layout, std::string(c.part) + " with noise");
}

INSTANTIATE_TEST_SUITE_P(Levels, NoisyPart,
                         ::testing::Combine(::testing::Values(Noisy_case{"small_box", 0.4, 26}, Noisy_case{"small_bracket", 0.25, 38}),
                                            ::testing::Values(0.005, 0.01, 0.02)), test_names::By_parameter());
// The development parts are meshed twice as finely for their fillet radius: 2 % of the
// radius there is 4 % here, relative to the edge length (where the curvature noise comes
// from); this needs the larger curvature radius the estimation picks on noisy meshes.
INSTANTIATE_TEST_SUITE_P(AsNoisyForItsEdgesAsTheDevelopmentBoxAtTwoPercent, NoisyPart,
                         ::testing::Combine(::testing::Values(Noisy_case{"small_box", 0.4, 26}), ::testing::Values(0.04)), test_names::By_parameter());
