// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// patch_layout: the command-line tool that runs the package's pipeline on a mesh file.
// Each stage is a function below; main() reads, runs the stages, writes the outputs.

#include "html_report.h"
#include "json_writer.h"
#include "large_page_allocation.h"
#include "read_input.h"
#include "stage_timer.h"
#include "tool_options.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/detect_creases.h>
#include <CGAL/Surface_mesh_patch_layout/fit_cell_geometry.h>
#include <CGAL/Surface_mesh_patch_layout/label_faces.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>
#include <CGAL/Surface_mesh_patch_layout/refine_tessellation.h>
#include <CGAL/Surface_mesh_patch_layout/smooth_feature_curves.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#if defined(__unix__)
#include <sys/resource.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif
#endif

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef PL::Principal_curvatures<K> Curvatures;
typedef PL::Feature_graph<Mesh> Feature_graph;
typedef PL::Feature_curve<Mesh, K::FT> Feature_curve;
typedef PL::Patch_layout<Mesh, K::FT> Layout;

namespace {

using tool::Input_error;

using tool::Stage_timer;

bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(std::filesystem::equivalent(a, b, ec)) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

// Refuses an output path that would overwrite the input.
void check_outputs(const Tool_options& o)
{
  for(const std::string* out : {&o.output_ply, &o.report_json, &o.curvature_ply, &o.curves_txt, &o.html})
    if(!out->empty() && same_file(*out, o.input))
      throw Usage_error("output '" + *out + "' would overwrite the input");
  if(!o.html.empty() && !tool::html_report_available())
    throw Usage_error("--html: this build has no three.js (install Debian's libjs-three and build again)");
}

// The mesh the pipeline runs on: the input, or its refinement if it is a coarse
// tessellation (see refine_tessellation()).
struct Refinement
{
  bool refined = false;
  Mesh mesh;                         // the refined mesh, if refined
  std::vector<std::size_t> input_of; // per face of `mesh`: the face of the input it lies on
};

Refinement refine_if_coarse(const Mesh& input, const Tool_options& o)
{
  Refinement r;
  if(o.no_refine || (!o.refine && !PL::is_coarse_tessellation(input))) return r;
  const std::vector<face_descriptor> source = PL::refine_tessellation(input, r.mesh);
  r.input_of.reserve(source.size());
  for(face_descriptor f : source) r.input_of.push_back(f.idx());
  r.refined = true;
  return r;
}

// the face curvatures in single precision: what the stages keep of them, at half the memory
typedef PL::Single_precision_curvature_map<K, boost::property_map<Mesh, boost::face_index_t>::const_type> Face_curvature_map;

struct Curvature_result
{
  double ball_radius = 0;
  Face_curvature_map face;
  std::vector<Curvatures> vertex; // by vertex index, only for the curvature PLY
  std::vector<bool> crease;       // by edge index
  void release_arrays()
  {
    face = Face_curvature_map();
    std::vector<Curvatures>().swap(vertex);
    std::vector<bool>().swap(crease);
  }
};

// The face curvatures of the pipeline, which do not cross the creases; the vertex
// curvatures (across all edges) only for the curvature PLY.
Curvature_result compute_curvatures(const Mesh& mesh, const Tool_options& o)
{
  Curvature_result r;
  r.face = Face_curvature_map(mesh.number_of_faces(), get(boost::face_index, mesh));
  const Face_curvature_map& fcm = r.face;
  r.crease.assign(mesh.number_of_edges(), false);
  auto creases = boost::make_iterator_property_map(r.crease.begin(), get(boost::edge_index, mesh));
  const bool any_crease = o.sharpness_angle < 180 &&
                          PL::detect_creases(mesh, creases, CGAL::parameters::sharpness_angle(o.sharpness_angle)
                                                                     .concurrency_tag(CGAL::Parallel_if_available_tag())) > 0;
  // without --curvature-radius the library picks the radius (larger on noisy meshes)
  const auto parallel = CGAL::parameters::concurrency_tag(CGAL::Parallel_if_available_tag());
  auto with_radius = [&](auto&& estimate) { return o.ball_radius ? estimate(parallel.ball_radius(*o.ball_radius)) : estimate(parallel); };
  if(!o.curvature_ply.empty()) // for the file only: the pipeline's are the face curvatures below, with or without it
  {
    r.vertex.resize(mesh.number_of_vertices());
    auto vcm = boost::make_iterator_property_map(r.vertex.begin(), get(boost::vertex_index, mesh));
    with_radius([&](const auto& np) { return PL::estimate_vertex_principal_curvatures(mesh, vcm, np); });
  }
  if(any_crease)
    r.ball_radius = with_radius([&](const auto& np) { return PL::estimate_face_principal_curvatures(mesh, fcm, np.edge_is_feature_map(creases)); });
  else
    r.ball_radius = with_radius([&](const auto& np) { return PL::estimate_face_principal_curvatures(mesh, fcm, np); });
  return r;
}

struct Feature_graph_result
{
  Feature_graph graph;
  std::vector<std::size_t> region; // by face index
};

Feature_graph_result compute_regions(const Mesh& mesh, const Curvature_result& c, const Tool_options& o)
{
  Feature_graph_result r;
  r.region.assign(mesh.number_of_faces(), PL::no_region);
  auto region_map = boost::make_iterator_property_map(r.region.begin(), get(boost::face_index, mesh));
  const Face_curvature_map& fcm = c.face;
  // only the thresholds the user gave are passed: the others take the library defaults
  auto creases = boost::make_iterator_property_map(c.crease.begin(), get(boost::edge_index, mesh));
  auto np = CGAL::parameters::face_curvature_map(fcm).edge_is_feature_map(creases).concurrency_tag(CGAL::Parallel_if_available_tag());
  if(o.tau && o.t) r.graph = PL::compute_feature_graph(mesh, region_map, np.flatness_threshold(*o.tau).stability_threshold(*o.t));
  else if(o.tau)   r.graph = PL::compute_feature_graph(mesh, region_map, np.flatness_threshold(*o.tau));
  else if(o.t)     r.graph = PL::compute_feature_graph(mesh, region_map, np.stability_threshold(*o.t));
  else             r.graph = PL::compute_feature_graph(mesh, region_map, np);
  return r;
}

std::vector<Feature_curve> smooth_curves(const Mesh& mesh, const Curvature_result& c, const Feature_graph_result& fg,
                                         const Tool_options& o)
{
  const Face_curvature_map& fcm = c.face;
  const std::size_t steps = o.smoothing_steps ? *o.smoothing_steps : 200;
  return PL::smooth_feature_curves(mesh, fg.graph, CGAL::parameters::face_curvature_map(fcm).number_of_smoothing_steps(steps)
                                                     .concurrency_tag(CGAL::Parallel_if_available_tag()));
}

Layout compute_layout(const Mesh& mesh, const Curvature_result& c, const Feature_graph_result& fg,
                      const std::vector<Feature_curve>& curves)
{
  const Face_curvature_map& fcm = c.face;
  return PL::compute_patch_layout(mesh, fg.graph, curves, CGAL::parameters::face_curvature_map(fcm)
                                                     .concurrency_tag(CGAL::Parallel_if_available_tag()));
}

// A colour per id, light and well apart for neighbouring ids (golden-ratio hues).
CGAL::IO::Color color_of(std::size_t id, double saturation = 0.45, double value = 0.95)
{
  const double hue = std::fmod(0.61803398875 * double(id), 1.0) * 6;
  const int sector = int(hue);
  const double f = hue - sector, p = value * (1 - saturation), q = value * (1 - saturation * f),
               t = value * (1 - saturation * (1 - f));
  double r = value, g = t, b = p;
  switch(sector)
  {
    case 1: r = q; g = value; b = p; break;
    case 2: r = p; g = value; b = t; break;
    case 3: r = p; g = q; b = value; break;
    case 4: r = t; g = p; b = value; break;
    case 5: r = value; g = p; b = q; break;
    default: break;
  }
  return CGAL::IO::Color((unsigned char)(255 * r), (unsigned char)(255 * g), (unsigned char)(255 * b));
}

void write_ply(const std::string& path, const Mesh& mesh)
{
  std::ofstream os(path, std::ios::binary);
  CGAL::IO::set_binary_mode(os); // exact coordinates, compact
  if(!os || !CGAL::IO::write_PLY(os, mesh) || !os)
    throw Input_error("cannot write '" + path + "'");
}

void write_curvature_ply(const std::string& path, const Mesh& input, const Curvature_result& c)
{
  Mesh out = input;
  auto k_max = out.add_property_map<vertex_descriptor, float>("v:k_max").first;
  auto k_min = out.add_property_map<vertex_descriptor, float>("v:k_min").first;
  auto dx = out.add_property_map<vertex_descriptor, float>("v:dmin_x").first;
  auto dy = out.add_property_map<vertex_descriptor, float>("v:dmin_y").first;
  auto dz = out.add_property_map<vertex_descriptor, float>("v:dmin_z").first;
  for(vertex_descriptor v : out.vertices())
  {
    const Curvatures& k = c.vertex[v.idx()];
    k_max[v] = float(k.k_max); k_min[v] = float(k.k_min);
    dx[v] = float(k.d_min.x()); dy[v] = float(k.d_min.y()); dz[v] = float(k.d_min.z());
  }
  write_ply(path, out);
}

// The final mesh: the mesh of the pipeline cut along the layout (or, with --no-cut, the
// input with its faces labelled), with its per-face results.
struct Result_mesh
{
  Mesh mesh;
  std::size_t not_inserted = 0;
};

// The per-face results of `out` as the PLY's int properties, and a colour per cell type;
// `cell`, `type`, `region` and `file_face` give them for a face of `out`.
template <class Cell, class Type, class Region, class File_face>
void write_face_results(Mesh& out, const Cell& cell, const Type& type, const Region& region, const File_face& file_face)
{
  auto p_patch = out.add_property_map<face_descriptor, int>("f:patch").first;
  auto p_type = out.add_property_map<face_descriptor, int>("f:patch_type").first;
  auto p_region = out.add_property_map<face_descriptor, int>("f:region").first;
  auto p_source = out.add_property_map<face_descriptor, int>("f:source_face").first;
  auto color = out.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
  for(face_descriptor f : out.faces())
  {
    const std::size_t c = cell(f);
    const PL::Cell_type t = type(f);
    p_patch[f] = int(c);
    p_type[f] = int(t);
    p_source[f] = int(file_face(f));
    p_region[f] = int(region(f));
    // face patches light, one colour each; fillets blue, node patches red
    color[f] = t == PL::Cell_type::FACE_PATCH ? color_of(c, 0.25, 0.97)
             : (t == PL::Cell_type::FILLET ? CGAL::IO::Color(40, 90, 220) : CGAL::IO::Color(230, 60, 40));
  }
}

// The mesh of the pipeline (input.mesh or its refinement) cut, or input.mesh labelled: moved
// into the result. input.input_face: per face of `input.mesh`, the face of the file it
// comes from (see read_input.h).
Result_mesh make_result_mesh(tool::Input_mesh& input, Refinement& refinement, const Feature_graph_result& fg,
                             const Layout& layout, bool cut)
{
  Result_mesh r;
  auto file_face = [&](std::size_t f) { // of a face of `mesh`
    return input.input_face[refinement.refined ? refinement.input_of[f] : f];
  };
  if(cut || !refinement.refined)
  {
    r.mesh = std::move(refinement.refined ? refinement.mesh : input.mesh); // cut or labelled in place
    Mesh& out = r.mesh;
    auto patch = out.add_property_map<face_descriptor, std::size_t>("f:patch_id").first;
    auto type = out.add_property_map<face_descriptor, PL::Cell_type>("f:cell_type").first;
    auto source = out.add_property_map<face_descriptor, std::size_t>("f:source_id").first;
    if(cut) r.not_inserted = PL::split_along_patch_layout(out, fg.graph, layout, patch, type, source);
    else
    {
      PL::label_faces_with_patch_layout(out, fg.graph, layout, patch, type);
      for(face_descriptor f : out.faces()) source[f] = f.idx();
    }
    write_face_results(out, [&](face_descriptor f) { return patch[f]; }, [&](face_descriptor f) { return type[f]; },
                       [&](face_descriptor f) { return fg.region[source[f]]; },
                       [&](face_descriptor f) { return file_face(source[f]); });
    out.remove_property_map(patch);
    out.remove_property_map(type);
    out.remove_property_map(source);
    return r;
  }
  // the input labelled from its refinement: each face by the cell that covers the most of its area
  const Mesh& mesh = refinement.mesh;
  std::vector<std::size_t> patch(mesh.number_of_faces());
  std::vector<PL::Cell_type> type(mesh.number_of_faces());
  PL::label_faces_with_patch_layout(mesh, fg.graph, layout, boost::make_iterator_property_map(patch.begin(), get(boost::face_index, mesh)),
                                    boost::make_iterator_property_map(type.begin(), get(boost::face_index, mesh)));
  std::vector<std::map<std::size_t, std::pair<double, std::size_t>>> cover(input.mesh.number_of_faces()); // cell: area, a face
  for(face_descriptor f : mesh.faces())
  {
    auto& c = cover[refinement.input_of[f.idx()]][patch[f.idx()]];
    c.first += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, mesh));
    c.second = f.idx();
  }
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> by(input.mesh.number_of_faces(), none); // per input face: a refined face of its cell
  for(std::size_t f = 0; f < cover.size(); ++f)
  {
    double most = -1;
    for(const auto& c : cover[f]) if(c.second.first > most) { most = c.second.first; by[f] = c.second.second; }
  }
  // a sliver of the input under no refined face's centre takes the cell of a neighbour
  for(bool changed = true; changed;)
  {
    changed = false;
    for(face_descriptor f : input.mesh.faces())
    {
      if(by[f.idx()] != none) continue;
      for(auto h : CGAL::halfedges_around_face(input.mesh.halfedge(f), input.mesh))
      {
        const face_descriptor g = input.mesh.face(input.mesh.opposite(h));
        if(g != Mesh::null_face() && by[g.idx()] != none) { by[f.idx()] = by[g.idx()]; changed = true; break; }
      }
    }
  }
  for(std::size_t& b : by) if(b == none) b = 0; // a component of the input with no refined face: none is made
  r.mesh = std::move(input.mesh);
  write_face_results(r.mesh, [&](face_descriptor f) { return patch[by[f.idx()]]; }, [&](face_descriptor f) { return type[by[f.idx()]]; },
                     [&](face_descriptor f) { return fg.region[by[f.idx()]]; }, [&](face_descriptor f) { return input.input_face[f.idx()]; });
  return r;
}

// The points of every curve of the report and the curves file, taken on the mesh of the
// pipeline before it is cut: per feature-graph edge its mesh vertices and its smoothed
// curve, per layout curve its points; closed curves repeat their first point.
struct Curve_points
{
  std::vector<std::vector<K::Point_3>> edge, smoothed, layout;
};

Curve_points curve_points(const Mesh& mesh, const Feature_graph& g, const std::vector<Feature_curve>& curves, const Layout& layout)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Curve_points c;
  c.edge.resize(g.edges.size());
  c.smoothed.resize(g.edges.size());
  for(std::size_t e = 0; e < g.edges.size(); ++e)
  {
    for(vertex_descriptor v : g.edge_vertices(e, mesh)) c.edge[e].push_back(mesh.point(v));
    if(g.edges[e].is_border() || g.edges[e].crease) continue;
    for(const auto& l : curves[e].locations) c.smoothed[e].push_back(PMP::construct_point(l, mesh));
    if(curves[e].closed && !c.smoothed[e].empty()) c.smoothed[e].push_back(c.smoothed[e].front());
  }
  for(const Layout::Curve& curve : layout.curves)
  {
    std::vector<K::Point_3> points;
    for(const auto& l : curve.locations) points.push_back(PMP::construct_point(l, mesh));
    if(curve.closed && !points.empty()) points.push_back(points.front());
    c.layout.push_back(std::move(points));
  }
  return c;
}

void write_curves_txt(const std::string& path, const Curve_points& points)
{
  std::ofstream os(path);
  if(!os) throw Input_error("cannot write '" + path + "'");
  os.precision(17);
  for(const std::vector<K::Point_3>& curve : points.layout)
  {
    os << curve.size();
    for(const K::Point_3& p : curve) os << ' ' << p;
    os << '\n';
  }
  if(!os) throw Input_error("cannot write '" + path + "'");
}

void write_point(Json_writer& j, const K::Point_3& p)
{
  j.begin_array().value(p.x()).value(p.y()).value(p.z()).end_array();
}

void write_feature_graph(Json_writer& j, const Feature_graph& g)
{
  std::size_t border_edges = 0;
  for(const auto& e : g.edges) border_edges += e.is_border();
  j.key("feature_graph").begin_object();
  j.field("regions", (unsigned long)g.regions.size());
  j.field("edges", (unsigned long)g.number_of_feature_edges());
  j.field("nodes", (unsigned long)g.nodes.size());
  j.field("border_edges", (unsigned long)border_edges);
  j.field("creases", (unsigned long)g.number_of_creases());
  j.field("corners", (unsigned long)g.number_of_corners());
  j.field("curved_walls", (unsigned long)g.curved_walls);
  j.end_object();
}

// One curve of the graph: its type, edge, regions and points (closed curves repeat their first point).
void write_edge_curve(Json_writer& j, const Feature_graph& g, std::size_t e, const char* type,
                      const std::vector<K::Point_3>& points, const std::vector<double>* energy)
{
  const Feature_graph::Edge& edge = g.edges[e];
  j.begin_object();
  j.field("type", type);
  j.field("edge", (unsigned long)e);
  j.key("regions").begin_array().value((unsigned long)edge.left_region);
  if(!edge.is_border()) j.value((unsigned long)edge.right_region);
  j.end_array();
  j.field("closed", edge.is_closed());
  if(energy)
  {
    j.field("energy_edge_based", energy->front());
    j.field("energy", energy->back());
    j.field("smoothing_steps", (unsigned long)(energy->size() - 1));
  }
  j.key("points").begin_array();
  for(const K::Point_3& p : points) write_point(j, p);
  j.end_array();
  j.end_object();
}

void write_layout_curves(Json_writer& j, const Layout& layout, const Curve_points& points)
{
  for(std::size_t line = 0; line < layout.curves.size(); ++line)
  {
    const Layout::Curve& c = layout.curves[line];
    // reported with the feature graph
    if(c.type == PL::Layout_curve_type::BORDER || c.type == PL::Layout_curve_type::CREASE) continue;
    j.begin_object();
    if(c.type == PL::Layout_curve_type::OFFSET)
    {
      j.field("type", "offset");
      j.field("edge", (unsigned long)c.edge);
      j.field("side", (unsigned long)c.side);
      j.field("region", (unsigned long)c.region);
    }
    else
    {
      j.field("type", "node");
      j.field("node", (unsigned long)c.node);
      if(c.edge != Layout::none) j.field("edge", (unsigned long)c.edge);
      if(c.fillet != Layout::none) // a seam: the feature edges of the fillets on its left and right
      {
        j.field("seam", true);
        j.key("fillets").begin_array();
        j.value((unsigned long)c.edge);
        j.value((unsigned long)c.fillet);
        j.end_array();
      }
    }
    j.field("closed", c.closed);
    j.field("curves_file_line", (unsigned long)(line + 1));
    j.key("points").begin_array();
    for(const K::Point_3& p : points.layout[line]) write_point(j, p);
    j.end_array();
    j.end_object();
  }
}

void write_curves(Json_writer& j, const Feature_graph& g, const std::vector<Feature_curve>& curves, bool raw,
                  const Layout& layout, const Curve_points& points)
{
  j.key("curves").begin_array();
  for(std::size_t e = 0; e < g.edges.size(); ++e)
  {
    if(g.edges[e].is_border() || g.edges[e].crease)
    {
      write_edge_curve(j, g, e, g.edges[e].crease ? "crease" : "border", points.edge[e], nullptr);
      continue;
    }
    write_edge_curve(j, g, e, "feature", points.smoothed[e], &curves[e].energy);
    if(raw) write_edge_curve(j, g, e, "feature_raw", points.edge[e], nullptr);
  }
  write_layout_curves(j, layout, points);
  j.end_array();
}

// The number of threads the parallel stages may use (--threads, else every core; one
// without TBB).
std::size_t threads_in_use()
{
#ifdef CGAL_LINKED_WITH_TBB
  return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
#else
  return 1;
#endif
}

// Peak resident memory of the process so far, in MB (0 where unknown).
double peak_memory_mb()
{
#if defined(__unix__)
  rusage usage;
  if(getrusage(RUSAGE_SELF, &usage) == 0) return double(usage.ru_maxrss) / 1024.; // kB on Linux
#endif
  return 0;
}

struct Mesh_size
{
  std::size_t vertices = 0, faces = 0;
  explicit Mesh_size(const Mesh& m) : vertices(m.number_of_vertices()), faces(m.number_of_faces()) {}
};

typedef PL::Cell_geometry<K> Cell_geometry;

// The geometry of every cell of the result mesh (its int face properties "f:patch" and
// "f:patch_type" give each face's cell and type): the fitted surfaces, blend radii and
// neighbours (see fit_cell_geometry()).
std::vector<Cell_geometry> cell_geometry(const Mesh& result, const Layout& layout)
{
  const auto patch = tool::int_face_property(result, "f:patch");
  const auto type = tool::int_face_property(result, "f:patch_type");
  std::vector<std::size_t> cell(result.number_of_faces());
  std::vector<PL::Cell_type> cell_type(result.number_of_faces());
  for(face_descriptor f : result.faces())
  {
    cell[f.idx()] = std::size_t(patch[f]);
    cell_type[f.idx()] = PL::Cell_type(type[f]);
  }
  const auto fim = get(boost::face_index, result);
  return PL::fit_cell_geometry(result, boost::make_iterator_property_map(cell.begin(), fim),
                               boost::make_iterator_property_map(cell_type.begin(), fim), layout.cells.size(),
                               CGAL::parameters::concurrency_tag(CGAL::Parallel_if_available_tag()));
}

// The radius of every cell that has one, for the HTML report (NaN: none): of a fillet or
// node patch, its ball radius; of a cylinder, sphere or torus face patch, its radius.
std::vector<double> cell_radii(const std::vector<Cell_geometry>& cells, const Layout& layout)
{
  std::vector<double> radius(cells.size(), std::numeric_limits<double>::quiet_NaN());
  for(std::size_t c = 0; c < cells.size(); ++c)
  {
    const Cell_geometry& g = cells[c];
    if(layout.cells[c].type != PL::Cell_type::FACE_PATCH && g.blend_radius != 0) radius[c] = std::abs(g.blend_radius);
    else if(g.surface == PL::Surface_type::CYLINDER || g.surface == PL::Surface_type::SPHERE || g.surface == PL::Surface_type::TORUS)
      radius[c] = g.radius;
  }
  return radius;
}

// The distinct fillet radii: |blend_radius| of the fillets, sorted and grouped where each
// is within 3 % of the one before; per group its mean and its number of fillets.
std::vector<std::pair<double, std::size_t>> fillet_radius_clusters(const std::vector<Cell_geometry>& cells, const Layout& layout)
{
  std::vector<double> r;
  for(std::size_t c = 0; c < cells.size(); ++c)
    if(layout.cells[c].type == PL::Cell_type::FILLET && cells[c].blend_radius != 0) r.push_back(std::abs(cells[c].blend_radius));
  std::sort(r.begin(), r.end());
  std::vector<std::pair<double, std::size_t>> groups; // sum of the radii, then their mean; count
  for(std::size_t i = 0; i < r.size(); ++i)
  {
    if(i == 0 || r[i] > 1.03 * r[i - 1]) groups.emplace_back(0., 0);
    groups.back().first += r[i];
    ++groups.back().second;
  }
  for(auto& g : groups) g.first /= double(g.second);
  return groups;
}

// The tables of the HTML report: what the summary and the report's counts say.
std::vector<tool::Html_table> html_tables(const Tool_options& o, const tool::Repairs& r, const Mesh_size& input, bool refined,
                                          const Mesh_size& pipeline, double ball_radius, const Feature_graph& g,
                                          const Layout& layout, const Result_mesh& result,
                                          const std::vector<std::string>& warnings, const Stage_timer& timer)
{
  auto n = [](std::size_t x) { return std::to_string(x); };
  auto x = [](double v) { std::ostringstream s; s.precision(4); s << v; return s.str(); };
  std::vector<tool::Html_table> t;
  t.push_back({"Input", {{"file", o.input}, {"vertices", n(input.vertices)}, {"faces", n(input.faces)},
                         {"refined (a coarse tessellation)", refined ? "yes: " + n(pipeline.faces) + " faces" : "no"},
                         {"duplicate points merged", n(r.merged_duplicate_points)},
                         {"duplicate triangles merged", n(r.merged_duplicate_polygons)},
                         {"non-manifold edges split", n(r.split_non_manifold_edges)},
                         {"zero-area faces removed", n(r.removed_zero_area_faces)}}});
  t.push_back({"Feature graph", {{"regions", n(g.regions.size())}, {"edges", n(g.number_of_feature_edges())},
                                 {"creases", n(g.number_of_creases())}, {"nodes", n(g.nodes.size())},
                                 {"corners", n(g.number_of_corners())}}});
  t.push_back({"Patch layout", {{"face patches", n(layout.number_of_cells(PL::Cell_type::FACE_PATCH))},
                                {"fillets", n(layout.number_of_cells(PL::Cell_type::FILLET))},
                                {"node patches", n(layout.number_of_cells(PL::Cell_type::NODE_PATCH))},
                                {"curve pieces not inserted", n(result.not_inserted)},
                                {"output faces", n(result.mesh.number_of_faces())}}});
  std::vector<std::pair<std::string, std::string>> warned;
  for(const std::string& w : warnings) warned.push_back({"warning", w});
  if(!warned.empty()) t.push_back({"Warnings", warned});
  t.push_back({"Parameters", {{"curvature ball radius", x(ball_radius)}, {"flatness threshold (tau)", x(g.flatness_threshold)},
                              {"stability threshold (t)", x(g.stability_threshold)},
                              {"sharpness angle (degrees)", x(o.sharpness_angle)}}});
  tool::Html_table times{"Time (s)", {}};
  for(const auto& st : timer.stages()) times.rows.push_back({st.first, x(st.second)});
  times.rows.push_back({"total (before this page)", x(timer.total())});
  t.push_back(times);
  return t;
}

// What the user should look at before trusting the result: a layout of one region (no
// face was told apart from another: a flatness threshold above every curvature of the
// part, or a part without curvature or creases), curve pieces the cut could not insert
// (their cells there are not bounded by their curves).
std::vector<std::string> result_warnings(const Feature_graph& g, const Result_mesh& result)
{
  std::vector<std::string> w;
  if(g.regions.size() == 1)
    w.push_back("the layout has one region: no face of the mesh was told apart from another (flatness threshold " +
                std::to_string(g.flatness_threshold) + ")");
  if(result.not_inserted > 0)
    w.push_back(std::to_string(result.not_inserted) +
                " curve pieces could not be inserted into the mesh: the cells beside them are not bounded by their curves");
  return w;
}

const char* cell_type_name(PL::Cell_type t)
{
  return t == PL::Cell_type::FACE_PATCH ? "face_patch" : (t == PL::Cell_type::FILLET ? "fillet" : "node_patch");
}

// Every cell of the layout: what it stands for, its size, the surface fitted to it and,
// for fillets and node patches, the radius of the blend; its neighbours (see the README).
void write_cells(Json_writer& j, const Layout& layout, const std::vector<Cell_geometry>& cells)
{
  j.key("cells").begin_array();
  for(std::size_t c = 0; c < layout.cells.size(); ++c)
  {
    const auto& cell = layout.cells[c];
    const Cell_geometry& g = cells[c];
    j.begin_object();
    j.field("id", (unsigned long)c);
    j.field("type", cell_type_name(cell.type));
    j.field(cell.type == PL::Cell_type::FACE_PATCH ? "region" : (cell.type == PL::Cell_type::FILLET ? "edge" : "node"),
            (unsigned long)cell.source);
    j.field("faces", (unsigned long)g.number_of_faces);
    j.field("area", g.area);
    j.key("surface").begin_object();
    j.field("type", PL::surface_type_name(g.surface));
    j.key(g.surface == PL::Surface_type::CONE ? "apex" : (g.surface == PL::Surface_type::PLANE || g.surface == PL::Surface_type::FREE_FORM
                                                             ? "point" : "centre"));
    write_point(j, g.point);
    j.key(g.surface == PL::Surface_type::PLANE || g.surface == PL::Surface_type::FREE_FORM ? "normal" : "axis");
    j.begin_array().value(g.axis.x()).value(g.axis.y()).value(g.axis.z()).end_array();
    if(g.surface == PL::Surface_type::CYLINDER || g.surface == PL::Surface_type::SPHERE) j.field("radius", g.radius);
    if(g.surface == PL::Surface_type::TORUS) { j.field("major_radius", g.radius); j.field("minor_radius", g.minor_radius); }
    if(g.surface == PL::Surface_type::CONE) j.field("half_angle_deg", g.half_angle * 180 / CGAL_PI);
    j.field("rms_distance", g.rms_distance);
    j.field("max_distance", g.max_distance);
    j.end_object();
    if(cell.type == PL::Cell_type::FACE_PATCH)
    {
      j.field("outlier_share", g.outlier_share);
      j.field("inlier_rms_distance", g.inlier_rms_distance);
    }
    if(cell.type != PL::Cell_type::FACE_PATCH && g.blend_radius != 0)
    {
      j.field("radius", std::abs(g.blend_radius));
      j.field("convex", g.blend_radius > 0);
      j.field("radius_spread", g.blend_spread);
    }
    if(cell.type == PL::Cell_type::FILLET)
    {
      // the two face patches it joins (null: fewer than two), its spine and radius along it
      j.key("joins").begin_array();
      for(std::size_t f : g.joined_faces)
        if(f == Cell_geometry::no_cell) j.null_value(); else j.value((unsigned long)f);
      j.end_array();
      if(!g.spine.empty())
      {
        j.field("length", g.spine_length);
        j.key("end_radii").begin_array().value(std::abs(g.end_radii[0])).value(std::abs(g.end_radii[1])).end_array();
        j.key("radius_range").begin_array().value(std::abs(g.radius_range[0])).value(std::abs(g.radius_range[1])).end_array();
        j.key("spine").begin_array();
        for(const auto& p : g.spine) write_point(j, p);
        j.end_array();
      }
    }
    // the boundary loops, the neighbours in order around the cell (null: the mesh border)
    j.key("boundary").begin_array();
    for(const auto& loop : g.boundary)
    {
      j.begin_array();
      for(const auto& run : loop)
      {
        j.begin_object();
        j.key("cell");
        if(run.cell == Cell_geometry::no_cell) j.null_value(); else j.value((unsigned long)run.cell);
        j.field("length", run.length);
        j.end_object();
      }
      j.end_array();
    }
    j.end_array();
    j.key("neighbors").begin_array();
    for(const auto& n : g.neighbors)
    {
      j.begin_object();
      j.field("cell", (unsigned long)n.cell);
      j.field("shared_length", n.length);
      j.field("angle_deg", n.angle * 180 / CGAL_PI);
      j.end_object();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  // the creases: pairs of face patches that are neighbours
  j.key("creases").begin_array();
  for(std::size_t c = 0; c < cells.size(); ++c)
    for(const auto& n : cells[c].neighbors)
      if(c < n.cell && layout.cells[c].type == PL::Cell_type::FACE_PATCH && layout.cells[n.cell].type == PL::Cell_type::FACE_PATCH)
      {
        j.begin_object();
        j.key("faces").begin_array().value((unsigned long)c).value((unsigned long)n.cell).end_array();
        j.field("length", n.length);
        j.field("angle_deg", n.angle * 180 / CGAL_PI);
        j.end_object();
      }
  j.end_array();
}

// input: the mesh read (after its repairs); pipeline: the mesh the pipeline ran on (the
// input or its refinement), both before the cut
void write_report(const std::string& path, const Tool_options& o, const tool::Repairs& r, const Mesh_size& input,
                  bool refined, const Mesh_size& pipeline, double ball_radius, const Feature_graph_result& fg,
                  const std::vector<Feature_curve>& curves, const Layout& layout, const Curve_points& points,
                  const Result_mesh& result, const std::vector<Cell_geometry>& cells, const std::vector<std::string>& warnings,
                  const Stage_timer& timer)
{
  std::ofstream os(path);
  if(!os) throw Input_error("cannot write '" + path + "'");
  Json_writer j(os);
  j.begin_object();
  j.field("input", o.input);
  j.field("vertices", (unsigned long)input.vertices);
  j.field("faces", (unsigned long)input.faces);
  // what was done to the file's polygons to get that mesh
  j.key("repairs").begin_object();
  j.field("merged_duplicate_points", (unsigned long)r.merged_duplicate_points);
  j.field("removed_degenerate_polygons", (unsigned long)r.removed_degenerate_polygons);
  j.field("merged_duplicate_polygons", (unsigned long)r.merged_duplicate_polygons);
  j.field("split_non_manifold_edges", (unsigned long)r.split_non_manifold_edges);
  j.field("split_non_manifold_vertices", (unsigned long)r.split_non_manifold_vertices);
  j.field("triangulated_polygons", (unsigned long)r.triangulated_polygons);
  j.field("removed_zero_area_faces", (unsigned long)r.removed_zero_area_faces);
  j.field("removed_isolated_vertices", (unsigned long)r.removed_isolated_vertices);
  j.end_object();
  j.key("refinement").begin_object(); // of a coarse tessellation: the mesh the pipeline ran on
  j.field("refined", refined);
  j.field("vertices", (unsigned long)pipeline.vertices);
  j.field("faces", (unsigned long)pipeline.faces);
  j.end_object();
  j.key("parameters").begin_object();
  j.field("curvature_ball_radius", ball_radius);
  j.field("flatness_threshold", fg.graph.flatness_threshold);
  j.field("stability_threshold", fg.graph.stability_threshold);
  j.field("smoothing_steps", (unsigned long)(o.smoothing_steps ? *o.smoothing_steps : 200));
  j.field("convolution_support", 0.5);
  j.field("node_split_angle", 120.);
  j.field("sharpness_angle", o.sharpness_angle);
  j.field("threads", (unsigned long)threads_in_use());
  j.end_object();
  write_feature_graph(j, fg.graph);
  j.key("patch_layout").begin_object();
  j.field("face_patches", (unsigned long)layout.number_of_cells(PL::Cell_type::FACE_PATCH));
  j.field("fillets", (unsigned long)layout.number_of_cells(PL::Cell_type::FILLET));
  j.field("node_patches", (unsigned long)layout.number_of_cells(PL::Cell_type::NODE_PATCH));
  j.field("offset_nodes", (unsigned long)layout.offset_nodes.size());
  j.field("cut", !o.no_cut);
  j.field("output_faces", (unsigned long)result.mesh.number_of_faces());
  j.field("curve_pieces_not_inserted", (unsigned long)result.not_inserted);
  j.end_object();
  j.key("warnings").begin_array();
  for(const std::string& w : warnings) j.value(w);
  j.end_array();
  write_curves(j, fg.graph, curves, o.raw_feature_curves, layout, points);
  write_cells(j, layout, cells);
  j.key("timings_s").begin_object();
  for(const auto& st : timer.stages()) j.field(st.first, st.second);
  j.field("total", timer.total());
  j.end_object();
  j.field("peak_memory_mb", peak_memory_mb());
  j.end_object();
  os << '\n';
  if(!os) throw Input_error("cannot write '" + path + "'");
}

int run(const Tool_options& o)
{
  check_outputs(o);
  Stage_timer timer(!o.quiet);
  tool::Polygon_soup soup = timer.run("read", [&] { return tool::read_polygon_file(o.input); });
  tool::Input_mesh input = timer.run("repair", [&] { return tool::repair_polygon_soup_into_mesh(std::move(soup), o.input); });
  const Mesh_size input_size(input.mesh);
  Refinement refinement = timer.run("refinement", [&] { return refine_if_coarse(input.mesh, o); });
  const Mesh& mesh = refinement.refined ? refinement.mesh : input.mesh;
  const Mesh_size pipeline_size(mesh);
  Curvature_result curv = timer.run("curvatures", [&] { return compute_curvatures(mesh, o); });
  const Feature_graph_result fg = timer.run("feature_graph", [&] { return compute_regions(mesh, curv, o); });
  const std::vector<Feature_curve> curves = timer.run("smoothing", [&] { return smooth_curves(mesh, curv, fg, o); });
  const Layout layout = timer.run("patch_layout", [&] { return compute_layout(mesh, curv, fg, curves); });
  // what is needed of the uncut mesh, then its memory to the cut
  const Curve_points points = curve_points(mesh, fg.graph, curves, layout);
  if(!o.curvature_ply.empty()) timer.run("write", [&] { write_curvature_ply(o.curvature_ply, mesh, curv); });
  curv.release_arrays();
  const Result_mesh result = timer.run(o.no_cut ? "labelling" : "cutting", [&] { return make_result_mesh(input, refinement, fg, layout, !o.no_cut); });
  const std::vector<Cell_geometry> cells = timer.run("cell_geometry", [&] { return cell_geometry(result.mesh, layout); });

  timer.run("write", [&] {
    write_ply(o.output_ply, result.mesh);
    if(!o.curves_txt.empty()) write_curves_txt(o.curves_txt, points);
  });
  const std::vector<std::string> warnings = result_warnings(fg.graph, result);
  if(!o.html.empty())
    timer.run("write", [&] {
      tool::write_html_report(o.html, o.input, result.mesh, tool::summarize_cells(result.mesh, cell_radii(cells, layout)),
                              html_tables(o, input.repairs, input_size, refinement.refined, pipeline_size, curv.ball_radius,
                                          fg.graph, layout, result, warnings, timer));
    });
  // the report last, with the time of everything before it
  if(!o.report_json.empty())
    write_report(o.report_json, o, input.repairs, input_size, refinement.refined, pipeline_size, curv.ball_radius, fg, curves,
                 layout, points, result, cells, warnings, timer);
  if(o.quiet) return 0;

  for(const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  std::cout << o.input << ": " << input_size.vertices << " vertices, " << input_size.faces << " faces\n";
  if(input.repairs.any())
  {
    const tool::Repairs& r = input.repairs;
    std::cout << "input repaired: " << r.merged_duplicate_points << " duplicate points merged, "
              << r.removed_degenerate_polygons << " degenerate polygons removed, " << r.merged_duplicate_polygons
              << " duplicate triangles merged, " << r.split_non_manifold_edges << " non-manifold edges split, "
              << r.split_non_manifold_vertices << " points duplicated to split those and non-manifold vertices, "
              << r.triangulated_polygons << " polygons triangulated, "
              << r.removed_zero_area_faces << " zero-area faces removed, " << r.removed_isolated_vertices
              << " isolated vertices removed\n";
  }
  if(refinement.refined)
    std::cout << (o.refine ? "refined: " : "refined (a coarse tessellation): ") << pipeline_size.vertices << " vertices, "
              << pipeline_size.faces << " faces\n";
  std::cout << "feature graph: " << fg.graph.regions.size() << " regions, "
            << fg.graph.number_of_feature_edges() << " edges (" << fg.graph.number_of_creases() << " creases), "
            << fg.graph.nodes.size() << " nodes (" << fg.graph.number_of_corners() << " corners)"
            << "\npatch layout: " << layout.number_of_cells(PL::Cell_type::FACE_PATCH) << " face patches, "
            << layout.number_of_cells(PL::Cell_type::FILLET) << " fillets, "
            << layout.number_of_cells(PL::Cell_type::NODE_PATCH) << " node patches";
  std::map<std::string, std::size_t> surfaces;
  for(std::size_t c = 0; c < cells.size(); ++c)
    if(layout.cells[c].type == PL::Cell_type::FACE_PATCH && cells[c].number_of_faces > 0) ++surfaces[PL::surface_type_name(cells[c].surface)];
  std::cout << "\nface patches by surface:";
  for(const auto& s : surfaces) std::cout << " " << s.second << " " << s.first;
  std::cout << "\nfillet radii:";
  for(const auto& g : fillet_radius_clusters(cells, layout)) std::cout << " " << g.first << " (" << g.second << ")";
  std::cout
            << "\ntime: " << timer.total() << " s, peak memory " << std::lround(peak_memory_mb()) << " MB; wrote " << o.output_ply << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    const Tool_options o = parse_tool_options(argc, argv);
    if(o.help) { std::cout << usage_text(); return 0; }
#ifdef CGAL_LINKED_WITH_TBB
    // at most --threads threads for every parallel stage, for the whole run
    std::optional<tbb::global_control> limit;
    if(o.threads) limit.emplace(tbb::global_control::max_allowed_parallelism, *o.threads);
#else
    if(o.threads && *o.threads > 1 && !o.quiet)
      std::cerr << "warning: built without TBB: every stage runs on one thread\n";
#endif
    return run(o);
  }
  catch(const Usage_error& e)
  {
    std::cerr << "error: " << e.what() << " (see patch_layout --help)\n";
    return 2;
  }
  catch(const Input_error& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  catch(const PL::Invalid_input& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
