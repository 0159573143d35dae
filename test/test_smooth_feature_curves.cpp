// Smoothed feature curves against the B-rep: they stay in their fillet and run along its
// axis; their contract: ends at the nodes, vertices on the mesh, monotone energy, loops.

#include "analytic_surfaces.h"
#include "cad_parts.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/extract_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>

#include "aabb_compat.h"
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include "test_names.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
using cad::Mesh;
typedef cad::K K;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;
typedef PL::Feature_graph<Mesh> Graph;
typedef PL::Feature_curve<Mesh, K::FT> Curve;

namespace {

struct Smoothed
{
  Graph graph;
  std::vector<std::size_t> region;
  std::vector<Curve> curves;
};

template <class NP>
Smoothed smooth(const Mesh& m, const NP& np)
{
  Smoothed s;
  s.region.resize(m.number_of_faces());
  s.graph = PL::compute_feature_graph(m, boost::make_iterator_property_map(s.region.begin(), get(boost::face_index, m)));
  s.curves = PL::smooth_feature_curves(m, s.graph, np);
  return s;
}
Smoothed smooth(const Mesh& m) { return smooth(m, CGAL::parameters::default_values()); }

std::vector<K::Point_3> points_of(const Mesh& m, const Curve& c)
{
  std::vector<K::Point_3> p;
  for(const auto& l : c.locations) p.push_back(PMP::construct_point(l, m));
  return p;
}

double diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

// Per B-rep fillet of a part: its axis (the cross product of the normals of the two
// planes it joins; the fillets of the shipped parts are cylinders) and the mean normal
// of its faces near a point (the B-rep normal, up to the noise of the mesh).
struct Fillets
{
  const cad::Part& part;
  std::map<int, K::Vector_3> axis;

  explicit Fillets(const cad::Part& p) : part(p)
  {
    std::map<int, K::Vector_3> plane_normal;
    for(face_descriptor f : p.mesh.faces())
      if(p.brep_class[f] == cad::PLANE)
      {
        // (a default-constructed Vector_3 is uninitialised: start the sum from zero)
        auto it = plane_normal.emplace(p.surface[f], K::Vector_3(0, 0, 0)).first;
        it->second = it->second + PMP::compute_face_normal(f, p.mesh);
      }
    std::map<int, std::set<int>> planes;
    for(auto h : p.mesh.halfedges())
    {
      const face_descriptor a = p.mesh.face(h), b = p.mesh.face(p.mesh.opposite(h));
      if(a != Mesh::null_face() && b != Mesh::null_face() && p.brep_class[a] == cad::FILLET && p.brep_class[b] == cad::PLANE)
        planes[p.surface[a]].insert(p.surface[b]);
    }
    for(const auto& fp : planes)
    {
      K::Vector_3 a = CGAL::cross_product(plane_normal[*fp.second.begin()], plane_normal[*fp.second.rbegin()]);
      axis[fp.first] = a / std::sqrt(a.squared_length());
    }
  }

  K::Vector_3 normal_near(int fillet, const K::Point_3& q, double radius) const
  {
    K::Vector_3 n(0, 0, 0);
    for(face_descriptor f : part.mesh.faces())
    {
      if(part.surface[f] != fillet) continue;
      const auto h = part.mesh.halfedge(f);
      const K::Point_3 c = CGAL::centroid(part.mesh.point(part.mesh.source(h)), part.mesh.point(part.mesh.target(h)),
                                          part.mesh.point(part.mesh.target(part.mesh.next(h))));
      if(CGAL::squared_distance(c, q) < radius * radius) n = n + PMP::compute_face_normal(f, part.mesh);
    }
    return n / std::sqrt(n.squared_length());
  }
};

struct Along_fillet
{
  int fillet = -1;            // the B-rep fillet the curve runs in (-1: none)
  double mean_angle_deg = 0;  // between its segments (in the fillet's tangent plane) and the axis
  std::size_t off_fillet = 0; // vertices neither in the fillet nor in a node blend
};

// The angle of each segment that starts in a fillet face, measured in the tangent plane
// of the B-rep fillet (the component along the surface normal is the noise of the mesh
// the curve lies on, not a deviation from the axis).
Along_fillet along_fillet(const Fillets& fillets, const Mesh& m, const Curve& c, double h)
{
  const cad::Part& p = fillets.part;
  std::map<int, std::size_t> votes;
  for(const auto& l : c.locations)
    if(p.brep_class[l.first] == cad::FILLET) ++votes[p.surface[l.first]];
  Along_fillet r;
  std::size_t best = 0;
  for(const auto& v : votes) if(v.second > best) { best = v.second; r.fillet = v.first; }
  if(r.fillet < 0) return r;
  const K::Vector_3 axis = fillets.axis.at(r.fillet);
  const std::vector<K::Point_3> pts = points_of(m, c);
  double sum = 0;
  std::size_t n = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const face_descriptor f = c.locations[i].first;
    if(p.brep_class[f] == cad::NODE_BLEND) continue;
    if(p.surface[f] != r.fillet) { ++r.off_fillet; continue; }
    if(i + 1 == pts.size()) continue;
    const K::Vector_3 nn = fillets.normal_near(r.fillet, CGAL::midpoint(pts[i], pts[i + 1]), 3 * h);
    K::Vector_3 d = pts[i + 1] - pts[i];
    d = d - (d * nn) * nn;
    sum += std::acos(std::min(1., std::abs(d * axis) / std::sqrt(d.squared_length()))) * 180 / M_PI;
    ++n;
  }
  r.mean_angle_deg = n > 0 ? sum / double(n) : 0;
  return r;
}

// The same angle for the edge-based curve of an edge, along the given fillet: over its
// mesh edges whose ends touch no node blend face.
double edge_based_angle(const Fillets& fillets, const Graph& g, std::size_t e, int fillet)
{
  const cad::Part& p = fillets.part;
  const Mesh& m = p.mesh;
  auto in_node_blend = [&](vertex_descriptor v) {
    for(face_descriptor f : faces_around_target(m.halfedge(v), m))
      if(f != Mesh::null_face() && p.brep_class[f] == cad::NODE_BLEND) return true;
    return false;
  };
  const K::Vector_3 axis = fillets.axis.at(fillet);
  double sum = 0;
  std::size_t n = 0;
  const std::vector<vertex_descriptor> vs = g.edge_vertices(e, m);
  for(std::size_t i = 0; i + 1 < vs.size(); ++i)
  {
    if(in_node_blend(vs[i]) || in_node_blend(vs[i + 1])) continue;
    const K::Vector_3 d = m.point(vs[i + 1]) - m.point(vs[i]);
    sum += std::acos(std::min(1., std::abs(d * axis) / std::sqrt(d.squared_length()))) * 180 / M_PI;
    ++n;
  }
  return n > 0 ? sum / double(n) : 0;
}

double mean_edge_length(const Mesh& m)
{
  double s = 0;
  for(auto e : m.edges()) s += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return s / double(m.number_of_edges());
}

void expect_curves_follow_fillets(const cad::Part& p, double max_mean_angle_deg)
{
  const Smoothed s = smooth(p.mesh);
  const Fillets fillets(p);
  const double h = mean_edge_length(p.mesh);
  ASSERT_EQ(s.curves.size(), s.graph.edges.size());
  std::size_t checked = 0;
  double smooth_sum = 0, raw_sum = 0;
  for(const Curve& c : s.curves)
  {
    const Along_fillet a = along_fillet(fillets, p.mesh, c, h);
    ASSERT_GE(a.fillet, 0) << "curve " << c.edge << " runs in no fillet";
    EXPECT_EQ(a.off_fillet, 0u) << "curve " << c.edge << " leaves its fillet " << a.fillet;
    EXPECT_LT(a.mean_angle_deg, max_mean_angle_deg) << "curve " << c.edge << " on fillet " << a.fillet;
    smooth_sum += a.mean_angle_deg;
    raw_sum += edge_based_angle(fillets, s.graph, c.edge, a.fillet);
    ++checked;
  }
  EXPECT_EQ(checked, p.count(cad::FILLET));
  // the edge-based curves are far from the axis (a mesher may align a few with it)
  ::testing::Test::RecordProperty("mean_angle_smoothed_deg", std::to_string(smooth_sum / double(checked)));
  ::testing::Test::RecordProperty("mean_angle_edge_based_deg", std::to_string(raw_sum / double(checked)));
  EXPECT_GT(raw_sum / double(checked), max_mean_angle_deg) << p.name;
  EXPECT_GT(raw_sum, 4 * smooth_sum) << p.name;
}

} // namespace

class SmoothedCurvesOnPart : public ::testing::TestWithParam<const char*> {};

TEST_P(SmoothedCurvesOnPart, StayInTheirFilletAlongItsAxis)
{
  expect_curves_follow_fillets(cad::load(GetParam()), 3.);
}

// The parts can be replaced at compile time, e.g. to run the same checks on other data.
#ifndef SMPL_SMOOTHING_PARTS
#define SMPL_SMOOTHING_PARTS "small_box", "small_bracket", "small_slot"
#endif
#ifndef SMPL_NOISY_PART
#define SMPL_NOISY_PART "small_box_noisy"
#endif
INSTANTIATE_TEST_SUITE_P(Parts, SmoothedCurvesOnPart, ::testing::Values(SMPL_SMOOTHING_PARTS), test_names::By_parameter());

TEST(SmoothedCurves, NoisyPartWithinFiveDegrees)
{
  expect_curves_follow_fillets(cad::load(SMPL_NOISY_PART), 5.);
}

TEST(SmoothedCurves, EndAtNodesLieOnMeshAndDecreaseEnergy)
{
  const cad::Part p = cad::load("small_bracket");
  const Smoothed s = smooth(p.mesh);
  const double diag = diagonal(p.mesh);
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  CGAL::AABB_tree<aabb::Traits<K, Primitive>> tree(faces(p.mesh).first, faces(p.mesh).second, p.mesh);
  tree.accelerate_distance_queries();
  double raw_total = 0, smooth_total = 0;
  for(const Curve& c : s.curves)
  {
    const Graph::Edge& e = s.graph.edges[c.edge];
    const std::vector<K::Point_3> pts = points_of(p.mesh, c);
    ASSERT_GE(pts.size(), 2u);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(pts.front(), p.mesh.point(s.graph.nodes[e.source_node].vertex))), 1e-12 * diag);
    EXPECT_LT(std::sqrt(CGAL::squared_distance(pts.back(), p.mesh.point(s.graph.nodes[e.target_node].vertex))), 1e-12 * diag);
    for(const K::Point_3& q : pts) ASSERT_LT(std::sqrt(tree.squared_distance(q)), 1e-9 * diag);
    ASSERT_GE(c.energy.size(), 2u);
    for(std::size_t k = 1; k < c.energy.size(); ++k) EXPECT_LE(c.energy[k], c.energy[k - 1]);
    // halved, or aligned already: the energy per length is the mean sin^2 of the angle to
    // the field, what is left of it sits in the node blends at the ends, where the field
    // has no direction (a curve the growing already drew along its fillet cannot halve it)
    double length = 0;
    for(std::size_t k = 1; k < pts.size(); ++k) length += std::sqrt(CGAL::squared_distance(pts[k - 1], pts[k]));
    EXPECT_TRUE(c.energy.back() < 0.5 * c.energy.front() || c.energy.back() < 0.1 * length)
      << "curve " << c.edge << ": " << c.energy.front() << " -> " << c.energy.back() << " over " << length;
    raw_total += c.energy.front();
    smooth_total += c.energy.back();
  }
  EXPECT_LT(smooth_total, 0.15 * raw_total);
}

TEST(SmoothedCurves, ClosedLoopsAreSmoothedAsLoops)
{
  // A torus split into its upper and lower halves: the two boundaries are closed
  // feature edges, the outer and the inner equator, which are integral curves of d_min.
  const analytic::Torus torus;
  const Mesh m = torus.mesh(20000);
  std::vector<std::size_t> region(m.number_of_faces());
  for(face_descriptor f : m.faces())
  {
    const auto h = m.halfedge(f);
    region[f] = CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))).z() > 0 ? 0 : 1;
  }
  const Graph g = PL::extract_feature_graph_from_partition(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m)));
  ASSERT_EQ(g.edges.size(), 2u);
  const std::vector<Curve> curves = PL::smooth_feature_curves(m, g);
  const double h = mean_edge_length(m);
  for(const Curve& c : curves)
  {
    EXPECT_TRUE(c.closed);
    const std::vector<K::Point_3> pts = points_of(m, c);
    double max_z = 0, raw_max_z = 0;
    for(const K::Point_3& q : pts) max_z = std::max(max_z, std::abs(q.z()));
    for(const auto& l : PL::edge_based_feature_curve(m, g, c.edge).locations)
      raw_max_z = std::max(raw_max_z, std::abs(PMP::construct_point(l, m).z()));
    EXPECT_LT(max_z, 0.25 * h) << "loop " << c.edge << " is not on its equator";
    EXPECT_GT(raw_max_z, max_z);
    for(std::size_t k = 1; k < c.energy.size(); ++k) EXPECT_LE(c.energy[k], c.energy[k - 1]);
    // the energy keeps a length term where the field is not a cylinder's (1 - w > 0 on a torus)
    EXPECT_LT(c.energy.back(), 0.25 * c.energy.front());
  }
}

TEST(SmoothedCurves, ZeroStepsGivesEdgeBasedCurvesAndBadStepThrows)
{
  const cad::Part p = cad::load("small_box");
  const Smoothed s = smooth(p.mesh, CGAL::parameters::number_of_smoothing_steps(0));
  for(const Curve& c : s.curves)
  {
    const Curve raw = PL::edge_based_feature_curve(p.mesh, s.graph, c.edge);
    ASSERT_EQ(c.locations.size(), raw.locations.size());
    EXPECT_EQ(c.energy.size(), 1u);
  }
  EXPECT_THROW(PL::smooth_feature_curves(p.mesh, s.graph, CGAL::parameters::smoothing_step_size(0.)), PL::Invalid_input);
  EXPECT_THROW(PL::smooth_feature_curves(p.mesh, s.graph, CGAL::parameters::smoothing_step_size(-1.)), PL::Invalid_input);
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(SmoothedCurves, ParallelEqualsSequential)
{
  const cad::Part p = cad::load("small_box");
  const Smoothed seq = smooth(p.mesh);
  const std::vector<Curve> par = PL::smooth_feature_curves(p.mesh, seq.graph, CGAL::parameters::concurrency_tag(CGAL::Parallel_tag()));
  ASSERT_EQ(par.size(), seq.curves.size());
  for(std::size_t i = 0; i < par.size(); ++i)
  {
    ASSERT_EQ(par[i].locations.size(), seq.curves[i].locations.size());
    for(std::size_t k = 0; k < par[i].locations.size(); ++k)
    {
      EXPECT_EQ(par[i].locations[k].first, seq.curves[i].locations[k].first);
      EXPECT_EQ(par[i].locations[k].second, seq.curves[i].locations[k].second);
    }
  }
}
#endif
