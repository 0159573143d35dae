// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality of the patch layout against B-rep ground truth, one row per part:
//
//   score_parts FOLDER     (parts NAME.off with NAME.gt, as made by scripts/make_parts.py)
//
// Columns: B-rep surfaces by class (planes/fillets/node blends) against cells by type;
// share of the area whose cell type is the B-rep class; surfaces matched one to one by a
// cell with IoU > 0.8; mean and 95th percentile distance from the cell boundaries to the
// B-rep boundaries, in mean edge lengths; time of the whole pipeline (no file I/O).
// Faces of class 4 (blends cut open by the border) are not scored.

#include <CGAL/Surface_mesh_patch_layout/patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Face_index face_descriptor;

namespace {

// Segments between faces of different labels (no border edges).
template <class Label>
std::vector<K::Segment_3> label_boundaries(const Mesh& m, const Label& label)
{
  std::vector<K::Segment_3> out;
  for(auto e : m.edges())
  {
    const auto h = m.halfedge(e);
    const face_descriptor a = m.face(h), b = m.face(m.opposite(h));
    if(a == Mesh::null_face() || b == Mesh::null_face() || label(a) == label(b)) continue;
    out.emplace_back(m.point(m.source(h)), m.point(m.target(h)));
  }
  return out;
}

struct Row
{
  std::string name;
  std::size_t faces = 0;
  std::size_t brep[3] = {0, 0, 0}, cells[3] = {0, 0, 0};
  double type_share = 0, mean_distance = 0, p95_distance = 0, seconds = 0;
  std::size_t surfaces = 0, matched = 0;
};

bool score(const std::string& off, const std::string& gt, Row& row)
{
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(off, input) || input.is_empty()) return false;
  std::vector<int> surface, cls;
  {
    std::ifstream is(gt);
    int s, c;
    while(is >> s >> c) { surface.push_back(s); cls.push_back(c); }
  }
  if(surface.size() != input.number_of_faces()) return false;
  row.faces = input.number_of_faces();
  {
    std::map<int, int> class_of;
    for(std::size_t i = 0; i < surface.size(); ++i) class_of[surface[i]] = cls[i];
    for(const auto& sc : class_of) if(sc.second >= 0 && sc.second < 3) ++row.brep[sc.second];
  }

  Mesh m = input;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::size_t> region(m.number_of_faces());
  const auto graph = PL::compute_feature_graph(m, boost::make_iterator_property_map(region.begin(), get(boost::face_index, m)));
  const auto layout = PL::compute_patch_layout(m, graph);
  auto patch = m.add_property_map<face_descriptor, std::size_t>("f:patch").first;
  auto type = m.add_property_map<face_descriptor, PL::Cell_type>("f:type").first;
  auto source = m.add_property_map<face_descriptor, std::size_t>("f:source").first;
  PL::split_along_patch_layout(m, graph, layout, patch, type, source);
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for(const auto& c : layout.cells) ++row.cells[int(c.type)];

  // area shares and IoU
  double total = 0, right = 0;
  std::map<int, double> surface_area;
  std::map<std::size_t, double> cell_area;
  std::map<std::pair<int, std::size_t>, double> both;
  for(face_descriptor f : m.faces())
  {
    const std::size_t src = source[f];
    if(cls[src] == 4) continue;
    const double a = PMP::face_area(f, m);
    total += a;
    if(int(type[f]) == cls[src]) right += a;
    surface_area[surface[src]] += a;
    cell_area[patch[f]] += a;
    both[{surface[src], patch[f]}] += a;
  }
  row.type_share = right / total;
  row.surfaces = surface_area.size();
  std::set<std::size_t> used;
  for(const auto& sa : surface_area)
    for(const auto& ca : cell_area)
    {
      auto it = both.find({sa.first, ca.first});
      if(it != both.end() && it->second / (sa.second + ca.second - it->second) > 0.8 && used.insert(ca.first).second)
      { ++row.matched; break; }
    }
  if(std::getenv("SCORE_VERBOSE"))
    for(const auto& sa : surface_area)
    {
      double best = 0; std::size_t bc = 0;
      for(const auto& ca : cell_area)
      {
        auto it = both.find({sa.first, ca.first});
        if(it == both.end()) continue;
        const double iou = it->second / (sa.second + ca.second - it->second);
        if(iou > best) { best = iou; bc = ca.first; }
      }
      int c = -1; for(std::size_t i = 0; i < surface.size(); ++i) if(surface[i] == sa.first) { c = cls[i]; break; }
      if(best <= 0.8) std::fprintf(stderr, "  surface %d class %d best IoU %.2f (cell %zu type %d)\n", sa.first, c, best, bc, int(layout.cells[bc].type));
    }

  // boundary distances: cell boundaries of the cut mesh to the B-rep boundaries
  std::vector<face_descriptor> input_faces(input.faces().begin(), input.faces().end());
  const auto brep = label_boundaries(input, [&](face_descriptor f) { return surface[f]; });
  const auto cells = label_boundaries(m, [&](face_descriptor f) { return patch[f]; });
  double h = 0;
  for(auto e : input.edges()) h += std::sqrt(CGAL::squared_distance(input.point(input.source(input.halfedge(e))), input.point(input.target(input.halfedge(e)))));
  h /= double(input.number_of_edges());
  typedef std::vector<K::Segment_3>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<K, Iterator> Primitive;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(brep.begin(), brep.end());
  tree.accelerate_distance_queries();
  std::vector<double> d;
  for(const K::Segment_3& s : cells) d.push_back(std::sqrt(tree.squared_distance(CGAL::midpoint(s.source(), s.target()))) / h);
  if(!d.empty())
  {
    for(double x : d) row.mean_distance += x / double(d.size());
    std::sort(d.begin(), d.end());
    row.p95_distance = d[std::size_t(0.95 * double(d.size() - 1))];
  }
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2) { std::cerr << "usage: score_parts FOLDER\n"; return 2; }
  std::vector<std::string> names;
  for(const auto& entry : std::filesystem::directory_iterator(argv[1]))
    if(entry.path().extension() == ".off" && std::filesystem::exists(std::filesystem::path(entry.path()).replace_extension(".gt")))
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  std::printf("| part | triangles | B-rep planes/fillets/nodes | cells face/fillet/node | type share | matched IoU>0.8 | boundary distance mean / p95 (h) | time (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  int status = 0;
  for(const std::string& n : names)
  {
    Row r;
    const std::string base = std::string(argv[1]) + "/" + n;
    try
    {
      if(!score(base + ".off", base + ".gt", r)) { std::printf("| %s | cannot read the part or its ground truth |\n", n.c_str()); status = 1; continue; }
    }
    catch(const std::exception& e) { std::printf("| %s | error: %s |\n", n.c_str(), e.what()); status = 1; continue; }
    std::printf("| %s | %zu | %zu/%zu/%zu | %zu/%zu/%zu | %.1f %% | %zu/%zu | %.2f / %.2f | %.2f |\n", n.c_str(), r.faces,
                r.brep[0], r.brep[1], r.brep[2], r.cells[0], r.cells[1], r.cells[2], 100 * r.type_share, r.matched, r.surfaces,
                r.mean_distance, r.p95_distance, r.seconds);
  }
  return status;
}
