// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Irregular triangle meshes of analytic surfaces with their closed-form curvatures,
// for the accuracy tests and the curvature benchmark.
//
// The meshes are not regular grids: points are jittered samples of the surface, and
// the connectivity is their Delaunay triangulation (in a periodic parameter chart for
// the torus and the cylinder, the convex hull for the sphere), so valences and
// triangle shapes vary as in a mesh from a CAD mesher.

#ifndef SMPL_TEST_ANALYTIC_SURFACES_H
#define SMPL_TEST_ANALYTIC_SURFACES_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace analytic {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

// Closed-form curvature at a point: |k_max| >= |k_min|, d_min a unit tangent.
struct Exact_curvature
{
  double k_max, k_min;
  Vector_3 d_min;
};

namespace detail {

// Triangulates points of the chart [0, Lu) x [0, Lv) (periodic in u, and in v if
// `periodic_v`) and returns triangles as indices into `chart`.
inline std::vector<std::array<std::size_t, 3>>
periodic_delaunay(const std::vector<std::pair<double, double>>& chart, double Lu, double Lv,
                  bool periodic_v, double margin)
{
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<K, Tds> DT;
  std::vector<std::pair<K::Point_2, std::size_t>> pts;
  for(std::size_t i = 0; i < chart.size(); ++i)
    for(int du = -1; du <= 1; ++du)
      for(int dv = (periodic_v ? -1 : 0); dv <= (periodic_v ? 1 : 0); ++dv)
      {
        const double u = chart[i].first + du * Lu, v = chart[i].second + dv * Lv;
        if(u < -margin || u > Lu + margin || v < -margin || v > Lv + margin) continue;
        pts.emplace_back(K::Point_2(u, v), i);
      }
  DT dt(pts.begin(), pts.end());
  std::vector<std::array<std::size_t, 3>> tris;
  for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
  {
    const K::Point_2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if(c.x() < 0 || c.x() >= Lu) continue;
    if(periodic_v && (c.y() < 0 || c.y() >= Lv)) continue;
    tris.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  return tris;
}

// Builds the mesh, orienting every triangle so that its normal agrees with `outward`.
template <class Outward>
Mesh build(const std::vector<Point_3>& points, const std::vector<std::array<std::size_t, 3>>& tris,
           const Outward& outward)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> vs;
  for(const Point_3& p : points) vs.push_back(m.add_vertex(p));
  for(auto t : tris)
  {
    const Vector_3 n = CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    if(n * outward(CGAL::centroid(points[t[0]], points[t[1]], points[t[2]])) < 0) std::swap(t[1], t[2]);
    m.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  }
  return m;
}

} // namespace detail

// Torus around the z axis, tube radius r, center-line radius R, with about
// `target_triangles` triangles.
struct Torus
{
  double R = 2, r = 0.5;

  Mesh mesh(std::size_t target_triangles, unsigned seed = 1) const
  {
    const double area = 4 * M_PI * M_PI * R * r;
    const double h = std::sqrt(4 * area / double(target_triangles) / std::sqrt(3.)); // mean spacing
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3), phase(0, 1);
    // rows of constant v; the number of points in a row follows the circle's length
    const std::size_t rows = std::size_t(std::round(2 * M_PI * r / (h * std::sqrt(3.) / 2)));
    const double Lu = 2 * M_PI * R, Lv = 2 * M_PI * r;
    std::vector<std::pair<double, double>> chart;
    std::vector<Point_3> points;
    for(std::size_t j = 0; j < rows; ++j)
    {
      const double v0 = 2 * M_PI * (j + 0.5) / rows;
      const std::size_t n = std::max<std::size_t>(8, std::size_t(std::round(2 * M_PI * (R + r * std::cos(v0)) / h)));
      const double off = phase(rng);
      for(std::size_t i = 0; i < n; ++i)
      {
        const double u = 2 * M_PI * (i + off + jitter(rng)) / n;
        const double v = v0 + 2 * M_PI * jitter(rng) / rows;
        const double uu = std::fmod(u + 4 * M_PI, 2 * M_PI), vv = std::fmod(v + 4 * M_PI, 2 * M_PI);
        chart.emplace_back(uu * R, vv * r);
        points.push_back(point(uu, vv));
      }
    }
    const auto tris = detail::periodic_delaunay(chart, Lu, Lv, true, 4 * h);
    return detail::build(points, tris, [&](const Point_3& p) { return normal(p); });
  }

  Point_3 point(double u, double v) const
  {
    return Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  }
  Vector_3 normal(const Point_3& p) const
  {
    const double u = std::atan2(p.y(), p.x());
    const Point_3 c(R * std::cos(u), R * std::sin(u), 0);
    const Vector_3 n = p - c;
    return n / std::sqrt(n.squared_length());
  }
  // k across the tube is 1/r (convex), k along the center line is cos v / (R + r cos v).
  Exact_curvature curvature(const Point_3& p) const
  {
    const double u = std::atan2(p.y(), p.x());
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double cos_v = (rho - R) / r;
    return {1 / r, cos_v / (R + r * cos_v), Vector_3(-std::sin(u), std::cos(u), 0)};
  }
};

// Open cylinder around the z axis, radius r, z in [0, height].
struct Cylinder
{
  double r = 1, height = 4;

  Mesh mesh(std::size_t target_triangles, unsigned seed = 2) const
  {
    const double area = 2 * M_PI * r * height;
    const double h = std::sqrt(4 * area / double(target_triangles) / std::sqrt(3.));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3), phase(0, 1);
    const std::size_t rows = std::size_t(std::round(height / (h * std::sqrt(3.) / 2)));
    const std::size_t n = std::size_t(std::round(2 * M_PI * r / h));
    const double Lu = 2 * M_PI * r;
    std::vector<std::pair<double, double>> chart;
    std::vector<Point_3> points;
    for(std::size_t j = 0; j <= rows; ++j)
    {
      const bool border = (j == 0 || j == rows); // straight borders
      const double off = phase(rng);
      for(std::size_t i = 0; i < n; ++i)
      {
        const double u = std::fmod(2 * M_PI * (i + off + jitter(rng)) / n + 4 * M_PI, 2 * M_PI);
        const double z = border ? height * j / rows : height * (j + jitter(rng)) / rows;
        chart.emplace_back(u * r, z);
        points.emplace_back(r * std::cos(u), r * std::sin(u), z);
      }
    }
    const auto tris = detail::periodic_delaunay(chart, Lu, height, false, 4 * h);
    return detail::build(points, tris, [](const Point_3& p) { return Vector_3(p.x(), p.y(), 0); });
  }

  Exact_curvature curvature(const Point_3&) const { return {1 / r, 0, Vector_3(0, 0, 1)}; }
};

// Sphere of radius r at the origin: jittered Fibonacci points, convex hull.
struct Sphere
{
  double r = 1;

  Mesh mesh(std::size_t target_triangles, unsigned seed = 3) const
  {
    const std::size_t n = target_triangles / 2 + 2;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    const double golden = M_PI * (3 - std::sqrt(5.));
    std::vector<Point_3> pts;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double z = 1 - 2 * (i + 0.5 + jitter(rng)) / double(n);
      const double zc = std::max(-1., std::min(1., z));
      const double rho = std::sqrt(1 - zc * zc), phi = golden * double(i) + jitter(rng) * 2.4 / std::sqrt(double(n));
      pts.emplace_back(r * rho * std::cos(phi), r * rho * std::sin(phi), r * zc);
    }
    Mesh m;
    CGAL::convex_hull_3(pts.begin(), pts.end(), m);
    return m;
  }

  // umbilic: any tangent direction is principal, so d_min is not checked
  Exact_curvature curvature(const Point_3&) const { return {1 / r, 1 / r, Vector_3(0, 0, 0)}; }
};

} // namespace analytic

#endif
