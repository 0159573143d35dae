// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Colours the tool's outputs for the manual: colorize kmax CURVATURE.ply OUT.ply (|k_max| per vertex,
// blue to red) or colorize region PATCHES.ply OUT.ply (one colour per region).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <fstream>
#include <cmath>
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;
CGAL::IO::Color hue(double t){ t = std::max(0., std::min(1., t)); double r = std::min(1., std::max(0., 1.5 - std::abs(4*t-3))), g = std::min(1., std::max(0., 1.5 - std::abs(4*t-2))), b = std::min(1., std::max(0., 1.5 - std::abs(4*t-1))); return CGAL::IO::Color((unsigned char)(255*r),(unsigned char)(255*g),(unsigned char)(255*b)); }
int main(int argc, char** argv){ std::string mode = argv[1]; Mesh m; std::ifstream is(argv[2], std::ios::binary); CGAL::IO::read_PLY(is, m);
  if(mode == "kmax") { auto k = m.add_property_map<Mesh::Vertex_index, float>("v:k_max").first; double mx = 0; for(auto v : m.vertices()) mx = std::max(mx, double(std::abs(k[v])));
    auto c = m.add_property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color").first; for(auto v : m.vertices()) c[v] = hue(std::abs(k[v]) / mx); }
  else { auto r = m.add_property_map<Mesh::Face_index, int>("f:region").first; auto c = m.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
    // golden-ratio hues: consecutive regions far apart on the colour wheel, none repeated
    for(auto f : m.faces()) { const double t = std::fmod(r[f] * 0.618033988749895, 1.0); const CGAL::IO::Color k = hue(t);
      c[f] = CGAL::IO::Color((unsigned char)(0.55 * k.red() + 0.45 * 235), (unsigned char)(0.55 * k.green() + 0.45 * 235), (unsigned char)(0.55 * k.blue() + 0.45 * 235)); } }
  std::ofstream os(argv[3], std::ios::binary); CGAL::IO::set_binary_mode(os); CGAL::IO::write_PLY(os, m); }
