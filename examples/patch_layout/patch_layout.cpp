// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// patch_layout: the command-line tool that runs the package's pipeline on a mesh file.
// Each stage is a function below; main() reads, runs the stages, writes the outputs.

#include "json_writer.h"
#include "tool_options.h"

#include <CGAL/Surface_mesh_patch_layout/principal_curvatures.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace PL = CGAL::Surface_mesh_patch_layout;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
typedef PL::Principal_curvatures<K> Curvatures;

namespace {

// Thrown for input the tool cannot process: it exits with code 1.
struct Input_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// Wall-clock seconds per stage, in the order they ran.
struct Stage_timer
{
  std::vector<std::pair<std::string, double>> stages;
  template <class F> auto run(const std::string& name, F&& f)
  {
    const auto start = std::chrono::steady_clock::now();
    struct Record
    {
      Stage_timer* t; std::string n; std::chrono::steady_clock::time_point s;
      ~Record() { t->stages.emplace_back(n, std::chrono::duration<double>(std::chrono::steady_clock::now() - s).count()); }
    } record{this, name, start};
    return f();
  }
  double total() const { double s = 0; for(const auto& st : stages) s += st.second; return s; }
};

bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(std::filesystem::equivalent(a, b, ec)) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

// Refuses an output path that would overwrite the input.
void check_outputs(const Tool_options& o)
{
  for(const std::string* out : {&o.output_ply, &o.report_json, &o.curvature_ply})
    if(!out->empty() && same_file(*out, o.input))
      throw Usage_error("output '" + *out + "' would overwrite the input");
}

Mesh read_input(const std::string& path)
{
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec))
    throw Input_error("cannot read '" + path + "': no such file");
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) )
    throw Input_error("cannot read '" + path + "' as a polygon mesh (OFF, OBJ, PLY or STL)");
  if(mesh.number_of_faces() == 0)
    throw Input_error("'" + path + "' has no faces");
  if(!CGAL::is_triangle_mesh(mesh))
    throw Input_error("'" + path + "' is not a triangle mesh");
  return mesh;
}

struct Curvature_result
{
  double ball_radius = 0;
  std::vector<Curvatures> vertex, face; // indexed by vertex / face index
};

Curvature_result compute_curvatures(const Mesh& mesh, const Tool_options& o)
{
  Curvature_result r;
  r.ball_radius = o.ball_radius ? *o.ball_radius : PL::default_curvature_ball_radius(mesh);
  r.vertex.resize(mesh.number_of_vertices());
  r.face.resize(mesh.number_of_faces());
  auto vcm = boost::make_iterator_property_map(r.vertex.begin(), get(boost::vertex_index, mesh));
  auto fcm = boost::make_iterator_property_map(r.face.begin(), get(boost::face_index, mesh));
  PL::estimate_vertex_principal_curvatures(mesh, vcm,
    CGAL::parameters::ball_radius(r.ball_radius).concurrency_tag(CGAL::Parallel_if_available_tag()));
  PL::average_principal_curvatures_per_face(mesh, vcm, fcm);
  return r;
}

void write_ply(const std::string& path, const Mesh& mesh)
{
  std::ofstream os(path, std::ios::binary);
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

void write_result_ply(const std::string& path, const Mesh& input, const Curvature_result& c)
{
  Mesh out = input;
  auto k_max = out.add_property_map<face_descriptor, float>("f:k_max").first;
  auto k_min = out.add_property_map<face_descriptor, float>("f:k_min").first;
  for(face_descriptor f : out.faces())
  {
    k_max[f] = float(c.face[f.idx()].k_max);
    k_min[f] = float(c.face[f.idx()].k_min);
  }
  write_ply(path, out);
}

void write_report(const std::string& path, const Tool_options& o, const Mesh& mesh,
                  const Curvature_result& c, const Stage_timer& timer)
{
  std::ofstream os(path);
  if(!os) throw Input_error("cannot write '" + path + "'");
  Json_writer j(os);
  j.begin_object();
  j.field("input", o.input);
  j.field("vertices", (unsigned long)mesh.number_of_vertices());
  j.field("faces", (unsigned long)mesh.number_of_faces());
  j.key("parameters").begin_object();
  j.field("curvature_ball_radius", c.ball_radius);
  j.end_object();
  j.key("timings_s").begin_object();
  for(const auto& st : timer.stages) j.field(st.first, st.second);
  j.field("total", timer.total());
  j.end_object();
  j.end_object();
  os << '\n';
  if(!os) throw Input_error("cannot write '" + path + "'");
}

int run(const Tool_options& o)
{
  check_outputs(o);
  Stage_timer io_timer, timer;
  const Mesh mesh = io_timer.run("read", [&] { return read_input(o.input); });
  const Curvature_result curv = timer.run("curvatures", [&] { return compute_curvatures(mesh, o); });

  if(!o.curvature_ply.empty()) write_curvature_ply(o.curvature_ply, mesh, curv);
  if(!o.output_ply.empty()) write_result_ply(o.output_ply, mesh, curv);
  if(!o.report_json.empty()) write_report(o.report_json, o, mesh, curv, timer);

  std::cout << o.input << ": " << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces()
            << " faces; curvatures in " << timer.total() << " s\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try
  {
    const Tool_options o = parse_tool_options(argc, argv);
    if(o.help) { std::cout << usage_text(); return 0; }
    return run(o);
  }
  catch(const Usage_error& e)
  {
    std::cerr << "error: " << e.what() << "\n" << usage_text();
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
