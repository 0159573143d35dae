// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The patch_layout tool's HTML report: one self-contained page (no network) with the cut
// mesh in an interactive 3-D view (viewer.js on three.js, both embedded) and the report's
// tables. The cells' summary (area, neighbours, radius) is computed here from the mesh
// the tool writes.

#ifndef PATCH_LAYOUT_TOOL_HTML_REPORT_H
#define PATCH_LAYOUT_TOOL_HTML_REPORT_H

#include "read_polygon_file.h" // tool::Input_error

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace tool {

#ifdef SMPL_HAVE_VIEWER_SCRIPTS
// Defined in the source file the build generates (cmake/embed_viewer_scripts.cmake), each
// ended by a null pointer: three.js and its OrbitControls, and viewer.js.
extern const char* const viewer_library_scripts[];
extern const char* const viewer_page_script[];
#endif

// Whether this build of the tool can write the HTML report (it needs three.js, from
// Debian's libjs-three, when it is built).
inline bool html_report_available()
{
#ifdef SMPL_HAVE_VIEWER_SCRIPTS
  return true;
#else
  return false;
#endif
}

// What the page says about one cell of the layout.
struct Cell_summary
{
  int type = 0;                                           // 0 face patch, 1 fillet, 2 node patch
  double area = 0;
  std::size_t faces = 0;
  double radius = std::numeric_limits<double>::quiet_NaN(); // none if NaN
  std::vector<std::size_t> neighbours;                    // cells sharing a mesh edge with it, sorted
};

// One table of the page: a title and rows of name and value.
struct Html_table
{
  std::string title;
  std::vector<std::pair<std::string, std::string>> rows;
};

// The int face property `name` of `mesh` (CGAL 5 finds it as a pair, CGAL 6 as an optional).
template <class Point>
auto int_face_property(const CGAL::Surface_mesh<Point>& mesh, const std::string& name)
{
  auto found = mesh.template property_map<typename CGAL::Surface_mesh<Point>::Face_index, int>(name);
#if CGAL_VERSION_NR >= 1060000000
  if(!found) throw Input_error("the result mesh has no face property " + name);
  return *found;
#else
  if(!found.second) throw Input_error("the result mesh has no face property " + name);
  return found.first;
#endif
}

// Area, faces and neighbours of every cell of `mesh`, whose int face properties
// "f:patch" and "f:patch_type" give each face's cell and its type; radius[c] (NaN: none)
// as computed by the caller.
template <class Point>
std::vector<Cell_summary> summarize_cells(const CGAL::Surface_mesh<Point>& mesh, const std::vector<double>& radius)
{
  const auto patch = int_face_property(mesh, "f:patch");
  const auto type = int_face_property(mesh, "f:patch_type");
  std::size_t n = radius.size();
  for(auto f : mesh.faces()) n = std::max(n, std::size_t(patch[f]) + 1);
  std::vector<Cell_summary> cells(n);
  for(auto f : mesh.faces())
  {
    Cell_summary& c = cells[std::size_t(patch[f])];
    c.type = type[f];
    c.area += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
    ++c.faces;
  }
  for(std::size_t i = 0; i < radius.size(); ++i) cells[i].radius = radius[i];
  for(auto e : mesh.edges())
  {
    const auto h = mesh.halfedge(e);
    if(mesh.is_border(e)) continue;
    const std::size_t a = std::size_t(patch[mesh.face(h)]), b = std::size_t(patch[mesh.face(mesh.opposite(h))]);
    if(a == b) continue;
    cells[a].neighbours.push_back(b);
    cells[b].neighbours.push_back(a);
  }
  for(Cell_summary& c : cells)
  {
    std::sort(c.neighbours.begin(), c.neighbours.end());
    c.neighbours.erase(std::unique(c.neighbours.begin(), c.neighbours.end()), c.neighbours.end());
  }
  return cells;
}

// `text` with the characters HTML gives a meaning escaped.
inline std::string html_escaped(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for(char ch : text)
    switch(ch)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  return out;
}

namespace internal {

inline void write_number(std::ostream& os, double x)
{
  if(std::isfinite(x)) os << x;
  else os << "null";
}

// The global `layout` of viewer.js.
template <class Point>
void write_layout_data(std::ostream& os, const CGAL::Surface_mesh<Point>& mesh, const std::vector<Cell_summary>& cells)
{
  const auto patch = int_face_property(mesh, "f:patch");
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  os << "const layout = {\npositions: [";
  std::size_t k = 0;
  for(auto v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    if(k > 0) os << ',';
    if(k % 8 == 7) os << '\n';
    write_number(os, CGAL::to_double(p.x())); os << ',';
    write_number(os, CGAL::to_double(p.y())); os << ',';
    write_number(os, CGAL::to_double(p.z()));
    index[v.idx()] = k++;
  }
  os << "],\ntriangles: [";
  bool first = true;
  for(auto f : mesh.faces())
  {
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if(!first) os << ',';
      first = false;
      os << index[v.idx()];
    }
  }
  os << "],\nface_cell: [";
  first = true;
  for(auto f : mesh.faces())
  {
    if(!first) os << ',';
    first = false;
    os << patch[f];
  }
  os << "],\ncells: [\n";
  for(std::size_t c = 0; c < cells.size(); ++c)
  {
    const Cell_summary& s = cells[c];
    os << (c > 0 ? ",\n" : "") << "{type: " << s.type << ", area: ";
    write_number(os, s.area);
    os << ", faces: " << s.faces << ", radius: ";
    write_number(os, s.radius);
    os << ", neighbours: [";
    for(std::size_t i = 0; i < s.neighbours.size(); ++i) os << (i > 0 ? "," : "") << s.neighbours[i];
    os << "]}";
  }
  os << "]};\n";
}

} // namespace internal

// Writes the page to `path`: `title`, the view of `mesh` (a triangle mesh with the int
// face properties "f:patch" and "f:patch_type"), the cells' table and `tables`.
// Throws Input_error if the file cannot be written or this build has no viewer scripts.
template <class Point>
void write_html_report(const std::string& path, const std::string& title, const CGAL::Surface_mesh<Point>& mesh,
                       const std::vector<Cell_summary>& cells, const std::vector<Html_table>& tables)
{
#ifndef SMPL_HAVE_VIEWER_SCRIPTS
  (void)path; (void)title; (void)mesh; (void)cells; (void)tables;
  throw Input_error("this build of patch_layout cannot write HTML: it was built without three.js (Debian's libjs-three)");
#else
  std::ofstream os(path);
  if(!os) throw Input_error("cannot write '" + path + "'");
  os.precision(7);
  static const char* const type_name[] = {"face patch", "fillet", "node patch"};
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>patch layout: "
     << html_escaped(title) << "</title>\n<style>\n"
     << "body { font-family: sans-serif; margin: 1em; color: #222; }\n"
     << "#main { display: flex; gap: 1em; align-items: flex-start; }\n"
     << "#view { width: 800px; height: 600px; border: 1px solid #ccc; }\n"
     << "#info { min-width: 16em; }\n"
     << "table { border-collapse: collapse; margin-bottom: 1em; }\n"
     << "th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: left; }\n"
     << ".legend span { display: inline-block; width: 1em; height: 1em; vertical-align: middle; margin: 0 0.3em 0 1em; }\n"
     << "</style>\n</head>\n<body>\n<h1>Patch layout of " << html_escaped(title) << "</h1>\n"
     << "<p class=\"legend\">Drag to rotate, wheel to zoom, right-drag to pan, click a cell."
     << "<span style=\"background:#d7e0d2\"></span>face patches<span style=\"background:#295bdb\"></span>fillets"
     << "<span style=\"background:#e63d29\"></span>node patches</p>\n"
     << "<div id=\"main\"><div id=\"view\"></div><div id=\"info\"></div></div>\n";
  for(const Html_table& t : tables)
  {
    os << "<h2>" << html_escaped(t.title) << "</h2>\n<table>\n";
    for(const auto& r : t.rows) os << "<tr><th>" << html_escaped(r.first) << "</th><td>" << html_escaped(r.second) << "</td></tr>\n";
    os << "</table>\n";
  }
  os << "<h2>Cells</h2>\n<table>\n<tr><th>cell</th><th>type</th><th>area</th><th>faces</th><th>radius</th><th>neighbours</th></tr>\n";
  for(std::size_t c = 0; c < cells.size(); ++c)
  {
    const Cell_summary& s = cells[c];
    os << "<tr><td>" << c << "</td><td>" << type_name[std::min(s.type, 2)] << "</td><td>" << s.area << "</td><td>" << s.faces
       << "</td><td>";
    if(std::isfinite(s.radius)) os << s.radius;
    else os << "-";
    os << "</td><td>";
    for(std::size_t i = 0; i < s.neighbours.size(); ++i) os << (i > 0 ? " " : "") << s.neighbours[i];
    os << "</td></tr>\n";
  }
  os << "</table>\n<script>\n";
  for(const char* const* part = viewer_library_scripts; *part; ++part) os << *part;
  os << "\n</script>\n<script>\n";
  internal::write_layout_data(os, mesh, cells);
  os << "</script>\n<script>\n";
  for(const char* const* part = viewer_page_script; *part; ++part) os << *part;
  os << "\n</script>\n</body>\n</html>\n";
  if(!os) throw Input_error("cannot write '" + path + "'");
#endif
}

} // namespace tool

#endif
