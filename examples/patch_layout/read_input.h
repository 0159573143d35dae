// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's input: any polygon file CGAL reads, turned into a clean triangle mesh with
// CGAL's soup and mesh repair functions, or refused with a message. What was repaired
// is counted for the report; every face remembers the input face (in file order) it
// comes from.

#ifndef SMPL_TOOL_READ_INPUT_H
#define SMPL_TOOL_READ_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh_patch_layout/spatial_order.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// Input the tool cannot process: reported as one "error: ..." line, exit code 1.
struct Input_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Repairs
{
  std::size_t merged_duplicate_points = 0;  // points at the same position as an earlier one
  std::size_t removed_degenerate_polygons = 0; // with fewer than 3 distinct corners, or repeated
  std::size_t merged_duplicate_polygons = 0; // triangles with the same corners as an earlier one
  std::size_t split_non_manifold_edges = 0; // edges of more than two faces, split into manifold surfaces
  std::size_t split_non_manifold_vertices = 0; // copies of points made to separate the fans of a vertex or an edge
  std::size_t triangulated_polygons = 0;    // polygons with more than 3 corners
  std::size_t removed_zero_area_faces = 0;  // needles and caps, removed by edge collapses and flips
  std::size_t removed_isolated_vertices = 0;
  bool any() const
  {
    return merged_duplicate_points + removed_degenerate_polygons + merged_duplicate_polygons + split_non_manifold_edges +
           split_non_manifold_vertices + triangulated_polygons + removed_zero_area_faces + removed_isolated_vertices > 0;
  }
};

struct Input_mesh
{
  Mesh mesh;                           // garbage collected: face indices 0..n-1
  std::vector<std::size_t> input_face; // per face index: the polygon of the file it comes from
  Repairs repairs;
};

inline bool zero_area(const Mesh& m, Mesh::Face_index f)
{
  const auto h = m.halfedge(f);
  const K::Point_3 &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
  const double longest = std::max({CGAL::squared_distance(a, b), CGAL::squared_distance(b, c), CGAL::squared_distance(c, a)});
  return !(CGAL::cross_product(b - a, c - a).squared_length() > 1e-20 * longest * longest);
}

// Reads an ASCII OFF file ("OFF" header, no colours needed) into a polygon soup, checking
// every count and index against what the file holds, so that a corrupt header cannot
// make it allocate or loop beyond the file's size. Returns false if `text` is not plain
// OFF (other formats and OFF variants go to CGAL's readers); throws Input_error if it is
// OFF but malformed.
inline bool read_plain_off(const std::string& text, const std::string& path, std::vector<K::Point_3>& points,
                           std::vector<std::vector<std::size_t>>& polygons)
{
  std::size_t pos = 0;
  auto bad = [&](const std::string& what) { return Input_error("'" + path + "' is not a valid OFF file: " + what); };
  // the next line that is not empty or a comment, split at white space
  auto next_line = [&](std::vector<const char*>& tokens, std::string& line) {
    while(pos < text.size())
    {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      line.assign(text, pos, end - pos);
      pos = end + 1;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos) line.resize(hash);
      tokens.clear();
      for(std::size_t i = 0; i < line.size(); ++i)
      {
        if(std::isspace(static_cast<unsigned char>(line[i]))) { line[i] = '\0'; continue; }
        if(i == 0 || line[i - 1] == '\0') tokens.push_back(line.c_str() + i);
      }
      if(!tokens.empty()) return true;
    }
    return false;
  };
  auto to_count = [&](const char* t, std::size_t limit, const char* what) {
    char* end = nullptr;
    const long long v = std::strtoll(t, &end, 10);
    if(end == t || *end != '\0' || v < 0 || std::size_t(v) > limit) throw bad(std::string("bad ") + what + " '" + t + "'");
    return std::size_t(v);
  };
  std::vector<const char*> tokens;
  std::string line;
  if(!next_line(tokens, line)) return false;
  // OFF, and its variants with colours, normals or texture coordinates after each
  // vertex's coordinates (COFF, NOFF, STOFF, CNOFF, ...): only the coordinates are read
  const std::string header = tokens[0];
  const bool off = header.size() >= 3 && header.compare(header.size() - 3, 3, "OFF") == 0 &&
                   header.find_first_of("4n") == std::string::npos;
  if(!off) return false;
  for(const char* t : tokens)
    if(std::string(t) == "BINARY") throw bad("binary OFF is not read, convert it to ASCII");
  // the counts may follow on the header line or on the next one
  std::vector<const char*> counts(tokens.begin() + 1, tokens.end());
  std::string count_line;
  if(counts.empty())
  {
    if(!next_line(tokens, count_line)) throw bad("no vertex and face counts");
    counts = tokens;
  }
  if(counts.size() < 2) throw bad("no vertex and face counts");
  const std::size_t limit = text.size() / 2 + 1; // a vertex or a face takes at least two bytes
  const std::size_t nv = to_count(counts[0], limit, "vertex count"), nf = to_count(counts[1], limit, "face count");
  points.clear();
  polygons.clear();
  points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(!next_line(tokens, line) || tokens.size() < 3) throw bad("vertex " + std::to_string(i) + " is missing or has fewer than 3 coordinates");
    double c[3];
    for(int k = 0; k < 3; ++k)
    {
      char* end = nullptr;
      c[k] = std::strtod(tokens[k], &end);
      if(end == tokens[k] || *end != '\0') throw bad("vertex " + std::to_string(i) + " has a coordinate that is not a number");
    }
    points.emplace_back(c[0], c[1], c[2]);
  }
  polygons.reserve(nf);
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(!next_line(tokens, line)) throw bad("face " + std::to_string(i) + " is missing");
    const std::size_t n = to_count(tokens[0], tokens.size() - 1, "number of face corners");
    std::vector<std::size_t> polygon(n);
    for(std::size_t k = 0; k < n; ++k) polygon[k] = to_count(tokens[k + 1], nv == 0 ? 0 : nv - 1, "vertex index");
    polygons.push_back(std::move(polygon));
  }
  return true;
}

inline Input_mesh read_input(const std::string& path)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec))
    throw Input_error("cannot read '" + path + "': no such file");
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool read = false;
  {
    std::ifstream is(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    read = is.good() || is.eof() ? read_plain_off(text, path, points, polygons) : false;
  }
  // any other .off file is not OFF: CGAL's OFF scanner is not given corrupt headers
  const std::string extension = std::filesystem::path(path).extension().string();
  if(!read && (extension == ".off" || extension == ".OFF"))
    throw Input_error("cannot read '" + path + "' as a polygon mesh: it does not start with an OFF header");
  if(!read)
  {
    try { read = CGAL::IO::read_polygon_soup(path, points, polygons); }
    catch(const std::exception&) { read = false; } // e.g. std::bad_alloc for a corrupt count
  }
  if(!read)
    throw Input_error("cannot read '" + path + "' as a polygon mesh (OFF, OBJ, PLY or STL)");
  if(polygons.empty())
    throw Input_error("'" + path + "' has no faces");
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !std::isfinite(points[i].z()))
      throw Input_error("'" + path + "': vertex " + std::to_string(i) + " has a non-finite coordinate");
  for(const auto& p : polygons)
    for(std::size_t v : p)
      if(v >= points.size()) throw Input_error("'" + path + "': a face refers to vertex " + std::to_string(v) + ", which does not exist");

  Input_mesh in;
  Repairs& r = in.repairs;
  // soup repairs that keep the order of the polygons, so that each can be traced back
  const std::size_t before = points.size();
  PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  r.merged_duplicate_points = before - points.size();
  std::vector<std::size_t> origin; // of each kept polygon
  {
    std::vector<std::vector<std::size_t>> kept;
    for(std::size_t i = 0; i < polygons.size(); ++i)
    {
      std::vector<std::size_t> p = polygons[i];
      p.erase(std::unique(p.begin(), p.end()), p.end()); // a corner repeated in a row
      while(p.size() > 1 && p.front() == p.back()) p.pop_back();
      std::vector<std::size_t> sorted = p;
      std::sort(sorted.begin(), sorted.end());
      if(p.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) { ++r.removed_degenerate_polygons; continue; }
      kept.push_back(p);
      origin.push_back(i);
    }
    polygons.swap(kept);
  }
  if(polygons.empty())
    throw Input_error("'" + path + "' has no face with three distinct corners");
  // polygons with more than three corners: triangulated in the soup, each by the
  // minimal-area triangulation of its outline (PMP::triangulate_hole_polyline; the CDT of
  // PMP::triangulate_faces crashed on a degenerate polygon the fuzzer made), a fan if
  // that finds none; every triangle keeps the origin of its polygon
  {
    std::vector<std::vector<std::size_t>> triangles;
    std::vector<std::size_t> triangle_origin;
    for(std::size_t i = 0; i < polygons.size(); ++i)
    {
      const std::vector<std::size_t>& p = polygons[i];
      if(p.size() > 3)
      {
        ++r.triangulated_polygons;
        std::vector<K::Point_3> outline;
        for(std::size_t v : p) outline.push_back(points[v]);
        std::vector<CGAL::Triple<int, int, int>> patch;
        PMP::triangulate_hole_polyline(outline, std::back_inserter(patch));
        if(patch.size() + 2 != p.size())
        {
          patch.clear();
          for(std::size_t k = 1; k + 1 < p.size(); ++k) patch.emplace_back(0, int(k), int(k + 1));
        }
        for(const auto& t : patch)
        {
          // corners in the order of the outline: the orientation of the polygon
          std::array<int, 3> c = {t.first, t.second, t.third};
          std::sort(c.begin(), c.end());
          triangles.push_back({p[std::size_t(c[0])], p[std::size_t(c[1])], p[std::size_t(c[2])]});
          triangle_origin.push_back(origin[i]);
        }
      }
      else
      {
        triangles.push_back(p);
        triangle_origin.push_back(origin[i]);
      }
    }
    polygons.swap(triangles);
    origin.swap(triangle_origin);
  }
  // the same triangle twice (an STL that stores some triangles twice, with either
  // orientation): the first is kept. CGAL's merge_duplicate_polygons_in_polygon_soup()
  // does the same but does not say which polygons it kept, and `origin` must follow them.
  {
    std::vector<std::pair<std::array<std::size_t, 3>, std::size_t>> keys; // sorted corners, polygon
    keys.reserve(polygons.size());
    for(std::size_t i = 0; i < polygons.size(); ++i)
    {
      std::array<std::size_t, 3> c = {polygons[i][0], polygons[i][1], polygons[i][2]};
      std::sort(c.begin(), c.end());
      keys.emplace_back(c, i);
    }
    std::sort(keys.begin(), keys.end());
    std::vector<char> duplicate(polygons.size(), 0);
    for(std::size_t k = 1; k < keys.size(); ++k)
      if(keys[k].first == keys[k - 1].first) duplicate[keys[k].second] = 1;
    std::vector<std::vector<std::size_t>> kept;
    std::vector<std::size_t> kept_origin;
    for(std::size_t i = 0; i < polygons.size(); ++i)
    {
      if(duplicate[i]) { ++r.merged_duplicate_polygons; continue; }
      kept.push_back(std::move(polygons[i]));
      kept_origin.push_back(origin[i]);
    }
    polygons.swap(kept);
    origin.swap(kept_origin);
  }
  // edges shared by more than two faces: orient_polygon_soup() below duplicates their
  // points until each surface around them is a manifold of its own
  {
    std::vector<std::pair<std::size_t, std::size_t>> edges; // sorted: a run per edge
    edges.reserve(3 * polygons.size());
    for(const auto& p : polygons)
      for(std::size_t k = 0; k < p.size(); ++k) edges.push_back(std::minmax(p[k], p[(k + 1) % p.size()]));
    std::sort(edges.begin(), edges.end());
    for(std::size_t k = 0; k < edges.size();)
    {
      std::size_t end = k + 1;
      while(end < edges.size() && edges[end] == edges[k]) ++end;
      if(end - k > 2) ++r.split_non_manifold_edges;
      k = end;
    }
  }
  const std::size_t before_orient = points.size();
  PMP::orient_polygon_soup(points, polygons); // splits non-manifold edges and vertices, keeps the order of the polygons
  r.split_non_manifold_vertices = points.size() - before_orient;
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Input_error("'" + path + "' cannot be made an oriented manifold surface");
  {
    // neighbours near in memory: the pipeline runs at the speed of the memory otherwise
    // on meshes larger than the cache; `origin` follows the polygons
    const std::vector<std::size_t> before_sort = CGAL::Surface_mesh_patch_layout::sort_polygon_soup_spatially(points, polygons);
    std::vector<std::size_t> sorted_origin(origin.size());
    for(std::size_t k = 0; k < before_sort.size(); ++k) sorted_origin[k] = origin[before_sort[k]];
    origin.swap(sorted_origin);
  }
  PMP::polygon_soup_to_polygon_mesh(points, polygons, in.mesh);
  if(in.mesh.number_of_faces() != polygons.size())
    throw Input_error("'" + path + "': the faces do not form a surface");

  auto input_face = in.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:input_face").first;
  {
    std::size_t i = 0;
    for(auto f : in.mesh.faces()) input_face[f] = origin[i++]; // faces are created in polygon order
  }
  // zero-area faces (collinear corners): removed by collapsing their short or flipping their long edge
  std::size_t degenerate = 0;
  for(auto f : in.mesh.faces()) if(zero_area(in.mesh, f)) ++degenerate;
  if(degenerate > 0)
  {
    PMP::remove_degenerate_faces(in.mesh);
    for(auto f : in.mesh.faces())
      if(zero_area(in.mesh, f))
        throw Input_error("'" + path + "' has faces of zero area that could not be removed");
    r.removed_zero_area_faces = degenerate;
  }
  r.removed_isolated_vertices = PMP::remove_isolated_vertices(in.mesh);
  if(in.mesh.number_of_faces() == 0)
    throw Input_error("'" + path + "' has no face left after removing the degenerate ones");
  in.mesh.collect_garbage();
  // the repairs can leave a broken halfedge structure on some tiny degenerate inputs
  // (found by the fuzzer); say so here rather than from the first step of the pipeline
  if(!in.mesh.is_valid(false))
    throw Input_error("'" + path + "' could not be repaired into a valid mesh (CGAL::Surface_mesh::is_valid() fails)");
  for(auto f : in.mesh.faces()) in.input_face.push_back(input_face[f]);
  in.mesh.remove_property_map(input_face);
  return in;
}

} // namespace tool

#endif
