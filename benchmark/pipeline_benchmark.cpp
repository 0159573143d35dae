// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Times each stage of the pipeline on CAD parts, one benchmark per stage and part, and
// in the same run the CGAL peers on the same meshes (benchmark/peers.h): jet-fitting
// curvatures, VSA with as many proxies as B-rep surfaces (NAME.gt beside the part, else
// 26), plane region growing, the segmentation by sharp edges and Efficient RANSAC.
//
//   pipeline_benchmark [--part=FILE.off ...] [--no-peers] [--benchmark_...]
//
// Without --part, runs on the parts shipped in data/; for the size series, the parts of
// benchmark/make_size_series.py. Counters: triangles, ns_per_triangle (wall time of one
// run divided by the triangle count), and for the whole pipeline and the peers the peak
// heap memory they use beyond their input, per triangle and relative to the heap size of
// the Surface_mesh (memory_ratio). A summary table with the ratios to the peers follows
// Google Benchmark's output. Single-threaded unless a stage is given Parallel_tag.
//
// What the user of the patch_layout tool waits for, in the same run: the tool end to end
// on the part's file (a process of its own, with all cores), its reading and repair of
// the file alone, and CGAL's soup functions doing the same (read_polygon_soup(), the
// merges of duplicate points and polygons, orient_polygon_soup(), the spatial order and
// polygon_soup_to_polygon_mesh()); a second table sums them up.

#include <CGAL/Surface_mesh_patch_layout/extract_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/spatial_order.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include "peers.h"
#include "read_input.h" // the patch_layout tool's reading and repair

#include <benchmark/benchmark.h>

#include <malloc.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <set>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef PL::Principal_curvatures<K> Curvatures;

#ifndef SMPL_DATA_DIR
#define SMPL_DATA_DIR "data"
#endif

// ---- heap accounting: every operator new of the process, with its usable size ----------
namespace heap {
std::atomic<std::size_t> current{0}, peak{0};
inline void add(void* p)
{
  const std::size_t now = current += malloc_usable_size(p);
  std::size_t old = peak.load();
  while(now > old && !peak.compare_exchange_weak(old, now)) {}
}
inline void remove(void* p) { current -= malloc_usable_size(p); }
inline void* allocate(std::size_t n)
{
  void* p = std::malloc(n == 0 ? 1 : n);
  if(!p) throw std::bad_alloc();
  add(p);
  return p;
}
inline void release(void* p) noexcept { if(p) { remove(p); std::free(p); } }
// Peak bytes allocated by f beyond what was allocated before it ran.
template <class F>
std::size_t peak_of(F&& f)
{
  const std::size_t base = current.load();
  peak = base;
  f();
  return peak.load() - base;
}
} // namespace heap

void* operator new(std::size_t n) { return heap::allocate(n); }
void* operator new[](std::size_t n) { return heap::allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { try { return heap::allocate(n); } catch(...) { return nullptr; } }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { try { return heap::allocate(n); } catch(...) { return nullptr; } }
void operator delete(void* p) noexcept { heap::release(p); }
void operator delete[](void* p) noexcept { heap::release(p); }
void operator delete(void* p, std::size_t) noexcept { heap::release(p); }
void operator delete[](void* p, std::size_t) noexcept { heap::release(p); }

namespace {

// Everything a stage needs from the stages before it, computed once per part.
struct Part
{
  std::string name, path;
  Mesh mesh;
  std::size_t mesh_bytes = 0;       // heap size of the Surface_mesh
  std::size_t brep_surfaces = 26;   // proxies for VSA
  std::vector<Curvatures> vertex_curv, face_curv;
  std::vector<std::size_t> initial, region;
  PL::Feature_graph<Mesh> graph;
  std::vector<PL::Feature_curve<Mesh, K::FT>> curves;
  PL::Patch_layout<Mesh, K::FT> layout;
  Mesh work; // a copy of `mesh` for the stages that cut it
  std::vector<std::size_t> cut_cell;       // per face of `work` once cut: its cell
  std::vector<PL::Cell_type> cut_type;     // and that cell's type
  std::size_t cut_cells = 0;               // the number of cells
  // the same part as a soup, and as a mesh built from the soup in spatial order
  std::vector<K::Point_3> soup_points, work_points;
  std::vector<std::array<std::size_t, 3>> soup_triangles, work_triangles;
  Mesh spatial;
  // the stages' inputs on `spatial`, as the tool computes them (creases first)
  std::vector<bool> spatial_crease;
  std::vector<Curvatures> spatial_curv;
  PL::Feature_graph<Mesh> spatial_graph;
  std::vector<PL::Feature_curve<Mesh, K::FT>> spatial_curves;
  PL::Patch_layout<Mesh, K::FT> spatial_layout;
};

auto vmap(Part& p) { return boost::make_iterator_property_map(p.vertex_curv.begin(), get(boost::vertex_index, p.mesh)); }
auto fmap(Part& p) { return boost::make_iterator_property_map(p.face_curv.begin(), get(boost::face_index, p.mesh)); }
auto rmap(std::vector<std::size_t>& r, const Mesh& m) { return boost::make_iterator_property_map(r.begin(), get(boost::face_index, m)); }
auto spatial_fmap(Part& p) { return boost::make_iterator_property_map(p.spatial_curv.begin(), get(boost::face_index, p.spatial)); }
auto spatial_creases(Part& p) { return boost::make_iterator_property_map(p.spatial_crease.begin(), get(boost::edge_index, p.spatial)); }
const auto parallel_mode = CGAL::parameters::concurrency_tag(CGAL::Parallel_if_available_tag());

// 1, 2 and all the machine's threads (fewer where it has fewer)
std::vector<std::size_t> thread_counts()
{
  const std::size_t all = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::size_t> counts{1};
  if(all >= 2) counts.push_back(2);
  if(all > 2) counts.push_back(all);
  return counts;
}

// The tool's first stage on p.spatial, in the parallel modes: the creases, then the face
// curvatures, which do not cross them. Returns whether there are creases.
bool spatial_curvatures(Part& p)
{
  p.spatial_crease.assign(p.spatial.number_of_edges(), false);
  p.spatial_curv.resize(p.spatial.number_of_faces());
  const bool creases = PL::detect_creases(p.spatial, spatial_creases(p), parallel_mode) > 0;
  if(creases) PL::estimate_face_principal_curvatures(p.spatial, spatial_fmap(p), parallel_mode.edge_is_feature_map(spatial_creases(p)));
  else        PL::estimate_face_principal_curvatures(p.spatial, spatial_fmap(p), parallel_mode);
  return creases;
}

std::unique_ptr<Part> load(const std::string& path)
{
  auto p = std::make_unique<Part>();
  p->name = path.substr(path.find_last_of('/') + 1);
  p->path = path;
  if(!CGAL::IO::read_polygon_mesh(path, p->mesh) || p->mesh.is_empty())
  {
    std::cerr << "cannot read " << path << "\n";
    return nullptr;
  }
  {
    Mesh copy;
    p->mesh_bytes = heap::peak_of([&] { copy = p->mesh; });
  }
  {
    std::ifstream gt(std::filesystem::path(path).replace_extension(".gt"));
    std::set<int> surfaces;
    int s, c;
    while(gt >> s >> c) surfaces.insert(s);
    if(!surfaces.empty()) p->brep_surfaces = surfaces.size();
  }
  for(auto v : p->mesh.vertices()) p->soup_points.push_back(p->mesh.point(v));
  for(auto f : p->mesh.faces())
  {
    const auto h = p->mesh.halfedge(f);
    p->soup_triangles.push_back({std::size_t(p->mesh.source(h)), std::size_t(p->mesh.target(h)),
                                 std::size_t(p->mesh.target(p->mesh.next(h)))});
  }
  {
    std::vector<K::Point_3> points = p->soup_points;
    std::vector<std::array<std::size_t, 3>> triangles = p->soup_triangles;
    PL::sort_polygon_soup_spatially(points, triangles);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, p->spatial);
  }
  p->vertex_curv.resize(p->mesh.number_of_vertices());
  p->face_curv.resize(p->mesh.number_of_faces());
  PL::estimate_vertex_principal_curvatures(p->mesh, vmap(*p));
  PL::average_principal_curvatures_per_face(p->mesh, vmap(*p), fmap(*p));
  p->initial.resize(p->mesh.number_of_faces());
  PL::detect_initial_regions(p->mesh, rmap(p->initial, p->mesh), CGAL::parameters::face_curvature_map(fmap(*p)));
  p->region = p->initial;
  PL::grow_regions(p->mesh, rmap(p->region, p->mesh), CGAL::parameters::face_curvature_map(fmap(*p)));
  p->graph = PL::extract_feature_graph_from_partition(p->mesh, rmap(p->region, p->mesh));
  for(std::size_t r = 0; r < p->graph.regions.size(); ++r) // the initial faces, as compute_feature_graph gives them
    for(auto f : p->mesh.faces())
      if(p->initial[f] == r) p->graph.regions[r].initial_faces.push_back(f);
  p->curves = PL::smooth_feature_curves(p->mesh, p->graph, CGAL::parameters::face_curvature_map(fmap(*p)));
  p->layout = PL::compute_patch_layout(p->mesh, p->graph, p->curves,
                                       CGAL::parameters::face_curvature_map(fmap(*p)));
  spatial_curvatures(*p);
  std::vector<std::size_t> r(p->spatial.number_of_faces());
  p->spatial_graph = PL::compute_feature_graph(p->spatial, rmap(r, p->spatial),
                                               parallel_mode.face_curvature_map(spatial_fmap(*p)).edge_is_feature_map(spatial_creases(*p)));
  p->spatial_curves = PL::smooth_feature_curves(p->spatial, p->spatial_graph, parallel_mode.face_curvature_map(spatial_fmap(*p)));
  p->spatial_layout = PL::compute_patch_layout(p->spatial, p->spatial_graph, p->spatial_curves,
                                               parallel_mode.face_curvature_map(spatial_fmap(*p)));
  return p;
}

// The whole pipeline as the tool and the README run it: the face curvatures once, for
// every step; on the mesh it cuts (a fresh copy of the part, made outside the measurement).
// With CGAL::Parallel_if_available_tag the stages that have a parallel mode use it (the
// tool's setting); with CGAL::Sequential_tag, one core. Returns the number of cells.
template <class ConcurrencyTag>
std::size_t whole_pipeline(Mesh& m)
{
  const auto tag = CGAL::parameters::concurrency_tag(ConcurrencyTag());
  // in single precision, as the tool keeps them
  PL::Single_precision_curvature_map<K, boost::property_map<Mesh, boost::face_index_t>::const_type> fcm(m.number_of_faces(),
                                                                                                        get(boost::face_index, m));
  PL::estimate_face_principal_curvatures(m, fcm, tag);
  std::vector<std::size_t> r(m.number_of_faces());
  auto g = PL::compute_feature_graph(m, rmap(r, m), CGAL::parameters::face_curvature_map(fcm).concurrency_tag(ConcurrencyTag()));
  auto layout = PL::compute_patch_layout(m, g, CGAL::parameters::face_curvature_map(fcm).concurrency_tag(ConcurrencyTag()));
  fcm = {}; // the cut needs no curvatures
  auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto type = m.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
  auto source = m.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
  PL::split_along_patch_layout(m, g, layout, patch, type, source);
  benchmark::DoNotOptimize(m.number_of_faces());
  return layout.cells.size();
}

// The cells of cut mesh q.work (its f:patch and f:type maps) as the fit stages read them.
void keep_cut_cells(Part& q, std::size_t number_of_cells)
{
  // add_property_map returns the existing maps (property_map() returns a pair before CGAL 6, an optional after)
  const auto patch = q.work.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  const auto type = q.work.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
  q.cut_cell.assign(q.work.number_of_faces(), 0);
  q.cut_type.assign(q.work.number_of_faces(), PL::Cell_type::FACE_PATCH);
  for(auto f : q.work.faces()) { q.cut_cell[f.idx()] = patch[f]; q.cut_type[f.idx()] = type[f]; }
  q.cut_cells = number_of_cells;
}

double mean_edge_length(const Mesh& m)
{
  double h = 0;
  for(auto e : m.edges()) h += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return h / double(m.number_of_edges());
}

// The file at `path` read and repaired with CGAL's polygon soup functions, in the order
// the tool applies its own: the reference for tool::read_input().
Mesh read_and_repair_with_cgal(const std::string& path)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  Mesh m;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons)) return m;
  PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return m;
  PL::sort_polygon_soup_spatially(points, polygons);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  return m;
}

// with_memory: also measure the peak heap of one extra run (every stage does: where the
// peak of the whole pipeline comes from)
// `prepare` runs before each run of the stage, neither timed nor counted in its memory:
// it gives the stages that change the mesh (the cut) a fresh copy of their input.
struct No_preparation { void operator()(Part&) const {} };
template <class Stage, class Prepare = No_preparation>
void register_stage(const std::string& stage, Part* p, Stage stage_fn, bool with_memory = true, Prepare prepare = {})
{
  benchmark::RegisterBenchmark((stage + "/" + p->name).c_str(), [p, stage_fn, with_memory, prepare](benchmark::State& state) {
    for(auto _ : state)
    {
      state.PauseTiming();
      prepare(*p);
      state.ResumeTiming();
      stage_fn(*p);
    }
    const double n = double(p->mesh.number_of_faces());
    state.counters["triangles"] = n;
    state.counters["ns_per_triangle"] = benchmark::Counter(
      n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    if(with_memory)
    {
      prepare(*p);
      const double bytes = double(heap::peak_of([&] { stage_fn(*p); }));
      state.counters["peak_bytes_per_triangle"] = bytes / n;
      state.counters["mesh_bytes_per_triangle"] = double(p->mesh_bytes) / n;
      state.counters["memory_ratio"] = bytes / double(p->mesh_bytes);
    }
  })->Unit(benchmark::kMillisecond);
}

// Collects the results for the summary table with the ratios to the peers.
class Summary_reporter : public benchmark::ConsoleReporter
{
public:
  struct Result { double ns_per_triangle = 0, memory_ratio = 0, triangles = 0; };
  std::map<std::string, std::map<std::string, Result>> by_part; // part -> stage -> result
  std::set<std::string> repeated; // the benchmarks whose median is in by_part

  void ReportRuns(const std::vector<Run>& runs) override
  {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for(const Run& run : runs)
    {
      // with --benchmark_repetitions, the median of the repetitions
      const bool median = run.run_type == Run::RT_Aggregate;
      if(median && run.aggregate_name != "median") continue;
      const std::string name = run.run_name.str();
      if(!median && repeated.count(name)) continue;
      if(median) repeated.insert(name);
      const std::size_t slash = name.find('/');
      if(slash == std::string::npos || run.iterations == 0) continue;
      Result r;
      auto it = run.counters.find("triangles");
      if(it != run.counters.end() && it->second.value > 0)
      {
        r.ns_per_triangle = run.GetAdjustedRealTime() * 1e6 / it->second.value; // the unit is ms
        r.triangles = it->second.value;
      }
      auto m = run.counters.find("memory_ratio");
      if(m != run.counters.end()) r.memory_ratio = m->second.value;
      by_part[name.substr(slash + 1)][name.substr(0, slash)] = r;
    }
  }

  void print_summary() const
  {
    std::printf("\n| part | whole pipeline (us/tri) | memory / mesh | in spatial order (us/tri) | spatial sort (us/tri) | "
                "jet fitting (us/tri, x pipeline) | VSA (us/tri, x pipeline) | "
                "plane region growing (us/tri, x pipeline) | sharp edges (us/tri, x pipeline) | "
                "Efficient RANSAC (us/tri, x pipeline) |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for(const auto& part : by_part)
    {
      auto get = [&](const char* stage) { auto it = part.second.find(stage); return it == part.second.end() ? Result() : it->second; };
      const Result ours = get("all_whole_pipeline");
      if(!(ours.ns_per_triangle > 0)) continue;
      auto peer = [&](const char* stage) {
        const Result r = get(stage);
        char buf[64];
        if(r.ns_per_triangle > 0) std::snprintf(buf, sizeof buf, "%.2f (%.1fx)", r.ns_per_triangle * 1e-3, r.ns_per_triangle / ours.ns_per_triangle);
        else std::snprintf(buf, sizeof buf, "-");
        return std::string(buf);
      };
      std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %s | %s | %s | %s | %s |\n", part.first.c_str(), ours.ns_per_triangle * 1e-3,
                  ours.memory_ratio, get("all_whole_pipeline_spatial_order").ns_per_triangle * 1e-3,
                  get("0_sort_polygon_soup_spatially").ns_per_triangle * 1e-3,
                  peer("peer_jet_fitting_curvatures").c_str(), peer("peer_vsa").c_str(), peer("peer_plane_region_growing").c_str(),
                  peer("peer_sharp_edges_segmentation").c_str(), peer("peer_efficient_ransac").c_str());
    }
    std::printf("\n| part | whole pipeline in spatial order (us/tri) | tool end to end (us/tri, x pipeline) | "
                "read and repair (us/tri) | the same with CGAL's soup functions (us/tri, x ours) |\n|---|---|---|---|---|\n");
    for(const auto& part : by_part)
    {
      auto get = [&](const char* stage) { auto it = part.second.find(stage); return it == part.second.end() ? Result() : it->second; };
      const double pipeline = get("all_whole_pipeline_spatial_order").ns_per_triangle, tool = get("all_tool_end_to_end").ns_per_triangle,
                   ours = get("0_read_and_repair").ns_per_triangle, cgal = get("0_read_and_repair_cgal").ns_per_triangle;
      if(!(pipeline > 0) || !(ours > 0)) continue;
      char end_to_end[64] = "-";
      if(tool > 0) std::snprintf(end_to_end, sizeof end_to_end, "%.2f (%.2fx)", tool * 1e-3, tool / pipeline);
      std::printf("| %s | %.2f | %s | %.2f | %.2f (%.1fx) |\n", part.first.c_str(), pipeline * 1e-3, end_to_end, ours * 1e-3,
                  cgal * 1e-3, cgal / ours);
    }
    std::printf("\n| part | whole pipeline in spatial order, one core (us/tri) | the same, parallel modes on %u cores (us/tri) | "
                "speed-up |\n|---|---|---|---|\n", std::thread::hardware_concurrency());
    for(const auto& part : by_part)
    {
      auto get = [&](const char* stage) { auto it = part.second.find(stage); return it == part.second.end() ? Result() : it->second; };
      const double one = get("all_whole_pipeline_spatial_order").ns_per_triangle,
                   all = get("all_whole_pipeline_spatial_order_parallel").ns_per_triangle;
      if(!(one > 0) || !(all > 0)) continue;
      std::printf("| %s | %.2f | %.2f | %.2fx |\n", part.first.c_str(), one * 1e-3, all * 1e-3, one / all);
    }
    // per stage, as the tool runs it, at 1, 2 and all threads
    const std::vector<std::size_t> counts = thread_counts();
    std::printf("\n| part | stage");
    for(std::size_t n : counts) std::printf(" | %zu thread%s (ms)", n, n == 1 ? "" : "s");
    for(std::size_t k = 1; k < counts.size(); ++k) std::printf(" | speed-up on %zu", counts[k]);
    std::printf(" |\n|---|---");
    for(std::size_t k = 0; k < 2 * counts.size() - 1; ++k) std::printf("|---");
    std::printf("|\n");
    for(const auto& part : by_part)
    {
      std::vector<double> total(counts.size(), 0.);
      bool complete = true;
      auto row = [&](const std::string& stage, const std::vector<double>& ms) {
        std::printf("| %s | %s", part.first.c_str(), stage.c_str());
        for(double t : ms) std::printf(" | %.0f", t);
        for(std::size_t k = 1; k < ms.size(); ++k) std::printf(" | %.2fx", ms[0] / ms[k]);
        std::printf(" |\n");
      };
      for(const char* stage : {"curvatures", "feature_graph", "smoothing", "patch_layout", "cutting", "cell_geometry"})
      {
        std::vector<double> ms;
        for(std::size_t n : counts)
        {
          auto it = part.second.find("t" + std::to_string(n) + "_" + stage);
          ms.push_back(it == part.second.end() ? 0. : it->second.ns_per_triangle * it->second.triangles * 1e-6);
        }
        if(!(ms[0] > 0)) { complete = false; continue; }
        for(std::size_t k = 0; k < ms.size(); ++k) total[k] += ms[k];
        row(stage, ms);
      }
      if(complete && total[0] > 0) row("all six", total);
    }
  }
};

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> paths;
  std::vector<char*> rest;
  bool peers = true;
  for(int i = 0; i < argc; ++i)
    if(std::strncmp(argv[i], "--part=", 7) == 0) paths.push_back(argv[i] + 7);
    else if(std::strcmp(argv[i], "--no-peers") == 0) peers = false;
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
      auto g = PL::extract_feature_graph_from_partition(q.mesh, rmap(q.region, q.mesh));
      benchmark::DoNotOptimize(g.nodes.data());
    });
    register_stage("5_smooth_feature_curves", p, [](Part& q) {
      auto curves = PL::smooth_feature_curves(q.mesh, q.graph, CGAL::parameters::face_curvature_map(fmap(q)));
      benchmark::DoNotOptimize(curves.data());
    });
    register_stage("6_patch_layout", p, [](Part& q) {
      auto layout = PL::compute_patch_layout(q.mesh, q.graph, q.curves,
                                             CGAL::parameters::face_curvature_map(fmap(q)));
      benchmark::DoNotOptimize(layout.curves.data());
    });
    const auto fresh_copy = [](Part& q) { q.work = q.mesh; };
    register_stage("7_split_along_patch_layout", p, [](Part& q) {
      Mesh& m = q.work;
      auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
      auto type = m.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
      auto source = m.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
      PL::split_along_patch_layout(m, q.graph, q.layout, patch, type, source);
      benchmark::DoNotOptimize(m.number_of_faces());
    }, true, fresh_copy);
    // the geometry of the cells of the cut mesh (the cut itself not timed)
    auto fit_cells = [](Part& q) {
      const auto fim = get(boost::face_index, q.work);
      const auto cells = PL::fit_cell_geometry(q.work, boost::make_iterator_property_map(q.cut_cell.begin(), fim),
                                               boost::make_iterator_property_map(q.cut_type.begin(), fim), q.cut_cells);
      benchmark::DoNotOptimize(cells.data());
    };
    register_stage("8_fit_cell_geometry", p, fit_cells, true, [](Part& q) {
      q.work = q.mesh;
      auto patch = q.work.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
      auto type = q.work.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
      auto source = q.work.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
      PL::split_along_patch_layout(q.work, q.graph, q.layout, patch, type, source);
      keep_cut_cells(q, q.layout.cells.size());
    });
    // the same on the part cut as the pipeline in spatial order cuts it, to set beside that
    // pipeline; and with the cells fitted in parallel, on every core (as the tool runs it)
    auto cut_in_spatial_order = [](Part& q) {
      q.work = q.spatial;
      keep_cut_cells(q, whole_pipeline<CGAL::Sequential_tag>(q.work));
    };
    register_stage("8_fit_cell_geometry_spatial_order", p, fit_cells, true, cut_in_spatial_order);
    register_stage("8_fit_cell_geometry_spatial_order_parallel", p, [](Part& q) {
      const auto fim = get(boost::face_index, q.work);
      const auto cells = PL::fit_cell_geometry(q.work, boost::make_iterator_property_map(q.cut_cell.begin(), fim),
                                               boost::make_iterator_property_map(q.cut_type.begin(), fim), q.cut_cells,
                                               CGAL::parameters::concurrency_tag(CGAL::Parallel_if_available_tag()));
      benchmark::DoNotOptimize(cells.data());
    }, true, cut_in_spatial_order);
    register_stage("all_whole_pipeline", p, [](Part& q) { whole_pipeline<CGAL::Sequential_tag>(q.work); }, true, fresh_copy);
    // the same on the part stored in spatial order (sort_polygon_soup_spatially), and
    // the cost of that sort
    register_stage("all_whole_pipeline_spatial_order", p, [](Part& q) { whole_pipeline<CGAL::Sequential_tag>(q.work); }, true,
                   [](Part& q) { q.work = q.spatial; });
    // and with the parallel modes, on every core the machine has (as the tool runs it)
    register_stage("all_whole_pipeline_spatial_order_parallel", p,
                   [](Part& q) { whole_pipeline<CGAL::Parallel_if_available_tag>(q.work); }, true,
                   [](Part& q) { q.work = q.spatial; });
    register_stage("0_sort_polygon_soup_spatially", p, [](Part& q) {
      PL::sort_polygon_soup_spatially(q.work_points, q.work_triangles);
      benchmark::DoNotOptimize(q.work_triangles.data());
    }, false, [](Part& q) { q.work_points = q.soup_points; q.work_triangles = q.soup_triangles; });
    register_stage("0_read_and_repair", p, [](Part& q) {
      const tool::Input_mesh in = tool::read_input(q.path);
      benchmark::DoNotOptimize(in.mesh.number_of_faces());
    }, false);
    register_stage("0_read_and_repair_cgal", p, [](Part& q) {
      const Mesh m = read_and_repair_with_cgal(q.path);
      benchmark::DoNotOptimize(m.number_of_faces());
    }, false);
#ifdef SMPL_TOOL_PATH
    register_stage("all_tool_end_to_end", p, [](Part& q) {
      const std::string out = (std::filesystem::temp_directory_path() / "pipeline_benchmark_tool_output.ply").string();
      const std::string command = std::string("\"") + SMPL_TOOL_PATH + "\" \"" + q.path + "\" -o \"" + out + "\" --quiet > /dev/null";
      if(std::system(command.c_str()) != 0) std::cerr << "the tool failed: " << command << "\n";
      std::filesystem::remove(out);
    }, false);
#endif
    register_stage("1-4_compute_feature_graph", p, [](Part& q) {
      std::vector<std::size_t> r(q.mesh.number_of_faces());
      auto g = PL::compute_feature_graph(q.mesh, rmap(r, q.mesh));
      benchmark::DoNotOptimize(g.nodes.data());
    });
#ifdef CGAL_LINKED_WITH_TBB
    // The stages as the tool runs them (in spatial order, parallel modes), on at most 1, 2
    // and all threads: the speed-up per stage. Named tN_STAGE/PART.
    for(const std::size_t threads : thread_counts())
    {
      const std::string t = "t" + std::to_string(threads) + "_";
      auto limited = [threads](auto stage_fn) {
        return [threads, stage_fn](Part& q) {
          const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
          stage_fn(q);
        };
      };
      register_stage(t + "curvatures", p, limited([](Part& q) { benchmark::DoNotOptimize(spatial_curvatures(q)); }), false);
      register_stage(t + "feature_graph", p, limited([](Part& q) {
        std::vector<std::size_t> r(q.spatial.number_of_faces());
        auto g = PL::compute_feature_graph(q.spatial, rmap(r, q.spatial),
                                           parallel_mode.face_curvature_map(spatial_fmap(q)).edge_is_feature_map(spatial_creases(q)));
        benchmark::DoNotOptimize(g.nodes.data());
      }), false);
      register_stage(t + "smoothing", p, limited([](Part& q) {
        auto curves = PL::smooth_feature_curves(q.spatial, q.spatial_graph, parallel_mode.face_curvature_map(spatial_fmap(q)));
        benchmark::DoNotOptimize(curves.data());
      }), false);
      register_stage(t + "patch_layout", p, limited([](Part& q) {
        auto layout = PL::compute_patch_layout(q.spatial, q.spatial_graph, q.spatial_curves,
                                               parallel_mode.face_curvature_map(spatial_fmap(q)));
        benchmark::DoNotOptimize(layout.curves.data());
      }), false);
      auto cut_spatial = [](Part& q) {
        Mesh& m = q.work;
        auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
        auto type = m.add_property_map<Mesh::Face_index, PL::Cell_type>("f:type").first;
        auto source = m.add_property_map<Mesh::Face_index, std::size_t>("f:source").first;
        PL::split_along_patch_layout(m, q.spatial_graph, q.spatial_layout, patch, type, source);
      };
      register_stage(t + "cutting", p, limited(cut_spatial), false, [](Part& q) { q.work = q.spatial; });
      register_stage(t + "cell_geometry", p, limited([](Part& q) {
        const auto fim = get(boost::face_index, q.work);
        const auto cells = PL::fit_cell_geometry(q.work, boost::make_iterator_property_map(q.cut_cell.begin(), fim),
                                                 boost::make_iterator_property_map(q.cut_type.begin(), fim), q.cut_cells, parallel_mode);
        benchmark::DoNotOptimize(cells.data());
      }), false, [cut_spatial](Part& q) {
        q.work = q.spatial;
        cut_spatial(q);
        keep_cut_cells(q, q.spatial_layout.cells.size());
      });
    }
#endif
    if(!peers) continue;
    register_stage("peer_jet_fitting_curvatures", p, [](Part& q) {
      std::vector<peers::Jet_curvatures> c;
      peers::jet_fitting_curvatures(q.mesh, c);
      benchmark::DoNotOptimize(c.data());
    }, true);
    register_stage("peer_vsa", p, [](Part& q) {
      auto proxy = peers::vsa_partition(q.mesh, q.brep_surfaces);
      benchmark::DoNotOptimize(proxy.data());
    }, true);
    register_stage("peer_plane_region_growing", p, [](Part& q) {
      auto label = peers::plane_region_growing_partition(q.mesh, mean_edge_length(q.mesh));
      benchmark::DoNotOptimize(label.data());
    }, true);
    register_stage("peer_sharp_edges_segmentation", p, [](Part& q) {
      auto label = peers::sharp_edges_partition(q.mesh);
      benchmark::DoNotOptimize(label.data());
    }, true);
    register_stage("peer_efficient_ransac", p, [](Part& q) {
      auto label = peers::efficient_ransac_partition(q.mesh, mean_edge_length(q.mesh));
      benchmark::DoNotOptimize(label.data());
    }, true);
  }

  int n = int(rest.size());
  benchmark::Initialize(&n, rest.data());
  Summary_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_summary();
  benchmark::Shutdown();
  return 0;
}
