// Accuracy of the principal curvature estimator against closed-form values on
// irregularly meshed analytic surfaces, and its contract (order, sign, scale, errors).

#include "analytic_surfaces.h"
#include "cad_parts.h"

#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/generators.h>

#include "test_names.h"

#include <CGAL/version.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
using analytic::K;
using analytic::Mesh;
typedef PL::Principal_curvatures<K> Curvatures;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;

namespace {

// The vertex property map `name` that an earlier call added to m (CGAL 6 returns an
// optional map where 5.x returned a pair).
template <class T, class SurfaceMesh>
auto existing_vertex_map(const SurfaceMesh& m, const std::string& name)
{
#if CGAL_VERSION_NR >= 1060000000
  return *m.template property_map<typename SurfaceMesh::Vertex_index, T>(name);
#else
  return m.template property_map<typename SurfaceMesh::Vertex_index, T>(name).first;
#endif
}


double median(std::vector<double> v)
{
  if(v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double angle_deg(const K::Vector_3& a, const K::Vector_3& b) // between lines
{
  const double c = std::abs(a * b) / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos(std::min(1., c)) * 180 / M_PI;
}

struct Errors
{
  double k_max, k_min, d_min_deg; // medians; curvature errors relative to `k_ref`
};

template <class Surface, class Keep>
Errors vertex_errors(const Surface& s, const Mesh& m, double k_ref, const Keep& keep)
{
  auto curv = existing_vertex_map<Curvatures>(m, "v:curvatures");
  std::vector<double> ek_max, ek_min, ang;
  for(vertex_descriptor v : m.vertices())
  {
    if(!keep(m.point(v))) continue;
    const analytic::Exact_curvature ex = s.curvature(m.point(v));
    const Curvatures& c = curv[v];
    ek_max.push_back(std::abs(CGAL::to_double(c.k_max) - ex.k_max) / k_ref);
    ek_min.push_back(std::abs(CGAL::to_double(c.k_min) - ex.k_min) / k_ref);
    if(ex.d_min.squared_length() > 0) ang.push_back(angle_deg(c.d_min, ex.d_min));
  }
  return {median(ek_max), median(ek_min), ang.empty() ? 0. : median(ang)};
}

Mesh with_curvatures(Mesh m)
{
  auto curv = m.add_property_map<vertex_descriptor, Curvatures>("v:curvatures").first;
  PL::estimate_vertex_principal_curvatures(m, curv);
  return m;
}

bool everywhere(const K::Point_3&) { return true; }

} // namespace

class TorusAccuracy : public ::testing::TestWithParam<std::size_t> {};

TEST_P(TorusAccuracy, MedianErrorsBelowFivePercentAndFiveDegrees)
{
  const analytic::Torus torus; // R = 2, r = 0.5
  const Mesh m = with_curvatures(torus.mesh(GetParam()));
  ASSERT_GT(m.number_of_faces(), 0.8 * GetParam());
  ASSERT_LT(m.number_of_faces(), 1.2 * GetParam());
  ASSERT_TRUE(CGAL::is_closed(m));
  const Errors e = vertex_errors(torus, m, 1 / torus.r, everywhere);
  RecordProperty("k_max_error", std::to_string(e.k_max));
  EXPECT_LT(e.k_max, 0.05);
  EXPECT_LT(e.k_min, 0.05);
  EXPECT_LT(e.d_min_deg, 5.);
}

INSTANTIATE_TEST_SUITE_P(Sizes, TorusAccuracy, ::testing::Values(20000, 100000), test_names::By_parameter());

TEST(PrincipalCurvatures, CylinderAwayFromBorder)
{
  const analytic::Cylinder cyl; // r = 1, height 4
  const Mesh m = with_curvatures(cyl.mesh(30000));
  const Errors e = vertex_errors(cyl, m, 1 / cyl.r,
                                 [&](const K::Point_3& p) { return p.z() > 0.5 && p.z() < cyl.height - 0.5; });
  EXPECT_LT(e.k_max, 0.05);
  EXPECT_LT(e.k_min, 0.05);
  EXPECT_LT(e.d_min_deg, 5.);
}

TEST(PrincipalCurvatures, SphereIsUmbilicAndConvex)
{
  const analytic::Sphere sphere;
  const Mesh m = with_curvatures(sphere.mesh(30000));
  const Errors e = vertex_errors(sphere, m, 1 / sphere.r, everywhere);
  EXPECT_LT(e.k_max, 0.05);
  EXPECT_LT(e.k_min, 0.05);
}

TEST(PrincipalCurvatures, OrderedUnitOrthogonalTangentDirections)
{
  const analytic::Torus torus;
  const Mesh m = with_curvatures(torus.mesh(20000));
  auto curv = existing_vertex_map<Curvatures>(m, "v:curvatures");
  for(vertex_descriptor v : m.vertices())
  {
    const Curvatures& c = curv[v];
    ASSERT_GE(std::abs(c.k_max), std::abs(c.k_min));
    ASSERT_NEAR(c.d_max.squared_length(), 1., 1e-9);
    ASSERT_NEAR(c.d_min.squared_length(), 1., 1e-9);
    ASSERT_NEAR(c.d_max * c.d_min, 0., 1e-9);
    const K::Vector_3 n = torus.normal(m.point(v));
    ASSERT_LT(std::abs(c.d_min * n), std::sin(5 * M_PI / 180)); // tangent, within 5 degrees
    ASSERT_LT(std::abs(c.d_max * n), std::sin(5 * M_PI / 180));
  }
}

TEST(PrincipalCurvatures, SignFollowsOrientation)
{
  const analytic::Sphere sphere;
  Mesh m = sphere.mesh(5000);
  Mesh inside_out = m;
  CGAL::Polygon_mesh_processing::reverse_face_orientations(inside_out);
  m = with_curvatures(m);
  inside_out = with_curvatures(inside_out);
  auto c_out = existing_vertex_map<Curvatures>(m, "v:curvatures");
  auto c_in = existing_vertex_map<Curvatures>(inside_out, "v:curvatures");
  for(vertex_descriptor v : m.vertices())
  {
    EXPECT_GT(c_out[v].k_max, 0.8);
    EXPECT_LT(c_in[v].k_max, -0.8);
  }
}

TEST(PrincipalCurvatures, ScaleCovariant)
{
  // Curvature is an inverse length: scaling the part by s divides it by s; with the
  // default ball radius (relative to the edge length) nothing else changes.
  const analytic::Torus torus;
  const Mesh m = with_curvatures(torus.mesh(20000));
  for(double s : {1000., 0.001})
  {
    Mesh scaled = torus.mesh(20000);
    for(vertex_descriptor v : scaled.vertices())
      scaled.point(v) = CGAL::ORIGIN + (scaled.point(v) - CGAL::ORIGIN) * s;
    scaled = with_curvatures(scaled);
    auto c = existing_vertex_map<Curvatures>(m, "v:curvatures");
    auto cs = existing_vertex_map<Curvatures>(scaled, "v:curvatures");
    for(vertex_descriptor v : m.vertices())
    {
      ASSERT_NEAR(cs[v].k_max * s, c[v].k_max, 1e-6 * std::abs(c[v].k_max) + 1e-9);
      ASSERT_NEAR(cs[v].k_min * s, c[v].k_min, 1e-6 * std::abs(c[v].k_max) + 1e-9);
    }
  }
}

TEST(PrincipalCurvatures, LargerBallAveragesNoise)
{
  // Gaussian noise of 10% of the edge length: the default ball is too small to
  // average it out, a ball of five edge lengths is not.
  const analytic::Torus torus;
  Mesh m = torus.mesh(20000);
  const double h = PL::default_curvature_ball_radius(m) / 2;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.1 * h);
  for(vertex_descriptor v : m.vertices())
    m.point(v) = m.point(v) + torus.normal(m.point(v)) * noise(rng);
  auto curv = m.add_property_map<vertex_descriptor, Curvatures>("v:curvatures").first;
  PL::estimate_vertex_principal_curvatures(m, curv, CGAL::parameters::ball_radius(5 * h));
  const Errors large = vertex_errors(torus, m, 1 / torus.r, everywhere);
  PL::estimate_vertex_principal_curvatures(m, curv);
  const Errors small = vertex_errors(torus, m, 1 / torus.r, everywhere);
  EXPECT_LT(large.k_max, 0.1);
  EXPECT_LT(large.d_min_deg, 5.);
  EXPECT_LT(large.k_max, small.k_max);
}

TEST(PrincipalCurvatures, DefaultRadiusGrowsOnNoisyPartsOnly)
{
  // A CAD part: planes (|k_max| ~ 0) and fillets (1 / 0.4). With noise of a quarter of the
  // edge length the planes' curvature noise comes within a factor 6 of the fillets' at
  // the default radius; the radius chosen must bring it back below that.
  const cad::Part p = cad::load("small_box");
  const double default_radius = PL::default_curvature_ball_radius(p.mesh);
  auto separation_at = [](const Mesh& m, double radius) {
    std::vector<Curvatures> face(m.number_of_faces());
    PL::estimate_face_principal_curvatures(m, boost::make_iterator_property_map(face.begin(), get(boost::face_index, m)),
                                           CGAL::parameters::ball_radius(radius));
    std::vector<double> k, area;
    for(face_descriptor f : m.faces())
    {
      k.push_back(std::abs(face[f].k_max));
      area.push_back(CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, m)));
    }
    return PL::internal::split_curvature_classes(k, area, PL::default_curvature_ball_radius(m) / 2).separation();
  };
  std::vector<Curvatures> curv(p.mesh.number_of_vertices());
  const auto vmap = [](std::vector<Curvatures>& c, const Mesh& m) { return boost::make_iterator_property_map(c.begin(), get(boost::vertex_index, m)); };
  // clean: the finest kernel, one diffusion step (the mean edge length)
  EXPECT_EQ(PL::estimate_vertex_principal_curvatures(p.mesh, vmap(curv, p.mesh)), default_radius / 2) << "clean: one edge length";

  Mesh noisy = p.mesh;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0., default_radius / 2 / 4);
  for(vertex_descriptor v : noisy.vertices()) noisy.point(v) = noisy.point(v) + K::Vector_3(noise(rng), noise(rng), noise(rng));
  ASSERT_LT(separation_at(noisy, default_radius), 6.) << "the noise must matter at the default radius";
  const double chosen = PL::estimate_vertex_principal_curvatures(noisy, vmap(curv, noisy));
  EXPECT_GT(chosen, default_radius);
  EXPECT_LE(chosen, 2 * default_radius);
  EXPECT_GE(separation_at(noisy, chosen), 6.);
  // a given radius is used as it is
  EXPECT_EQ(PL::estimate_vertex_principal_curvatures(noisy, vmap(curv, noisy), CGAL::parameters::ball_radius(default_radius)), default_radius);
}

TEST(PrincipalCurvatures, FaceAverageInFacePlaneAndAccurate)
{
  const analytic::Torus torus;
  Mesh m = torus.mesh(20000);
  auto fcurv = m.add_property_map<face_descriptor, Curvatures>("f:curvatures").first;
  PL::estimate_face_principal_curvatures(m, fcurv);
  std::vector<double> ek_max, ek_min, ang;
  for(face_descriptor f : m.faces())
  {
    const auto h = m.halfedge(f);
    const K::Point_3 a = m.point(m.source(h)), b = m.point(m.target(h)), c = m.point(m.target(m.next(h)));
    const K::Vector_3 n = CGAL::unit_normal(a, b, c);
    const Curvatures& fc = fcurv[f];
    ASSERT_GE(std::abs(fc.k_max), std::abs(fc.k_min));
    ASSERT_NEAR(fc.d_max * n, 0., 1e-9);
    ASSERT_NEAR(fc.d_min * n, 0., 1e-9);
    ASSERT_NEAR(fc.d_max * fc.d_min, 0., 1e-9);
    const analytic::Exact_curvature ex = torus.curvature(CGAL::centroid(a, b, c));
    ek_max.push_back(std::abs(fc.k_max - ex.k_max) * torus.r);
    ek_min.push_back(std::abs(fc.k_min - ex.k_min) * torus.r);
    ang.push_back(angle_deg(fc.d_min, ex.d_min));
  }
  EXPECT_LT(median(ek_max), 0.05);
  EXPECT_LT(median(ek_min), 0.05);
  EXPECT_LT(median(ang), 5.);
}

TEST(PrincipalCurvatures, FaceAverageAlignsSigns)
{
  // One triangle whose vertices carry the same directions with alternating signs:
  // the average must be that direction, not a cancelled-out vector.
  Mesh m;
  const auto a = m.add_vertex(K::Point_3(0, 0, 0)), b = m.add_vertex(K::Point_3(1, 0, 0)),
             c = m.add_vertex(K::Point_3(0, 1, 0));
  const face_descriptor f = m.add_face(a, b, c);
  auto vc = m.add_property_map<vertex_descriptor, Curvatures>("v:c").first;
  const K::Vector_3 x(1, 0, 0), y(0, 1, 0);
  vc[a] = Curvatures{2., 0.5, x, y};
  vc[b] = Curvatures{2., 0.5, -x, y};
  vc[c] = Curvatures{2., 0.5, x, -y};
  auto fc = m.add_property_map<face_descriptor, Curvatures>("f:c").first;
  PL::average_principal_curvatures_per_face(m, vc, fc);
  EXPECT_NEAR(std::abs(fc[f].d_max * x), 1., 1e-12);
  EXPECT_NEAR(std::abs(fc[f].d_min * y), 1., 1e-12);
  EXPECT_NEAR(fc[f].k_max, 2., 1e-12);
  EXPECT_NEAR(fc[f].k_min, 0.5, 1e-12);
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(PrincipalCurvatures, ParallelEqualsSequential)
{
  const analytic::Torus torus;
  Mesh m = torus.mesh(20000);
  auto seq = m.add_property_map<vertex_descriptor, Curvatures>("v:seq").first;
  auto par = m.add_property_map<vertex_descriptor, Curvatures>("v:par").first;
  PL::estimate_vertex_principal_curvatures(m, seq);
  PL::estimate_vertex_principal_curvatures(m, par, CGAL::parameters::concurrency_tag(CGAL::Parallel_tag()));
  for(vertex_descriptor v : m.vertices())
  {
    ASSERT_EQ(seq[v].k_max, par[v].k_max);
    ASSERT_EQ(seq[v].k_min, par[v].k_min);
    ASSERT_EQ(seq[v].d_min, par[v].d_min);
  }
}
#endif

TEST(PrincipalCurvatures, BadInputThrows)
{
  typedef PL::Invalid_input E;
  Mesh empty;
  auto c0 = empty.add_property_map<vertex_descriptor, Curvatures>("v:c").first;
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(empty, c0), E);

  Mesh quad;
  CGAL::make_quad(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0), quad);
  auto c1 = quad.add_property_map<vertex_descriptor, Curvatures>("v:c").first;
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(quad, c1), E);

  Mesh nan_mesh = analytic::Sphere().mesh(200);
  nan_mesh.point(*nan_mesh.vertices().begin()) = K::Point_3(std::nan(""), 0, 0);
  auto c2 = nan_mesh.add_property_map<vertex_descriptor, Curvatures>("v:c").first;
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(nan_mesh, c2), E);

  Mesh ok = analytic::Sphere().mesh(200);
  auto c3 = ok.add_property_map<vertex_descriptor, Curvatures>("v:c").first;
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(ok, c3, CGAL::parameters::ball_radius(0.)), E);
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(ok, c3, CGAL::parameters::ball_radius(-1.)), E);
  // (r / h)^2 diffusion steps: a radius of a billion edge lengths would never end
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(ok, c3, CGAL::parameters::ball_radius(1e9)), E);
  EXPECT_THROW(PL::estimate_vertex_principal_curvatures(ok, c3, CGAL::parameters::ball_radius(std::nan(""))), E);
  EXPECT_NO_THROW(PL::estimate_vertex_principal_curvatures(ok, c3));
}
