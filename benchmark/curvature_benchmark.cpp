// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Principal curvatures: the package's normal-cycle estimator against CGAL's jet fitting
// (Monge_via_jet_fitting, degree 2 over the 2-ring), error and time on irregular meshes
// of a torus (R = 2, r = 0.5). Errors are medians over the vertices, relative to 1/r for
// curvatures, in degrees for the direction of k_min.
//
//   curvature_benchmark [--benchmark_filter=...]

#include "analytic_surfaces.h"
#include "peers.h"

#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>


#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
using analytic::K;
using analytic::Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

namespace {

struct Estimate
{
  double k_max, k_min;
  K::Vector_3 d_min;
};

const Mesh& torus_mesh(std::size_t triangles)
{
  static std::map<std::size_t, Mesh> cache;
  auto it = cache.find(triangles);
  if(it == cache.end()) it = cache.emplace(triangles, analytic::Torus().mesh(triangles)).first;
  return it->second;
}

void normal_cycle(const Mesh& m, std::vector<Estimate>& out)
{
  std::vector<PL::Principal_curvatures<K>> c(m.number_of_vertices());
  auto map = boost::make_iterator_property_map(c.begin(), get(boost::vertex_index, m));
  PL::estimate_vertex_principal_curvatures(m, map);
  for(std::size_t i = 0; i < c.size(); ++i) out[i] = {c[i].k_max, c[i].k_min, c[i].d_min};
}

void jet_fitting(const Mesh& m, std::vector<Estimate>& out)
{
  std::vector<peers::Jet_curvatures> c;
  peers::jet_fitting_curvatures(m, c);
  for(std::size_t i = 0; i < c.size(); ++i) out[i] = {c[i].k_max, c[i].k_min, c[i].d_min};
}

double median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

template <class Estimator>
void run(benchmark::State& state, Estimator estimator)
{
  const Mesh& m = torus_mesh(std::size_t(state.range(0)));
  std::vector<Estimate> est(m.number_of_vertices());
  for(auto _ : state)
  {
    estimator(m, est);
    benchmark::DoNotOptimize(est.data());
  }
  const analytic::Torus torus;
  std::vector<double> ek_max, ek_min, ang;
  for(vertex_descriptor v : m.vertices())
  {
    const analytic::Exact_curvature ex = torus.curvature(m.point(v));
    const Estimate& e = est[v.idx()];
    ek_max.push_back(std::abs(e.k_max - ex.k_max) * torus.r);
    ek_min.push_back(std::abs(e.k_min - ex.k_min) * torus.r);
    const double c = std::abs(e.d_min * ex.d_min) / std::sqrt(e.d_min.squared_length());
    ang.push_back(std::acos(std::min(1., c)) * 180 / M_PI);
  }
  state.counters["triangles"] = double(m.number_of_faces());
  state.counters["ns_per_triangle"] = benchmark::Counter(
    double(m.number_of_faces()) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["err_k_max"] = median(ek_max);
  state.counters["err_k_min"] = median(ek_min);
  state.counters["err_d_min_deg"] = median(ang);
}

void BM_curvatures_normal_cycle(benchmark::State& state) { run(state, normal_cycle); }
void BM_curvatures_jet_fitting(benchmark::State& state) { run(state, jet_fitting); }

} // namespace

BENCHMARK(BM_curvatures_normal_cycle)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_curvatures_jet_fitting)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
