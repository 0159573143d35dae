// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality against B-rep ground truth, one row per part and method:
//
//   score_parts FOLDER [--no-peers] [--details] [--tau X] [--refine] [--geometry BREP_FOLDER]
//   (parts NAME.off with NAME.gt, as made by scripts/make_parts.py)
//
// --tau: our flatness threshold for every part instead of the default (to explore parts
// whose primary surfaces are not all planes). --refine: ours on every part refined first
// (as the tool's --refine), not only on the coarse tessellations.
// --details: after each part's row of ours, the mean best IoU of the B-rep surfaces of each
// class, and one line per surface not matched (best IoU at most 0.8): its id, class, best
// IoU and centroid, to find it in a picture.
// --geometry: after each part's row of ours, the geometry fit_cell_geometry() gives its
// cells against that of the B-rep surfaces they matched, read from BREP_FOLDER/NAME.brep
// (scripts/brep_geometry.py): the face patches of the B-rep's surface type and the largest
// errors of their normals, radii and cone angles; the median and largest relative error of
// the constant fillet radii; of variable-radius fillets the larger error of their two end
// radii; the B-rep adjacencies between matched surfaces that are neighbours in the layout,
// and the neighbours that are no B-rep adjacency.
//
// Methods: our patch layout (defaults, mesh cut along the layout; a coarse tessellation refined first, as the tool does), and the CGAL peers
// scored the same way as patch partitions (benchmark/peers.h): VSA with as many proxies as
// the part has B-rep surfaces, plane region growing, the segmentation by sharp edges at 1
// degree, and Efficient RANSAC on the faces. After each part, the method that matched the
// most surfaces; at the end, per method, the surfaces matched over all parts and the parts
// where it matched the most (ties count for each). Class 3 in the ground truth (another
// primary face, as in the labels of real parts) is scored as a face (class 0). Columns: B-rep surfaces by
// class (planes/fillets/node blends) against patches (by type for ours); share of the
// area whose patch type is the B-rep class (ours only: the peers give no types); B-rep
// surfaces matched one to one by a patch with IoU > 0.8; mean and 95th percentile
// distance from the patch boundaries to the B-rep boundaries, in mean edge lengths; time
// (no file I/O); F1 score by area of the patches typed fillet or node patch against the
// B-rep blends (classes 1 and 2; ours only). Faces of class 4 (blends cut open by the border) are not scored.

#include "brep_scoring.h"
#include "cell_geometry_score.h"
#include "peers.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/refine_tessellation.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
using scoring::Mesh;
typedef Mesh::Face_index face_descriptor;

namespace {

struct Part
{
  Mesh mesh;
  std::vector<int> surface, cls;
  std::size_t brep[3] = {0, 0, 0}, surfaces = 0;
};

bool load(const std::string& base, Part& p)
{
  if(!CGAL::IO::read_polygon_mesh(base + ".off", p.mesh) || p.mesh.is_empty()) return false;
  std::ifstream is(base + ".gt");
  int s, c;
  while(is >> s >> c) { p.surface.push_back(s); p.cls.push_back(c == 3 ? 0 : c); }
  if(p.surface.size() != p.mesh.number_of_faces()) return false;
  std::map<int, int> class_of;
  for(std::size_t i = 0; i < p.surface.size(); ++i) class_of[p.surface[i]] = p.cls[i];
  for(const auto& sc : class_of) if(sc.second >= 0 && sc.second < 3) ++p.brep[sc.second];
  p.surfaces = class_of.size();
  return true;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Surfaces matched per method: on the part being scored, and over all parts.
struct Tally
{
  std::vector<std::pair<std::string, std::size_t>> part;      // (method, matched) on this part
  std::map<std::string, std::array<std::size_t, 3>> total;     // method: matched, surfaces, parts where best
  std::vector<std::string> order;                              // methods in the order first seen
  void add(const std::string& method, std::size_t matched, std::size_t surfaces)
  {
    part.emplace_back(method, matched);
    if(!total.count(method)) order.push_back(method);
    auto& t = total[method];
    t[0] += matched;
    t[1] += surfaces;
  }
  // the methods that matched the most on this part, and a new part
  std::string close_part()
  {
    std::size_t best = 0;
    for(const auto& m : part) best = (std::max)(best, m.second);
    std::string names;
    for(const auto& m : part)
      if(m.second == best) { names += (names.empty() ? "" : ", ") + m.first; ++total[m.first][2]; }
    part.clear();
    return names + " (" + std::to_string(best) + ")";
  }
};
Tally tally;

void print_row(const std::string& name, const char* method, const Part& p, const std::string& patches,
               const scoring::Partition_score& s, double seconds)
{
  tally.add(method, s.matched, s.surfaces);
  char share[32] = "-", blend_f1[32] = "-";
  if(std::isfinite(s.type_share)) std::snprintf(share, sizeof share, "%.1f %%", 100 * s.type_share);
  if(std::isfinite(s.blend_f1)) std::snprintf(blend_f1, sizeof blend_f1, "%.3f", s.blend_f1);
  std::printf("| %s | %s | %zu | %zu/%zu/%zu | %s | %s | %zu/%zu | %.2f / %.2f | %.2f | %s |\n", name.c_str(), method,
              p.mesh.number_of_faces(), p.brep[0], p.brep[1], p.brep[2], patches.c_str(), share, s.matched, s.surfaces,
              s.mean_distance, s.p95_distance, seconds, blend_f1);
}

void print_unmatched(const Part& p, const scoring::Partition_score& s)
{
  std::map<int, std::array<double, 4>> centroid; // surface -> area-weighted sum of face centroids, area
  for(face_descriptor f : p.mesh.faces())
  {
    const auto h = p.mesh.halfedge(f);
    const auto a = p.mesh.point(p.mesh.source(h)), b = p.mesh.point(p.mesh.target(h)),
               c = p.mesh.point(p.mesh.target(p.mesh.next(h)));
    const double area = std::sqrt(CGAL::to_double(CGAL::squared_area(a, b, c)));
    auto& sum = centroid[p.surface[std::size_t(f)]];
    const auto m = CGAL::centroid(a, b, c);
    sum[0] += area * m.x(); sum[1] += area * m.y(); sum[2] += area * m.z(); sum[3] += area;
  }
  double sum[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for(const auto& entry : s.best_iou)
    if(entry.second.first >= 0 && entry.second.first < 3) { sum[entry.second.first] += entry.second.second; ++count[entry.second.first]; }
  std::printf("    mean best IoU: planes %.3f, fillets %.3f, node blends %.3f\n", count[0] ? sum[0] / count[0] : 0.,
              count[1] ? sum[1] / count[1] : 0., count[2] ? sum[2] / count[2] : 0.);
  for(const auto& entry : s.best_iou)
  {
    if(entry.second.second > 0.8) continue;
    const auto& sum = centroid[entry.first];
    std::printf("    surface %d class %d best IoU %.3f at (%.3f, %.3f, %.3f)\n", entry.first, entry.second.first,
                entry.second.second, sum[0] / sum[3], sum[1] / sum[3], sum[2] / sum[3]);
  }
}

void print_geometry(const Part& p, const scoring::Partition_score& s, const Mesh& m, std::size_t number_of_cells,
                    const std::string& brep_path)
{
  const auto brep = scoring::read_brep(brep_path);
  if(brep.empty()) { std::printf("    geometry: cannot read %s\n", brep_path.c_str()); return; }
  const auto patch = m.property_map<face_descriptor, std::size_t>("f:patch").first;
  const auto type = m.property_map<face_descriptor, PL::Cell_type>("f:type").first;
  const auto cells = PL::fit_cell_geometry(m, patch, type, number_of_cells);
  const auto g = scoring::score_cell_geometry(p.mesh, p.surface, p.cls, s.match, cells, brep);
  auto pct = [](double x) { return 100 * x; };
  const double worst_fillet = g.fillet_radius.empty() ? 0 : *std::max_element(g.fillet_radius.begin(), g.fillet_radius.end());
  const double worst_end = g.end_radius.empty() ? 0 : *std::max_element(g.end_radius.begin(), g.end_radius.end());
  std::printf("    geometry: face types %zu/%zu (errors: %zu plane normals %.3f deg, %zu cylinder and sphere radii %.2f %%, "
              "%zu cone angles %.3f deg); %zu fillet radii median %.2f %% max %.2f %%; %zu variable fillets' end radii max %.2f %% "
              "(median %.2f %%); adjacency %zu/%zu, %zu extra\n",
              g.faces_typed, g.faces, g.planes, g.plane_normal_deg, g.rounds, pct(g.round_radius), g.cones, g.cone_half_angle_deg,
              g.fillet_radius.size(), pct(scoring::median(g.fillet_radius)), pct(worst_fillet), g.end_radius.size(), pct(worst_end),
              pct(scoring::median(g.end_radius)), g.adjacent_found, g.adjacent, g.extra);
}

void score_ours(const std::string& name, const Part& p, bool details, double tau, bool refine, const std::string& brep_path)
{
  const auto start = std::chrono::steady_clock::now();
  // a coarse tessellation is refined first, as the tool does; input_of: per refined face, the face of the part
  Mesh m;
  std::vector<std::size_t> input_of;
  if(refine || PL::is_coarse_tessellation(p.mesh))
    for(face_descriptor f : PL::refine_tessellation(p.mesh, m)) input_of.push_back(std::size_t(f));
  else
    m = p.mesh;
  std::vector<std::size_t> region(m.number_of_faces());
  const auto region_map = boost::make_iterator_property_map(region.begin(), get(boost::face_index, m));
  const auto graph = tau > 0 ? PL::compute_feature_graph(m, region_map, CGAL::parameters::flatness_threshold(tau))
                             : PL::compute_feature_graph(m, region_map);
  const auto layout = PL::compute_patch_layout(m, graph);
  auto patch = m.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = m.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = m.add_property_map<face_descriptor, std::size_t>("f:source").first;
  PL::split_along_patch_layout(m, graph, layout, patch, type, source);
  const double seconds = seconds_since(start);
  std::size_t cells[3] = {0, 0, 0};
  for(const auto& c : layout.cells) ++cells[int(c.type)];
  std::vector<std::size_t> patch_of, source_of;
  std::vector<int> type_of;
  for(face_descriptor f : m.faces())
  {
    patch_of.push_back(patch[f]);
    source_of.push_back(input_of.empty() ? source[f] : input_of[source[f]]);
    type_of.push_back(int(type[f]));
  }
  const auto s = scoring::score_partition(p.mesh, m, source_of, p.surface, p.cls, patch_of, &type_of);
  print_row(name, "patch layout", p, std::to_string(cells[0]) + "/" + std::to_string(cells[1]) + "/" + std::to_string(cells[2]), s, seconds);
  if(details) print_unmatched(p, s);
  if(!brep_path.empty()) print_geometry(p, s, m, layout.cells.size(), brep_path);
}

void score_peer(const std::string& name, const char* method, const Part& p, const std::vector<std::size_t>& label, double seconds)
{
  std::vector<std::size_t> identity(p.mesh.number_of_faces());
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  const auto s = scoring::score_partition(p.mesh, p.mesh, identity, p.surface, p.cls, label);
  const std::size_t count = std::set<std::size_t>(label.begin(), label.end()).size();
  print_row(name, method, p, std::to_string(count), s, seconds);
}

} // namespace

int main(int argc, char** argv)
{
  bool peers = true, details = false, refine = false;
  double tau = 0; // 0: the default flatness threshold
  std::string brep_folder;
  for(int i = 2; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--no-peers") == 0) peers = false;
    else if(std::strcmp(argv[i], "--details") == 0) details = true;
    else if(std::strcmp(argv[i], "--refine") == 0) refine = true;
    else if(std::strcmp(argv[i], "--geometry") == 0 && i + 1 < argc) brep_folder = argv[++i];
    else if(std::strcmp(argv[i], "--tau") == 0 && i + 1 < argc && (tau = std::atof(argv[i + 1])) > 0) ++i;
    else argc = 0;
  }
  if(argc < 2 || argv[1][0] == '-')
  {
    std::cerr << "usage: score_parts FOLDER [--no-peers] [--details] [--tau X] [--refine] [--geometry BREP_FOLDER]\n";
    return 2;
  }
  std::error_code error;
  if(!std::filesystem::is_directory(argv[1], error))
  {
    std::cerr << "score_parts: " << argv[1] << " is not a folder\n";
    return 2;
  }
  std::vector<std::string> names;
  for(const auto& entry : std::filesystem::directory_iterator(argv[1]))
    if(entry.path().extension() == ".off" && std::filesystem::exists(std::filesystem::path(entry.path()).replace_extension(".gt")))
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  std::printf("| part | method | triangles | B-rep planes/fillets/nodes | patches (face/fillet/node) | type share | matched IoU>0.8 | boundary distance mean / p95 (h) | time (s) | blend F1 (area) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  int status = 0;
  for(const std::string& n : names)
  {
    Part p;
    if(!load(std::string(argv[1]) + "/" + n, p)) { std::printf("| %s | cannot read the part or its ground truth |\n", n.c_str()); status = 1; continue; }
    try { score_ours(n, p, details, tau, refine, brep_folder.empty() ? std::string() : brep_folder + "/" + n + ".brep"); }
    catch(const std::exception& e) { std::printf("| %s | patch layout | error: %s |\n", n.c_str(), e.what()); status = 1; }
    if(!peers) continue;
    const double h = scoring::mean_edge_length(p.mesh);
    auto start = std::chrono::steady_clock::now();
    const auto vsa = peers::vsa_partition(p.mesh, p.surfaces);
    score_peer(n, "VSA", p, vsa, seconds_since(start));
    start = std::chrono::steady_clock::now();
    const auto planes = peers::plane_region_growing_partition(p.mesh, h);
    score_peer(n, "plane region growing", p, planes, seconds_since(start));
    start = std::chrono::steady_clock::now();
    const auto sharp = peers::sharp_edges_partition(p.mesh);
    score_peer(n, "sharp edges 1 deg", p, sharp, seconds_since(start));
    start = std::chrono::steady_clock::now();
    const auto ransac = peers::efficient_ransac_partition(p.mesh, h);
    score_peer(n, "Efficient RANSAC", p, ransac, seconds_since(start));
    std::printf("| %s | most surfaces matched: %s | | | | | | | |\n", n.c_str(), tally.close_part().c_str());
  }
  if(peers)
  {
    std::printf("\n| method | surfaces matched, all parts | parts where it matched the most |\n|---|---|---|\n");
    for(const std::string& m : tally.order)
    {
      const auto& t = tally.total[m];
      std::printf("| %s | %zu of %zu | %zu of %zu |\n", m.c_str(), t[0], t[1], t[2], names.size());
    }
  }
  return status;
}
