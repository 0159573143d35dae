// Cells of the patch layout as faces of the mesh, against the B-rep ground truth: the cut
// mesh covers the input exactly, every face knows its input face, cells match B-rep
// surfaces; and the labelling of the input faces without cutting.

#include "brep_scoring.h"
#include "cad_parts.h"
#include "layout_invariants.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/spatial_order.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include "aabb_compat.h"
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
using cad::Mesh;
typedef cad::K K;
typedef Mesh::Face_index face_descriptor;

namespace {

using invariants::cells_connected;

// The scores of the cut mesh `m` (face f from input face source[f]) against the part's B-rep.
scoring::Partition_score score(const cad::Part& p, const Mesh& m, const std::vector<std::size_t>& source,
                               const std::vector<std::size_t>& patch, const std::vector<PL::Cell_type>& type)
{
  std::vector<int> t(type.size());
  for(std::size_t i = 0; i < type.size(); ++i) t[i] = int(type[i]);
  return scoring::score_partition(p.mesh, m, source, p.surface, p.brep_class, patch, &t);
}

struct Cut_result
{
  Mesh mesh;
  std::vector<std::size_t> patch, source;
  std::vector<PL::Cell_type> type;
  std::size_t not_inserted = 0;
  std::size_t cells = 0;
};

// A mesh with its feature graph and patch layout (default parameters), not yet cut.
struct Mesh_with_layout
{
  Mesh mesh;
  PL::Feature_graph<Mesh> graph;
  PL::Patch_layout<Mesh> layout;
};

Mesh_with_layout mesh_with_layout(const Mesh& input)
{
  Mesh_with_layout r{input, {}, {}};
  std::vector<std::size_t> region(input.number_of_faces());
  r.graph = PL::compute_feature_graph(r.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, r.mesh)));
  r.layout = PL::compute_patch_layout(r.mesh, r.graph);
  return r;
}

Cut_result cut(const Mesh& input)
{
  Cut_result r;
  r.mesh = input;
  std::vector<std::size_t> region(input.number_of_faces());
  const auto g = PL::compute_feature_graph(r.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, r.mesh)));
  const auto layout = PL::compute_patch_layout(r.mesh, g);
  r.cells = layout.cells.size();
  auto patch = r.mesh.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = r.mesh.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = r.mesh.add_property_map<face_descriptor, std::size_t>("f:source").first;
  r.not_inserted = PL::split_along_patch_layout(r.mesh, g, layout, patch, type, source);
  for(face_descriptor f : r.mesh.faces())
  {
    r.patch.push_back(patch[f]);
    r.type.push_back(type[f]);
    r.source.push_back(source[f]);
  }
  return r;
}

// score() of the cut `r` of `p`, with its type share and blend F1 recorded in the test's XML.
scoring::Partition_score recorded_score(const cad::Part& p, const Cut_result& r)
{
  const scoring::Partition_score s = score(p, r.mesh, r.source, r.patch, r.type);
  ::testing::Test::RecordProperty("type_share", std::to_string(s.type_share));
  ::testing::Test::RecordProperty("blend_f1", std::to_string(s.blend_f1));
  return s;
}

} // namespace

TEST(SplitAlongPatchLayout, CoversTheInputExactlyAndKnowsTheSourceFaces)
{
  const cad::Part p = cad::load("small_bracket");
  const Cut_result r = cut(p.mesh);
  EXPECT_EQ(r.not_inserted, 0u);
  EXPECT_GT(r.mesh.number_of_faces(), p.mesh.number_of_faces());
  EXPECT_NEAR(PMP::area(r.mesh) / PMP::area(p.mesh), 1., 1e-9);
  EXPECT_TRUE(CGAL::is_triangle_mesh(r.mesh));
  EXPECT_TRUE(CGAL::is_closed(r.mesh));
  // every vertex on the input surface, every face inside its source face
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  CGAL::AABB_tree<aabb::Traits<K, Primitive>> tree(faces(p.mesh).first, faces(p.mesh).second, p.mesh);
  tree.accelerate_distance_queries();
  const CGAL::Bbox_3 b = PMP::bbox(p.mesh);
  const double diag = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
  for(auto v : r.mesh.vertices()) ASSERT_LT(std::sqrt(tree.squared_distance(r.mesh.point(v))), 1e-9 * diag);
  std::vector<face_descriptor> input_faces(p.mesh.faces().begin(), p.mesh.faces().end());
  for(face_descriptor f : r.mesh.faces())
  {
    ASSERT_LT(r.source[f], input_faces.size());
    const auto h = p.mesh.halfedge(input_faces[r.source[f]]);
    const K::Triangle_3 t(p.mesh.point(p.mesh.source(h)), p.mesh.point(p.mesh.target(h)), p.mesh.point(p.mesh.target(p.mesh.next(h))));
    const auto g = r.mesh.halfedge(f);
    const K::Point_3 c = CGAL::centroid(r.mesh.point(r.mesh.source(g)), r.mesh.point(r.mesh.target(g)), r.mesh.point(r.mesh.target(r.mesh.next(g))));
    ASSERT_LT(std::sqrt(CGAL::squared_distance(c, t)), 1e-9 * diag) << "face " << f << " is not in its source face";
  }
  // every face in one cell, every cell one connected set of faces
  for(std::size_t x : r.patch) ASSERT_LT(x, r.cells);
  EXPECT_TRUE(cells_connected(r.mesh, r.patch));
}

// The vertices the cut adds lie on the layout curves: each where a curve crosses an edge,
// or within the snapping tolerance (a tenth of the edge) of it. Crossings of one edge by
// two curves that came from its two sides must agree on where along the edge they are.
TEST(SplitAlongPatchLayout, NewVerticesLieOnTheCurves)
{
  const cad::Part p = cad::load("small_bracket");
  Mesh m = p.mesh;
  std::vector<std::size_t> region(m.number_of_faces());
  const auto g = PL::compute_feature_graph(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m)));
  const auto layout = PL::compute_patch_layout(m, g);
  std::vector<std::vector<K::Point_3>> curves;
  for(const auto& c : layout.curves)
  {
    curves.emplace_back();
    for(const auto& l : c.locations) curves.back().push_back(PMP::construct_point(l, m));
  }
  double h = 0;
  for(auto e : m.edges()) h += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  h /= double(m.number_of_edges());
  const std::size_t input_vertices = m.number_of_vertices();
  auto patch = m.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = m.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = m.add_property_map<face_descriptor, std::size_t>("f:source").first;
  ASSERT_EQ(PL::split_along_patch_layout(m, g, layout, patch, type, source), 0u);
  ASSERT_GT(m.number_of_vertices(), input_vertices);
  double worst = 0;
  for(auto v : m.vertices())
  {
    if(std::size_t(v) < input_vertices) continue;
    double d = std::numeric_limits<double>::infinity();
    for(const auto& c : curves)
      for(std::size_t k = 0; k + 1 < c.size(); ++k)
        d = std::min(d, std::sqrt(CGAL::squared_distance(K::Segment_3(c[k], c[k + 1]), m.point(v))));
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 0.2 * h);
}

// The cut through a vertex point map other than the mesh's points: the curves are placed
// by the map (the mesh's own points are all at the origin), the new vertices get their
// points through it, and the cells are those of the cut of the mesh with its points.
TEST(SplitAlongPatchLayout, UsesTheVertexPointMapItIsGiven)
{
  const Mesh_with_layout in = mesh_with_layout(cad::load("small_box").mesh);
  const auto& g = in.graph;
  const auto& layout = in.layout;

  Mesh by_points = in.mesh;
  auto patch = by_points.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = by_points.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = by_points.add_property_map<face_descriptor, std::size_t>("f:source").first;
  ASSERT_EQ(PL::split_along_patch_layout(by_points, g, layout, patch, type, source), 0u);

  Mesh by_map = in.mesh;
  auto moved = by_map.add_property_map<Mesh::Vertex_index, K::Point_3>("v:moved").first;
  for(auto v : by_map.vertices())
  {
    moved[v] = by_map.point(v);
    by_map.point(v) = CGAL::ORIGIN;
  }
  auto patch2 = by_map.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type2 = by_map.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source2 = by_map.add_property_map<face_descriptor, std::size_t>("f:source").first;
  ASSERT_EQ(PL::split_along_patch_layout(by_map, g, layout, patch2, type2, source2, CGAL::parameters::vertex_point_map(moved)), 0u);

  ASSERT_EQ(by_map.number_of_faces(), by_points.number_of_faces());
  ASSERT_EQ(by_map.number_of_vertices(), by_points.number_of_vertices());
  std::size_t different_points = 0, different_cells = 0;
  for(auto v : by_map.vertices())
    if(CGAL::squared_distance(moved[v], by_points.point(v)) > 1e-20) ++different_points;
  for(auto f : by_map.faces())
    if(patch2[f] != patch[f] || type2[f] != type[f] || source2[f] != source[f]) ++different_cells;
  EXPECT_EQ(different_points, 0u);
  EXPECT_EQ(different_cells, 0u);
}

TEST(SplitAlongPatchLayout, RefusesASnappingToleranceOutsideItsRange)
{
  const Mesh_with_layout in = mesh_with_layout(cad::load("small_box").mesh);
  for(const double tolerance : {-0.1, 0.5, 2.0, std::numeric_limits<double>::quiet_NaN()})
  {
    Mesh m = in.mesh;
    const auto& g = in.graph;
    const auto& layout = in.layout;
    auto patch = m.add_property_map<face_descriptor, std::size_t>("f:patch").first;
    auto type = m.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
    auto source = m.add_property_map<face_descriptor, std::size_t>("f:source").first;
    const std::size_t faces_before = m.number_of_faces();
    EXPECT_THROW(PL::split_along_patch_layout(m, g, layout, patch, type, source,
                                              CGAL::parameters::snapping_tolerance(tolerance)),
                 PL::Invalid_input) << tolerance;
    EXPECT_EQ(m.number_of_faces(), faces_before) << "the mesh is left as it was";
  }
}

// Parts whose every B-rep surface must be matched: boxes with sphere corners, L-bracket
// and slot with torus blends at reflex corners, an open tray (cut-open blends excluded),
// a pocket (blends where a concave fillet meets convex ones), hip roofs whose ridge is
// shorter than its fillets' radius (the node blends at its ends nearly touch; at the
// steep one's eave corners, where four faces meet at one vertex, the regions meet at two
// vertices an edge apart), and a slot
// whose walls are plane strips four edges wide between two fillets, with fillets at their
// ends as short as the strips are wide (a curvature kernel wider than an edge left the
// strips without flat faces: no region, no face patch, 19 of 50 surfaces matched with
// the kernel of twice the edge length), and a plate with tapered fillets (radius 0.1 to
// 0.35) at the resolution of the dev part tapered_plate (the smallest radius 3.3 edges).
// small_tapered and coarse_tapered (the same fillets at 2.4 and 2.2 edges) and
// small_gable (a ridge fillet 1.3 edges wide) are scored by benchmark/score_parts but not
// held to this bar (some of their node blends are matched below IoU 0.8).
#ifndef SMPL_CELL_PARTS
#define SMPL_CELL_PARTS "small_box", "small_bracket", "small_slot", "small_tray", "small_pocket", "small_hip_roof", "steep_hip_roof", "narrow_walls", "fine_tapered"
#endif

class CellsOnPart : public ::testing::TestWithParam<std::string> {};

TEST_P(CellsOnPart, MatchTheBrepSurfacesOneToOne)
{
  const cad::Part p = cad::load(GetParam());
  const Cut_result r = cut(p.mesh);
  const auto s = recorded_score(p, r);
  EXPECT_GE(s.type_share, 0.97);
  EXPECT_GE(s.blend_f1, 0.97);
  EXPECT_EQ(s.matched, s.surfaces);
  EXPECT_TRUE(cells_connected(r.mesh, r.patch));
  EXPECT_NEAR(PMP::area(r.mesh) / PMP::area(p.mesh), 1., 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Parts, CellsOnPart, ::testing::Values(SMPL_CELL_PARTS), test_names::By_parameter());

// Where fillets of different radii meet (or one tapers), the corners of a fillet's two
// faces lie at different places along it and the B-rep node blend reaches along the
// fillet to the further one; a node curve through the nearer corner cuts the blend
// short by a third of its area. mixed_radii_box has fillets of radii 0.1, 0.15 and 0.2
// (2 to 4 edges), small_tapered fillets whose radius grows from 0.12 to 0.35,
// coarse_tapered from 0.1 to 0.35 on a coarser mesh, where the upright fillets (0.8 long)
// run in the node blends at their ends for most of their length.
TEST(SplitAlongPatchLayout, NodePatchesWhereFilletsOfDifferentRadiiMeet)
{
  struct Bar { const char* part; double mean, min; };
  // the bars: node curves through the nearer corners cut a node blend short by a third of
  // its area, far below the least IoU asked here
  for(const Bar& bar : {Bar{"mixed_radii_box", 0.85, 0.7}, Bar{"small_tapered", 0.85, 0.7}, Bar{"coarse_tapered", 0.84, 0.7}})
  {
    const cad::Part p = cad::load(bar.part);
    const Cut_result r = cut(p.mesh);
    const auto s = score(p, r.mesh, r.source, r.patch, r.type);
    std::vector<double> node_blends;
    for(const auto& b : s.best_iou)
      if(b.second.first == cad::NODE_BLEND) node_blends.push_back(b.second.second);
      else EXPECT_GT(b.second.second, 0.8) << bar.part << ": surface " << b.first;
    ASSERT_EQ(node_blends.size(), 8u) << bar.part;
    EXPECT_GE(std::accumulate(node_blends.begin(), node_blends.end(), 0.) / double(node_blends.size()), bar.mean)
      << bar.part << ": mean IoU of the node blends";
    EXPECT_GE(*std::min_element(node_blends.begin(), node_blends.end()), bar.min) << bar.part;
    EXPECT_NEAR(PMP::area(r.mesh) / PMP::area(p.mesh), 1., 1e-9);
  }
}

// make_parts.py mixed_radii_bracket: an L-bracket whose fillets have radii 0.3 and 0.12 in
// turn, so that fillets of 0.3 end on fillets 2.5 times as curved. Each feature curve must
// follow the direction of its own fillet; taken where it ends, on the more curved
// fillet, that direction runs across it, the curve zigzags from one side of its fillet
// to the other and the offset curves cross: the fillet is cut into pieces that its faces
// take.
TEST(SplitAlongPatchLayout, FilletsThatEndOnMoreCurvedFillets)
{
  const cad::Part p = cad::load("mixed_radii_bracket");
  const Cut_result r = cut(p.mesh);
  const auto s = recorded_score(p, r);
  EXPECT_GE(s.type_share, 0.96);
  EXPECT_GE(s.blend_f1, 0.98);
  std::size_t fillets_matched = 0;
  for(const auto& b : s.best_iou)
    if(b.second.first == cad::FILLET && b.second.second > 0.8) ++fillets_matched;
  // the two short fillets along the inner corner of the L, between node blends longer
  // than they are, need not reach IoU 0.8
  EXPECT_GE(fillets_matched + 2, std::size_t(p.count(cad::FILLET)));
  EXPECT_TRUE(cells_connected(r.mesh, r.patch));
}

// holed_plate (hole of radius 0.6 about x = 2, y = 1.5, fillets 0.15): the hole's wall is
// a face of its own, its rims are fillets between it and the top and bottom faces. The
// ground truth's rule calls them node blends (a blend is a fillet only between two
// planes); held to the classes a B-rep with a cylinder face has (wall: face, rims:
// fillets), the layout must match as well as on a part of planes (with noise of 7 % of
// an edge: the bar of the noisy boxes).
class HoleWall : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(HoleWall, IsAFacePatchAndItsRimsFillets)
{
  cad::Part p = cad::load(GetParam().first);
  std::map<int, std::pair<double, double>> radial; // surface -> (sum of area * distance to the axis, area)
  for(face_descriptor f : p.mesh.faces())
  {
    const auto h = p.mesh.halfedge(f);
    const K::Point_3 c = CGAL::centroid(p.mesh.point(p.mesh.source(h)), p.mesh.point(p.mesh.target(h)), p.mesh.point(p.mesh.target(p.mesh.next(h))));
    const double a = PMP::face_area(f, p.mesh);
    radial[p.surface[f]].first += a * std::hypot(c.x() - 2, c.y() - 1.5);
    radial[p.surface[f]].second += a;
  }
  std::size_t wall = 0, rims = 0;
  std::map<int, int> cls = p.class_of_surface();
  for(const auto& s : radial)
  {
    const double r = s.second.first / s.second.second; // mean distance to the axis
    if(std::abs(r - 0.6) < 0.01) { cls[s.first] = cad::PLANE; ++wall; }
    else if(r > 0.6 && r < 0.75) { cls[s.first] = cad::FILLET; ++rims; }
  }
  ASSERT_EQ(wall, 1u);
  ASSERT_EQ(rims, 2u);
  for(face_descriptor f : p.mesh.faces()) p.brep_class[f] = cls[p.surface[f]];
  const Cut_result r = cut(p.mesh);
  const auto s = recorded_score(p, r);
  EXPECT_GE(s.type_share, GetParam().second);
  EXPECT_EQ(s.matched, s.surfaces);
  EXPECT_TRUE(cells_connected(r.mesh, r.patch));
  EXPECT_NEAR(PMP::area(r.mesh) / PMP::area(p.mesh), 1., 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Parts, HoleWall, ::testing::Values(std::make_pair("holed_plate", 0.97), std::make_pair("holed_plate_noisy", 0.95)), test_names::By_parameter());

// the noisy boxes (noise of 8 and 9 % of an edge, fillets four and seven edges wide): a
// lower bar for the type share (the boundaries jitter with the noise), but every surface
// matched, their small sphere corners too
TEST(SplitAlongPatchLayout, NoisyBoxTypeShareAndMatches)
{
  for(const char* name : {"small_box_noisy", "fine_noisy_box"})
  {
    SCOPED_TRACE(name);
    const cad::Part p = cad::load(name);
    const Cut_result r = cut(p.mesh);
    const auto s = score(p, r.mesh, r.source, r.patch, r.type);
    EXPECT_GE(s.type_share, 0.95);
    EXPECT_EQ(s.matched, s.surfaces);
    EXPECT_TRUE(cells_connected(r.mesh, r.patch));
    EXPECT_NEAR(PMP::area(r.mesh) / PMP::area(p.mesh), 1., 1e-9);
  }
}

TEST(SplitAlongPatchLayout, FacePatchesKeepTheirFacesWhereCurvesLeaveAGap)
{
  // stepped_shaft_coarse: the flood from the curves of a sliver of a face patch beside a
  // cylinder gets through a gap in the curves between them and labels much of the
  // cylinder with the sliver's cell. Faces outside their region's face patch go back to
  // it, so the cells' boundaries lie within an edge of the B-rep's at the 95th percentile
  // and every surface but the step annulus (a few edges wide between a crease and a
  // fillet, see PlaneBetweenACreaseAndAFilletIsAnInitialRegion) is matched.
  const cad::Part p = cad::load("stepped_shaft_coarse");
  const Cut_result r = cut(p.mesh);
  const auto s = score(p, r.mesh, r.source, r.patch, r.type);
  RecordProperty("p95_distance", std::to_string(s.p95_distance));
  EXPECT_LT(s.p95_distance, 1.);
  EXPECT_GE(s.matched + 1, s.surfaces);
  EXPECT_TRUE(cells_connected(r.mesh, r.patch));
}

TEST(LabelFaces, EveryInputFaceInOneCellWithoutChangingTheMesh)
{
  const cad::Part p = cad::load("small_box");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const auto g = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh)));
  const auto layout = PL::compute_patch_layout(p.mesh, g);
  std::vector<std::size_t> patch(p.mesh.number_of_faces(), std::size_t(-1)), source(p.mesh.number_of_faces());
  std::vector<PL::Cell_type> type(p.mesh.number_of_faces());
  PL::label_faces_with_patch_layout(p.mesh, g, layout, boost::make_iterator_property_map(patch.begin(), get(boost::face_index, p.mesh)),
                                    boost::make_iterator_property_map(type.begin(), get(boost::face_index, p.mesh)));
  for(face_descriptor f : p.mesh.faces()) { ASSERT_LT(patch[f], layout.cells.size()); source[f] = f; }
  const auto s = score(p, p.mesh, source, patch, type);
  RecordProperty("type_share", std::to_string(s.type_share));
  EXPECT_GE(s.type_share, 0.95); // whole faces only: a band of half a face along every curve is off
}

// The memory order of a mesh is not part of its geometry: the same part, shuffled and
// then stored in spatial order, gives the same cells; and the spatial order keeps the
// corners of each face near each other in memory.
TEST(SpatialOrder, SameCellsWhateverTheMemoryOrder)
{
  const cad::Part p = cad::load("small_bracket");
  std::vector<K::Point_3> points;
  for(auto v : p.mesh.vertices()) points.push_back(p.mesh.point(v));
  std::vector<std::array<std::size_t, 3>> triangles;
  for(face_descriptor f : p.mesh.faces())
  {
    const auto h = p.mesh.halfedge(f);
    triangles.push_back({std::size_t(p.mesh.source(h)), std::size_t(p.mesh.target(h)), std::size_t(p.mesh.target(p.mesh.next(h)))});
  }
  // shuffle the points (the faces keep their input order, so the ground truth still applies)
  std::mt19937 random(7);
  std::vector<std::size_t> shuffle(points.size());
  for(std::size_t i = 0; i < shuffle.size(); ++i) shuffle[i] = i;
  std::shuffle(shuffle.begin(), shuffle.end(), random);
  std::vector<K::Point_3> shuffled(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) shuffled[shuffle[i]] = points[i];
  for(auto& t : triangles) for(std::size_t& v : t) v = shuffle[v];
  // the median over the faces of the index distance between their corners (the Hilbert
  // curve has a few long jumps, which would dominate a mean)
  auto median_corner_spread = [](const std::vector<std::array<std::size_t, 3>>& ts) {
    std::vector<std::size_t> spread;
    for(const auto& t : ts) spread.push_back(*std::max_element(t.begin(), t.end()) - *std::min_element(t.begin(), t.end()));
    std::nth_element(spread.begin(), spread.begin() + spread.size() / 2, spread.end());
    return double(spread[spread.size() / 2]);
  };
  const double spread_before = median_corner_spread(triangles);

  std::vector<K::Point_3> sorted_points = shuffled;
  std::vector<std::array<std::size_t, 3>> sorted_triangles = triangles;
  const std::vector<std::size_t> before = PL::sort_polygon_soup_spatially(sorted_points, sorted_triangles);
  ASSERT_EQ(before.size(), triangles.size());
  std::vector<bool> seen(before.size(), false);
  for(std::size_t k = 0; k < before.size(); ++k)
  {
    ASSERT_LT(before[k], triangles.size());
    EXPECT_FALSE(seen[before[k]]);
    seen[before[k]] = true;
    for(int c = 0; c < 3; ++c) // the same corners in the same order
      ASSERT_EQ(sorted_points[sorted_triangles[k][c]], shuffled[triangles[before[k]][c]]);
  }
  EXPECT_LT(median_corner_spread(sorted_triangles), spread_before / 100);

  Mesh sorted_mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(sorted_points, sorted_triangles, sorted_mesh);
  const Cut_result r = cut(sorted_mesh);
  std::vector<std::size_t> source(r.source.size()); // back to the faces of the part
  for(std::size_t i = 0; i < source.size(); ++i) source[i] = before[r.source[i]];
  const auto s = score(p, r.mesh, source, r.patch, r.type);
  EXPECT_GE(s.type_share, 0.97);
  EXPECT_EQ(s.matched, s.surfaces);
  EXPECT_EQ(r.cells, s.surfaces); // one cell per B-rep surface, as on the part in its own order
}
