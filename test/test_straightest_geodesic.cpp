// The straightest-geodesic walker on surfaces whose geodesics are known: straight lines
// on a plane, the rulings and the circles of a cylinder.

#include "analytic_surfaces.h"

#include <CGAL/Surface_mesh_patch_layout/internal/feature_polyline.h>
#include <CGAL/Surface_mesh_patch_layout/internal/straightest_geodesic.h>

#include "aabb_compat.h"
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
using analytic::K;
using analytic::Mesh;
typedef PL::internal::Straightest_geodesic<Mesh, Mesh::Property_map<Mesh::Vertex_index, K::Point_3>, double> Walker;
typedef PL::internal::Vec3 Vec3;

namespace {

PMP::Face_location<Mesh, double> locate(const Mesh& m, const K::Point_3& p)
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  CGAL::AABB_tree<aabb::Traits<K, Primitive>> tree;
  PMP::build_AABB_tree(m, tree);
  return PMP::locate_with_AABB_tree(p, tree, m);
}

auto always = [](Mesh::Face_index) { return true; };

// A square [0, n]^2 of unit squares split into triangles, vertices jittered (or not).
Mesh plane(std::size_t n, double jitter, unsigned seed)
{
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  CGAL::make_grid(n, n, m, [&](std::size_t i, std::size_t j) {
    const bool border = i == 0 || j == 0 || i == n || j == n;
    return K::Point_3(double(i) + (border ? 0 : u(rng)), double(j) + (border ? 0 : u(rng)), 0);
  }, true);
  return m;
}

using PL::internal::distance_to_line;

} // namespace

TEST(StraightestGeodesic, StraightOnAPlane)
{
  for(double jitter : {0., 0.3}) // the regular grid sends rays through vertices
  {
    const Mesh m = plane(20, jitter, 5);
    const Walker walker(m, m.points());
    for(double angle : {0., 0.3, M_PI / 4, 1.0, M_PI / 2})
    {
      const Vec3 a(2.3, 1.7, 0), dir(std::cos(angle), std::sin(angle), 0);
      const auto path = walker.walk(locate(m, K::Point_3(a.x, a.y, a.z)), dir, 15., always);
      ASSERT_GE(path.points.size(), 2u);
      EXPECT_NEAR(path.points.back().length, 15., 1e-9);
      for(const auto& pp : path.points) EXPECT_LT(distance_to_line(pp.point, a, dir), 1e-9) << "jitter " << jitter << " angle " << angle;
      EXPECT_NEAR(PL::internal::distance(path.points.back().point, a + dir * 15.), 0., 1e-9);
    }
  }
}

TEST(StraightestGeodesic, ThroughAVertexOfAFlatFan)
{
  // aimed exactly at a grid vertex: the path must leave it straight on (half the total
  // angle of 2 pi on either side)
  const Mesh m = plane(10, 0., 1);
  const Walker walker(m, m.points());
  const Vec3 a(1.5, 5., 0), dir(1, 0, 0); // along y = 5, through the vertices (2,5), (3,5), ...
  const auto path = walker.walk(locate(m, K::Point_3(1.5, 5., 0)), Vec3(1, 0.0, 0), 7., always);
  for(const auto& pp : path.points) EXPECT_LT(std::abs(pp.point.y - 5.), 1e-9);
  EXPECT_NEAR(path.points.back().point.x, 8.5, 1e-9);
  // and diagonally through vertices of the triangulated squares
  const auto diag = walker.walk(locate(m, K::Point_3(1., 1., 0)), Vec3(1, 1, 0), 8., always);
  for(const auto& pp : diag.points) EXPECT_LT(std::abs(pp.point.x - pp.point.y), 1e-9);
}

TEST(StraightestGeodesic, StopsOnTheBorder)
{
  const Mesh m = plane(5, 0.2, 2);
  const Walker walker(m, m.points());
  const auto path = walker.walk(locate(m, K::Point_3(2.5, 2.5, 0)), Vec3(1, 0.2, 0), 100., always);
  EXPECT_TRUE(path.hit_border);
  EXPECT_NEAR(path.points.back().point.x, 5., 1e-9);
}

TEST(StraightestGeodesic, CylinderRulingsAndCircles)
{
  const analytic::Cylinder cyl; // r = 1, z in [0, 4]
  const Mesh m = cyl.mesh(20000);
  const Walker walker(m, m.points());
  const K::Point_3 start(1, 0, 1.2);
  const auto loc = locate(m, start);
  // along the axis: stays on its ruling (within the chord error of the facets)
  double h = 0;
  for(auto e : m.edges()) h += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  h /= double(m.number_of_edges());
  const auto up = walker.walk(loc, Vec3(0, 0, 1), 2.5, always);
  for(const auto& pp : up.points)
  {
    const double angle = std::atan2(pp.point.y, pp.point.x);
    EXPECT_LT(std::abs(angle), 0.05 * h) << "left its ruling at z = " << pp.point.z;
  }
  EXPECT_NEAR(up.points.back().point.z, 1.2 + 2.5, 0.01);
  // around: after one circumference (2 pi r) it is back at its start, within 1 %
  const double circumference = 2 * M_PI * cyl.r;
  const auto around = walker.walk(loc, Vec3(0, 1, 0), circumference, always);
  const Vec3 end = around.points.back().point;
  EXPECT_LT(PL::internal::distance(end, Vec3(1, 0, 1.2)), 0.01 * circumference);
  for(const auto& pp : around.points) EXPECT_NEAR(pp.point.z, 1.2, 0.01 * circumference);
}
