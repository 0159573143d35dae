// The patch layout against the B-rep: one cell per B-rep surface, offset curves on the
// tangency lines of the planes, node curves on the borders of the corner spheres, closed
// cell boundaries; and the mirrored convolution of the distance function.

#include "cad_parts.h"
#include "pipeline_run.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
using cad::Mesh;
typedef cad::K K;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;
typedef PL::Patch_layout<Mesh, K::FT> Layout;
typedef PL::Feature_graph<Mesh> Graph;

namespace {

typedef cad::Pipeline_run Layout_run;

double mean_edge_length(const Mesh& m)
{
  double s = 0;
  for(auto e : m.edges()) s += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return s / double(m.number_of_edges());
}

// The mesh edges between faces of two B-rep classes (e.g. the tangency lines of the
// planes), per surface of the first class.
std::map<int, std::vector<K::Segment_3>> boundaries(const cad::Part& p, int class_a, std::set<int> classes_b)
{
  std::map<int, std::vector<K::Segment_3>> out;
  for(auto h : p.mesh.halfedges())
  {
    const face_descriptor a = p.mesh.face(h), b = p.mesh.face(p.mesh.opposite(h));
    if(a == Mesh::null_face() || b == Mesh::null_face()) continue;
    if(p.brep_class[a] == class_a && classes_b.count(p.brep_class[b]))
      out[p.surface[a]].emplace_back(p.mesh.point(p.mesh.source(h)), p.mesh.point(p.mesh.target(h)));
  }
  return out;
}

double distance_to(const K::Point_3& q, const std::vector<K::Segment_3>& segments)
{
  double best = std::numeric_limits<double>::infinity();
  for(const K::Segment_3& s : segments) best = std::min(best, CGAL::squared_distance(q, s));
  return std::sqrt(best);
}

int plane_of_region(const cad::Part& p, const Graph& g, std::size_t r)
{
  std::map<int, std::size_t> votes;
  for(face_descriptor f : g.regions[r].initial_faces) ++votes[p.surface[f]];
  int best = -1;
  std::size_t n = 0;
  for(const auto& v : votes) if(v.second > n) { n = v.second; best = v.first; }
  return best;
}

struct Distances
{
  double mean = 0, p95 = 0;
};

Distances stats(std::vector<double> d)
{
  Distances s;
  if(d.empty()) return s;
  for(double x : d) s.mean += x;
  s.mean /= double(d.size());
  std::sort(d.begin(), d.end());
  s.p95 = d[std::size_t(0.95 * double(d.size() - 1))];
  return s;
}

} // namespace

class PatchLayoutOnPart : public ::testing::TestWithParam<const char*> {};

TEST_P(PatchLayoutOnPart, OneCellPerBrepSurfaceAndOffsetCurvesOnTheTangencyLines)
{
  const cad::Part p = cad::load(GetParam());
  const Layout_run r = cad::layout_of(p.mesh);
  const Layout& L = r.layout;
  EXPECT_EQ(L.number_of_cells(PL::Cell_type::FACE_PATCH), p.count(cad::PLANE));
  EXPECT_EQ(L.number_of_cells(PL::Cell_type::FILLET), p.count(cad::FILLET));
  EXPECT_EQ(L.number_of_cells(PL::Cell_type::NODE_PATCH), p.count(cad::NODE_BLEND));

  // each offset curve follows the boundary of its plane with the blends: the tangency
  // line with its fillet, and at its ends the border with the node blends it runs to
  const double h = mean_edge_length(p.mesh);
  const auto plane_borders = boundaries(p, cad::PLANE, {cad::FILLET, cad::NODE_BLEND});
  std::size_t offset_curves = 0;
  for(const auto& c : L.curves)
  {
    if(c.type != PL::Layout_curve_type::OFFSET) continue;
    ++offset_curves;
    const int plane = plane_of_region(p, r.graph, c.region);
    std::vector<double> d;
    for(const auto& l : c.locations) d.push_back(distance_to(PMP::construct_point(l, p.mesh), plane_borders.at(plane)) / h);
    const Distances s = stats(d);
    EXPECT_LT(s.mean, 1.) << "offset curve of edge " << c.edge << " side " << c.side;
    EXPECT_LT(s.p95, 2.) << "offset curve of edge " << c.edge << " side " << c.side;
  }
  EXPECT_EQ(offset_curves, 2 * p.count(cad::FILLET));
}

TEST_P(PatchLayoutOnPart, CellBoundariesCloseAndCurvesMeetAtOffsetNodes)
{
  const cad::Part p = cad::load(GetParam());
  const Layout L = cad::layout_of(p.mesh).layout;
  const double h = mean_edge_length(p.mesh);
  // every curve ends at its offset nodes
  for(const auto& c : L.curves)
  {
    ASSERT_FALSE(c.locations.empty());
    if(c.closed) continue;
    ASSERT_NE(c.start, Layout::none);
    ASSERT_NE(c.end, Layout::none);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(PMP::construct_point(c.locations.front(), p.mesh),
                                               PMP::construct_point(L.offset_nodes[c.start].location, p.mesh))), 1e-9 * h);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(PMP::construct_point(c.locations.back(), p.mesh),
                                               PMP::construct_point(L.offset_nodes[c.end].location, p.mesh))), 1e-9 * h);
  }
  // every cell boundary is closed cycles of curves, and every curve bounds two cells
  std::vector<int> uses(L.curves.size(), 0);
  for(const auto& cell : L.cells)
  {
    ASSERT_FALSE(cell.boundary.empty());
    for(const auto& cycle : cell.boundary)
    {
      ASSERT_FALSE(cycle.empty());
      for(std::size_t k = 0; k < cycle.size(); ++k)
      {
        const auto& a = L.curves[cycle[k].curve];
        const auto& b = L.curves[cycle[(k + 1) % cycle.size()].curve];
        ++uses[cycle[k].curve];
        if(a.closed) { EXPECT_EQ(cycle.size(), 1u); continue; }
        const std::size_t a_end = cycle[k].reversed ? a.start : a.end;
        const std::size_t b_start = cycle[(k + 1) % cycle.size()].reversed ? b.end : b.start;
        EXPECT_EQ(a_end, b_start) << "open cycle";
      }
    }
  }
  for(std::size_t i = 0; i < uses.size(); ++i) EXPECT_EQ(uses[i], 2) << "curve " << i;
  // two curves come close only near a common offset node
  std::vector<CGAL::Bbox_3> boxes;
  std::vector<std::vector<K::Point_3>> pts(L.curves.size());
  for(std::size_t i = 0; i < L.curves.size(); ++i)
  {
    CGAL::Bbox_3 b;
    for(const auto& l : L.curves[i].locations) { pts[i].push_back(PMP::construct_point(l, p.mesh)); b += pts[i].back().bbox(); }
    boxes.push_back(b);
  }
  auto near_node = [&](const K::Point_3& q, std::size_t i) {
    for(std::size_t o : {L.curves[i].start, L.curves[i].end})
      if(o != Layout::none && CGAL::squared_distance(q, PMP::construct_point(L.offset_nodes[o].location, p.mesh)) < 4 * h * h)
        return true;
    return false;
  };
  for(std::size_t i = 0; i < L.curves.size(); ++i)
    for(std::size_t j = i + 1; j < L.curves.size(); ++j)
    {
      if(!CGAL::do_overlap(boxes[i], boxes[j])) continue;
      for(const K::Point_3& q : pts[i])
      {
        if(near_node(q, i) || near_node(q, j)) continue;
        for(std::size_t k = 0; k + 1 < pts[j].size(); ++k)
          EXPECT_GT(std::sqrt(CGAL::squared_distance(q, K::Segment_3(pts[j][k], pts[j][k + 1]))), 0.1 * h)
            << "curves " << i << " and " << j << " meet away from an offset node";
      }
    }
}

// The parts can be replaced at compile time, e.g. to run the same checks on other data.
#ifndef SMPL_LAYOUT_PARTS
#define SMPL_LAYOUT_PARTS "small_box", "small_bracket", "small_slot", "small_tapered"
#endif
#ifndef SMPL_SPHERE_NODES_PART
#define SMPL_SPHERE_NODES_PART "small_box"
#endif
#ifndef SMPL_VARIABLE_RADIUS_PART
#define SMPL_VARIABLE_RADIUS_PART "small_tapered"
#endif
INSTANTIATE_TEST_SUITE_P(Parts, PatchLayoutOnPart, ::testing::Values(SMPL_LAYOUT_PARTS), test_names::By_parameter());

TEST(PatchLayout, NodeCurvesFollowTheCornerSpheres)
{
  // on the box the node blends are spheres: the node curves run along their border with
  // the fillets
  const cad::Part p = cad::load(SMPL_SPHERE_NODES_PART);
  const Layout L = cad::layout_of(p.mesh).layout;
  const double h = mean_edge_length(p.mesh);
  std::vector<K::Segment_3> sphere_borders;
  for(const auto& s : boundaries(p, cad::NODE_BLEND, {cad::FILLET})) sphere_borders.insert(sphere_borders.end(), s.second.begin(), s.second.end());
  std::size_t node_curves = 0;
  for(const auto& c : L.curves)
  {
    if(c.type != PL::Layout_curve_type::NODE) continue;
    ++node_curves;
    std::vector<double> d;
    for(const auto& l : c.locations) d.push_back(distance_to(PMP::construct_point(l, p.mesh), sphere_borders) / h);
    EXPECT_LT(stats(d).mean, 2.) << "node curve of node " << c.node;
    EXPECT_LT(stats(d).p95, 2.) << "node curve of node " << c.node;
  }
  EXPECT_EQ(node_curves, 2 * p.count(cad::FILLET));
}

TEST(PatchLayout, OffsetDistanceFollowsTheVariableRadius)
{
  // small_tapered has fillets whose radius goes from 0.12 to 0.35 along them: the
  // distance from the feature curve to the face grows with it
  const cad::Part p = cad::load(SMPL_VARIABLE_RADIUS_PART);
  const Layout L = cad::layout_of(p.mesh).layout;
  double largest_ratio = 1;
  for(const auto& c : L.curves)
  {
    if(c.type != PL::Layout_curve_type::OFFSET || c.distance.size() < 3) continue;
    const auto mm = std::minmax_element(c.distance.begin() + 1, c.distance.end() - 1);
    largest_ratio = std::max(largest_ratio, *mm.second / *mm.first);
  }
  // the distance from the middle of a fillet to its tangency line is pi r / 4: it grows
  // with the radius, 0.35 / 0.12 = 2.9 times; the ends near the corners are blurred
  EXPECT_GT(largest_ratio, 1.8);
}

TEST(PatchLayout, OffsetNodesAtTheFaceCornersOfTaperedFillets)
{
  // The offset node of a face at a node is the face's corner: the point where the B-rep
  // plane touches the node blend (a vertex of both in the mesh). small_tapered's fillets
  // change their radius smoothly, slowest at their ends, so their tangency lines bend
  // and a line fitted along the whole fillet misses the corner by more than half an edge.
  const cad::Part p = cad::load(SMPL_VARIABLE_RADIUS_PART);
  const Layout L = cad::layout_of(p.mesh).layout;
  const double h = mean_edge_length(p.mesh);
  std::map<vertex_descriptor, std::set<int>> classes_around;
  for(face_descriptor f : p.mesh.faces())
    for(vertex_descriptor v : CGAL::vertices_around_face(p.mesh.halfedge(f), p.mesh)) classes_around[v].insert(p.brep_class[f]);
  std::vector<K::Point_3> corners;
  for(const auto& v : classes_around)
    if(v.second.count(cad::PLANE) && v.second.count(cad::NODE_BLEND)) corners.push_back(p.mesh.point(v.first));
  ASSERT_FALSE(corners.empty());
  std::vector<double> d;
  for(const auto& o : L.offset_nodes)
  {
    if(o.edge != Layout::none) continue; // the halves of a split, the ends of a corner arc
    const K::Point_3 q = PMP::construct_point(o.location, p.mesh);
    double nearest = std::numeric_limits<double>::infinity();
    for(const K::Point_3& c : corners) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(q, c)));
    d.push_back(nearest / h);
  }
  ASSERT_GE(d.size(), 16u); // of the 8 x 3 face corners, those without an arc
  EXPECT_LT(*std::max_element(d.begin(), d.end()), 0.5) << "edge lengths from the nearest B-rep face corner";
}

TEST(PatchLayout, OffsetNodesAtTheFaceCornersOfANoisyPart)
{
  // small_slot_noisy: vertex noise of 8 % of an edge, fillets of radius 0.2 (four edges).
  // The curvature of a single vertex inside a node blend can dip below the flat
  // threshold there; taken for the face's corner, it put the offset node five edges from
  // it, on the wrong side of the node, and the node patch lost half its area to the
  // fillets. Every offset node (not a half of a split) must lie near a corner of the
  // B-rep plane its region is: a vertex of that plane and of a node blend.
  const cad::Part p = cad::load("small_slot_noisy");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const auto region_map = boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh));
  const Graph graph = PL::compute_feature_graph(p.mesh, region_map);
  const Layout L = PL::compute_patch_layout(p.mesh, graph);
  const double h = mean_edge_length(p.mesh);
  // the B-rep plane of each region: the surface of most of its faces
  std::map<std::size_t, std::map<int, std::size_t>> votes;
  for(face_descriptor f : p.mesh.faces()) ++votes[region[f]][p.surface[f]];
  std::map<std::size_t, int> plane_of;
  for(const auto& v : votes)
    plane_of[v.first] = std::max_element(v.second.begin(), v.second.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
  std::map<vertex_descriptor, std::set<int>> planes_at;
  std::set<vertex_descriptor> on_node_blend;
  for(face_descriptor f : p.mesh.faces())
    for(vertex_descriptor v : CGAL::vertices_around_face(p.mesh.halfedge(f), p.mesh))
    {
      if(p.brep_class[f] == cad::PLANE) planes_at[v].insert(p.surface[f]);
      if(p.brep_class[f] == cad::NODE_BLEND) on_node_blend.insert(v);
    }
  std::size_t checked = 0;
  double worst = 0;
  for(const auto& o : L.offset_nodes)
  {
    if(o.edge != Layout::none) continue;
    const K::Point_3 q = PMP::construct_point(o.location, p.mesh);
    double nearest = std::numeric_limits<double>::infinity();
    for(const auto& v : planes_at)
      if(v.second.count(plane_of[o.region]) && on_node_blend.count(v.first))
        nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(q, p.mesh.point(v.first))));
    worst = std::max(worst, nearest / h);
    ++checked;
  }
  EXPECT_GE(checked, 40u); // 16 nodes of three regions, some merged
  // within the blur of one node blend: a vertex inside the blend taken for flat is edges off
  EXPECT_LT(worst, 1.5) << "edge lengths from the nearest corner of the region's B-rep plane";
}

TEST(PatchLayout, OffsetCurvesOfANoisyPartNotBiasedIntoTheFillets)
{
  // fine_noisy_box: fillets of radius 0.3 (seven edges), vertex noise of 9 % of an edge.
  // A ray ends where the curvature falls below half the height of the step; the largest
  // value along the ray lies above the ridge by the noise, and taken for the height it
  // put the offset curves 0.13 edges into the fillets on average (the node patches
  // shrink with them). Measured in the middle three fifths of each offset curve, away
  // from the node blends: the signed distance to the tangency line of the B-rep, positive
  // in the fillet.
  const cad::Part p = cad::load("fine_noisy_box");
  const Layout L = cad::layout_of(p.mesh).layout;
  const double h = mean_edge_length(p.mesh);
  std::vector<K::Segment_3> tangency_lines;
  for(const auto& s : boundaries(p, cad::PLANE, {cad::FILLET})) tangency_lines.insert(tangency_lines.end(), s.second.begin(), s.second.end());
  double sum = 0;
  std::size_t n = 0;
  for(const auto& c : L.curves)
  {
    if(c.type != PL::Layout_curve_type::OFFSET) continue;
    const std::size_t m = c.locations.size();
    for(std::size_t i = m / 5; i < m - m / 5; ++i)
    {
      const int cls = p.brep_class[c.locations[i].first];
      if(cls != cad::PLANE && cls != cad::FILLET) continue;
      const double d = distance_to(PMP::construct_point(c.locations[i], p.mesh), tangency_lines) / h;
      sum += cls == cad::FILLET ? d : -d;
      ++n;
    }
  }
  ASSERT_GT(n, 300u);
  // a bias of a tenth of an edge shrinks the node patches by several percent of their area
  EXPECT_LT(std::abs(sum / double(n)), 0.1) << "mean signed distance in edge lengths, positive in the fillets";
}

TEST(PatchLayout, ShallowRidgeOffsetCurvesOnItsTangencyLines)
{
  // small_gable's ridge fillet joins two roof planes 19 degrees apart: it is 0.066 wide,
  // 1.3 edges, narrower than the blur of the curvature, whose half height lies a quarter
  // to a third of an edge outside its tangency lines (on average along the curve). Its
  // offset curves must follow them.
  const cad::Part p = cad::load("small_gable");
  const Layout_run r = cad::layout_of(p.mesh);
  const double h = mean_edge_length(p.mesh);
  // the planes' normals, from the B-rep faces
  std::map<int, K::Vector_3> normal;
  for(face_descriptor f : p.mesh.faces())
    if(p.brep_class[f] == cad::PLANE)
    {
      const auto& it = normal.emplace(p.surface[f], K::Vector_3(0, 0, 0)).first;
      it->second = it->second + PMP::compute_face_normal(f, p.mesh) * CGAL::to_double(PMP::face_area(f, p.mesh));
    }
  const auto plane_borders = boundaries(p, cad::PLANE, {cad::FILLET, cad::NODE_BLEND});
  std::size_t ridge_curves = 0;
  for(const auto& c : r.layout.curves)
  {
    if(c.type != PL::Layout_curve_type::OFFSET) continue;
    const auto& edge = r.graph.edges[c.edge];
    K::Vector_3 a = normal.at(plane_of_region(p, r.graph, edge.left_region)), b = normal.at(plane_of_region(p, r.graph, edge.right_region));
    const double angle = std::acos(a * b / std::sqrt(a.squared_length() * b.squared_length())) * 180 / M_PI;
    if(angle > 30) continue; // not the ridge
    ++ridge_curves;
    std::vector<double> d;
    for(const auto& l : c.locations) d.push_back(distance_to(PMP::construct_point(l, p.mesh), plane_borders.at(plane_of_region(p, r.graph, c.region))) / h);
    EXPECT_LT(stats(d).mean, 0.15) << "edge lengths from the tangency line";
  }
  EXPECT_EQ(ridge_curves, 2u);
}

TEST(PatchLayout, MirroredConvolutionKeepsEndsAndLines)
{
  // mirrored at both ends, a linear function is unchanged by a symmetric kernel
  std::vector<double> line;
  for(int k = 0; k <= 40; ++k) line.push_back(0.3 + 0.01 * k);
  const auto out = PL::internal::convolve_with_hat(line, 15., false);
  for(std::size_t k = 0; k < line.size(); ++k) EXPECT_NEAR(out[k], line[k], 1e-12);
  // a spike is smoothed, the ends are kept
  std::vector<double> spiky(41, 1.);
  spiky[0] = 0.5;
  spiky[40] = 2.;
  spiky[20] = 5.;
  const auto s = PL::internal::convolve_with_hat(spiky, 10., false);
  EXPECT_EQ(s.front(), 0.5);
  EXPECT_EQ(s.back(), 2.);
  EXPECT_LT(s[20], 2.);
  // periodic: a constant stays, the mean is kept
  std::vector<double> loop(30, 1.);
  loop[7] = 4.;
  const auto c = PL::internal::convolve_with_hat(loop, 5., true);
  double sum = 0, sum_in = 0;
  for(std::size_t k = 0; k < loop.size(); ++k) { sum += c[k]; sum_in += loop[k]; }
  EXPECT_NEAR(sum, sum_in, 1e-9);
  EXPECT_LT(c[7], 2.);
}

TEST(PatchLayout, BadParametersThrow)
{
  const cad::Part p = cad::load("demo_box");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const Graph g = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh)));
  const auto curves = PL::smooth_feature_curves(p.mesh, g);
  EXPECT_THROW(PL::compute_patch_layout(p.mesh, g, curves, CGAL::parameters::convolution_support(0.)), PL::Invalid_input);
  EXPECT_THROW(PL::compute_patch_layout(p.mesh, g, curves, CGAL::parameters::node_split_angle(200.)), PL::Invalid_input);
  std::vector<PL::Feature_curve<Mesh, K::FT>> too_few(curves.begin(), curves.end() - 1);
  EXPECT_THROW(PL::compute_patch_layout(p.mesh, g, too_few), PL::Invalid_input);
}

// The same curves, point by point (face and barycentric coordinates), and as many cells.
void expect_same_layout(const Layout& a, const Layout& b)
{
  ASSERT_EQ(a.curves.size(), b.curves.size());
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for(std::size_t i = 0; i < a.curves.size(); ++i)
  {
    ASSERT_EQ(a.curves[i].locations.size(), b.curves[i].locations.size()) << "curve " << i;
    for(std::size_t k = 0; k < a.curves[i].locations.size(); ++k)
    {
      EXPECT_EQ(a.curves[i].locations[k].first, b.curves[i].locations[k].first) << "curve " << i;
      EXPECT_EQ(a.curves[i].locations[k].second, b.curves[i].locations[k].second) << "curve " << i;
    }
  }
}

TEST(PatchLayout, GraphWithoutFaceRegionsGivesTheSameLayout)
{
  // the graph keeps the regions of the faces it was computed with; a graph without them
  // (assembled by hand) gets them recovered from its edges and initial faces: the same
  // layout. Labels of the wrong size are refused.
  const cad::Part p = cad::load("small_bracket");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const auto region_map = boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh));
  const Graph g = PL::compute_feature_graph(p.mesh, region_map);
  ASSERT_EQ(g.face_regions, region);
  const auto curves = PL::smooth_feature_curves(p.mesh, g);
  const Layout own = PL::compute_patch_layout(p.mesh, g, curves);
  Graph without = g;
  without.face_regions.clear();
  const Layout recovered = PL::compute_patch_layout(p.mesh, without, curves);
  expect_same_layout(own, recovered);
  Graph wrong_size = g;
  wrong_size.face_regions.pop_back();
  EXPECT_THROW(PL::compute_patch_layout(p.mesh, wrong_size, curves), PL::Invalid_input);
}

TEST(PatchLayout, OffsetNodesSplitWhereFeatureEdgesRunStraightOn)
{
  // flat_gable's two roof fillets meet the front (and the back) face at 172 degrees:
  // their tangency lines cross at 8 degrees, the corner is lost in the blur, and the
  // front face's offset node is split in two (paper, figure 7 right), joined by a node
  // curve; at the other corners (90 degrees) it is not
  const cad::Part p = cad::load("flat_gable");
  const Layout L = cad::layout_of(p.mesh).layout;
  std::size_t halves = 0, split_curves = 0;
  for(const auto& o : L.offset_nodes) halves += (o.edge != Layout::none);
  for(const auto& c : L.curves) split_curves += (c.type == PL::Layout_curve_type::NODE && c.edge == Layout::none);
  EXPECT_EQ(halves, 4u);
  EXPECT_EQ(split_curves, 2u);
  EXPECT_EQ(L.number_of_cells(PL::Cell_type::NODE_PATCH), p.count(cad::NODE_BLEND));
}

TEST(PatchLayout, ClearCornerAboveTheSplitAngleIsNotSplit)
{
  // small_gable's roof fillets meet the front face at 160 degrees, above the split angle,
  // but their tangency lines cross at a clear 20 degrees: the B-rep node blend touches
  // the face at one point, the corner, and so does the node patch: the offset node is
  // not split, and lies at the corner
  const cad::Part p = cad::load("small_gable");
  const Layout L = cad::layout_of(p.mesh).layout;
  const double h = mean_edge_length(p.mesh);
  for(const auto& o : L.offset_nodes) EXPECT_EQ(o.edge, Layout::none) << "a split offset node";
  // the B-rep corners at the ridge's ends: vertices of a plane and a node blend there
  std::map<vertex_descriptor, std::set<int>> classes_around;
  for(face_descriptor f : p.mesh.faces())
    for(vertex_descriptor v : CGAL::vertices_around_face(p.mesh.halfedge(f), p.mesh)) classes_around[v].insert(p.brep_class[f]);
  std::size_t corners = 0;
  for(const auto& v : classes_around)
  {
    const K::Point_3& c = p.mesh.point(v.first);
    if(!v.second.count(cad::PLANE) || !v.second.count(cad::NODE_BLEND) || std::abs(c.x() - 1.5) > 1e-6 || c.z() > 1.1) continue;
    ++corners; // the front and back faces' corners below the ridge
    double nearest = std::numeric_limits<double>::infinity();
    for(const auto& o : L.offset_nodes) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(PMP::construct_point(o.location, p.mesh), c)));
    EXPECT_LT(nearest / h, 0.5) << "edge lengths from the corner at " << c;
  }
  EXPECT_EQ(corners, 2u);
}

TEST(PatchLayout, ParallelRayShootingEqualsSequential)
{
  // the offset curves (ray shooting) run in parallel with Parallel_tag: same layout
  const cad::Part p = cad::load("small_bracket");
  std::vector<std::size_t> region(p.mesh.number_of_faces());
  const auto graph = PL::compute_feature_graph(p.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, p.mesh)));
  const auto curves = PL::smooth_feature_curves(p.mesh, graph);
  const auto seq = PL::compute_patch_layout(p.mesh, graph, curves);
  const auto par = PL::compute_patch_layout(p.mesh, graph, curves, CGAL::parameters::concurrency_tag(CGAL::Parallel_tag()));
  expect_same_layout(par, seq);
}
