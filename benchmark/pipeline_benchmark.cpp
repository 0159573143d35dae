// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Times each stage of the pipeline on CAD parts, one benchmark per stage and part.
//
//   pipeline_benchmark [--part=FILE.off ...] [--benchmark_...]
//
// Without --part, runs on the parts shipped in data/. Counters: triangles, and
// ns_per_triangle (wall time of one run of the stage divided by the triangle count).

#include <CGAL/Surface_mesh_patch_layout/feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef PL::Principal_curvatures<K> Curvatures;

#ifndef SMPL_DATA_DIR
#define SMPL_DATA_DIR "data"
#endif

namespace {

// Everything a stage needs from the stages before it, computed once per part.
struct Part
{
  std::string name;
  Mesh mesh;
  std::vector<Curvatures> vertex_curv, face_curv;
  std::vector<std::size_t> initial, region;
  PL::Feature_graph<Mesh> graph;
  std::vector<PL::Feature_curve<Mesh, K::FT>> curves;
  PL::Patch_layout<Mesh, K::FT> layout;
};

auto vmap(Part& p) { return boost::make_iterator_property_map(p.vertex_curv.begin(), get(boost::vertex_index, p.mesh)); }
auto fmap(Part& p) { return boost::make_iterator_property_map(p.face_curv.begin(), get(boost::face_index, p.mesh)); }
auto rmap(std::vector<std::size_t>& r, const Mesh& m) { return boost::make_iterator_property_map(r.begin(), get(boost::face_index, m)); }

std::unique_ptr<Part> load(const std::string& path)
{
  auto p = std::make_unique<Part>();
  p->name = path.substr(path.find_last_of('/') + 1);
  if(!CGAL::IO::read_polygon_mesh(path, p->mesh) || p->mesh.is_empty())
  {
    std::cerr << "cannot read " << path << "\n";
    return nullptr;
  }
  p->vertex_curv.resize(p->mesh.number_of_vertices());
  p->face_curv.resize(p->mesh.number_of_faces());
  PL::estimate_vertex_principal_curvatures(p->mesh, vmap(*p));
  PL::average_principal_curvatures_per_face(p->mesh, vmap(*p), fmap(*p));
  p->initial.resize(p->mesh.number_of_faces());
  PL::detect_initial_regions(p->mesh, rmap(p->initial, p->mesh), CGAL::parameters::face_curvature_map(fmap(*p)));
  p->region = p->initial;
  PL::grow_regions(p->mesh, rmap(p->region, p->mesh), CGAL::parameters::face_curvature_map(fmap(*p)));
  p->graph = PL::extract_feature_graph(p->mesh, rmap(p->region, p->mesh));
  for(std::size_t r = 0; r < p->graph.regions.size(); ++r) // the initial faces, as compute_feature_graph gives them
    for(auto f : p->mesh.faces())
      if(p->initial[f] == r) p->graph.regions[r].initial_faces.push_back(f);
  p->curves = PL::smooth_feature_curves(p->mesh, p->graph, CGAL::parameters::face_curvature_map(fmap(*p)));
  p->layout = PL::compute_patch_layout(p->mesh, p->graph, p->curves, CGAL::parameters::face_curvature_map(fmap(*p)));
  return p;
}

template <class Stage>
void register_stage(const std::string& stage, Part* p, Stage stage_fn)
{
  benchmark::RegisterBenchmark((stage + "/" + p->name).c_str(), [p, stage_fn](benchmark::State& state) {
    for(auto _ : state) stage_fn(*p);
    state.counters["triangles"] = double(p->mesh.number_of_faces());
    state.counters["ns_per_triangle"] = benchmark::Counter(
      double(p->mesh.number_of_faces()) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  })->Unit(benchmark::kMillisecond);
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> paths;
  std::vector<char*> rest;
  for(int i = 0; i < argc; ++i)
    if(std::strncmp(argv[i], "--part=", 7) == 0) paths.push_back(argv[i] + 7);
    else rest.push_back(argv[i]);
  if(paths.empty())
    for(const char* n : {"small_box", "small_tapered"}) paths.push_back(std::string(SMPL_DATA_DIR) + "/" + n + ".off");

  std::vector<std::unique_ptr<Part>> parts;
  for(const std::string& path : paths)
    if(auto p = load(path)) parts.push_back(std::move(p));
    else return 1;

  for(auto& up : parts)
  {
    Part* p = up.get();
    register_stage("1_vertex_curvatures", p, [](Part& q) {
      PL::estimate_vertex_principal_curvatures(q.mesh, vmap(q));
    });
    register_stage("1_face_curvatures", p, [](Part& q) {
      PL::average_principal_curvatures_per_face(q.mesh, vmap(q), fmap(q));
    });
    register_stage("2_initial_regions", p, [](Part& q) {
      std::vector<std::size_t> r(q.mesh.number_of_faces());
      PL::detect_initial_regions(q.mesh, rmap(r, q.mesh), CGAL::parameters::face_curvature_map(fmap(q)));
      benchmark::DoNotOptimize(r.data());
    });
    register_stage("3_region_growing", p, [](Part& q) {
      std::vector<std::size_t> r = q.initial;
      PL::grow_regions(q.mesh, rmap(r, q.mesh), CGAL::parameters::face_curvature_map(fmap(q)));
      benchmark::DoNotOptimize(r.data());
    });
    register_stage("4_extract_feature_graph", p, [](Part& q) {
      auto g = PL::extract_feature_graph(q.mesh, rmap(q.region, q.mesh));
      benchmark::DoNotOptimize(g.nodes.data());
    });
    register_stage("5_smooth_feature_curves", p, [](Part& q) {
      auto curves = PL::smooth_feature_curves(q.mesh, q.graph, CGAL::parameters::face_curvature_map(fmap(q)));
      benchmark::DoNotOptimize(curves.data());
    });
    register_stage("6_patch_layout", p, [](Part& q) {
      auto layout = PL::compute_patch_layout(q.mesh, q.graph, q.curves, CGAL::parameters::face_curvature_map(fmap(q)));
      benchmark::DoNotOptimize(layout.curves.data());
    });
    register_stage("7_split_along_patch_layout", p, [](Part& q) {
      Mesh m = q.mesh;
      auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
      auto type = m.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
      auto source = m.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
      PL::split_along_patch_layout(m, q.graph, q.layout, patch, type, source);
      benchmark::DoNotOptimize(m.number_of_faces());
    });
    register_stage("all_whole_pipeline", p, [](Part& q) {
      Mesh m = q.mesh;
      std::vector<std::size_t> r(m.number_of_faces());
      auto g = PL::compute_feature_graph(m, rmap(r, m));
      auto layout = PL::compute_patch_layout(m, g);
      auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
      auto type = m.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
      auto source = m.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
      PL::split_along_patch_layout(m, g, layout, patch, type, source);
      benchmark::DoNotOptimize(m.number_of_faces());
    });
    register_stage("1-4_compute_feature_graph", p, [](Part& q) {
      std::vector<std::size_t> r(q.mesh.number_of_faces());
      auto g = PL::compute_feature_graph(q.mesh, rmap(r, q.mesh));
      benchmark::DoNotOptimize(g.nodes.data());
    });
  }

  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
