// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CAD parts shipped in data/ (made by scripts/make_parts.py) with their B-rep
// ground truth: per face, the B-rep surface and its class.

#ifndef SMPL_TEST_CAD_PARTS_H
#define SMPL_TEST_CAD_PARTS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef SMPL_TEST_DATA_DIR
#error "SMPL_TEST_DATA_DIR must name the data/ folder"
#endif

namespace cad {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

enum Brep_class { PLANE = 0, FILLET = 1, NODE_BLEND = 2, CUT_OPEN = 4 };

struct Part
{
  std::string name;
  Mesh mesh;
  std::vector<int> surface;    // per face (by index): B-rep surface id
  std::vector<int> brep_class; // per face: Brep_class of its surface

  std::size_t count(Brep_class c) const
  {
    std::set<int> s;
    for(std::size_t i = 0; i < surface.size(); ++i)
      if(brep_class[i] == c) s.insert(surface[i]);
    return s.size();
  }
  std::map<int, int> class_of_surface() const
  {
    std::map<int, int> m;
    for(std::size_t i = 0; i < surface.size(); ++i) m[surface[i]] = brep_class[i];
    return m;
  }
};

inline Part load(const std::string& name)
{
  Part p;
  p.name = name;
  const std::string base = std::string(SMPL_TEST_DATA_DIR) + "/" + name;
  if(!CGAL::IO::read_polygon_mesh(base + ".off", p.mesh) || p.mesh.is_empty())
    throw std::runtime_error("cannot read " + base + ".off");
  std::ifstream gt(base + ".gt");
  int s, c;
  while(gt >> s >> c) { p.surface.push_back(s); p.brep_class.push_back(c); }
  if(p.surface.size() != p.mesh.number_of_faces())
    throw std::runtime_error(base + ".gt does not have one line per face");
  return p;
}

} // namespace cad

#endif
