// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: arbitrary bytes read as an OFF file the way the tool reads its input
// (examples/patch_layout/read_input.h), then the whole pipeline. Errors the tool reports
// (tool::Input_error, Invalid_input) are fine; a crash, a sanitizer report or a hang is
// not. Build with clang: cmake -DSMPL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; run
//   build/fuzz/fuzz_pipeline fuzz/corpus -max_total_time=300 -max_len=4096

#include "read_input.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/exceptions.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>
#include <CGAL/Surface_mesh_patch_layout/split_along_patch_layout.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

namespace PL = CGAL::Surface_mesh_patch_layout;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  // read_input reads files (by extension): one per process
  static const std::string path = "/tmp/smpl_fuzz_" + std::to_string(getpid()) + ".off";
  {
    std::ofstream os(path, std::ios::binary);
    os.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try
  {
    tool::Input_mesh in = tool::read_input(path);
    if(in.mesh.number_of_faces() > 20000) return 0; // keep each run short
    std::vector<std::size_t> region(in.mesh.number_of_faces());
    const auto graph = PL::compute_feature_graph(in.mesh, boost::make_iterator_property_map(region.begin(), get(boost::face_index, in.mesh)));
    const auto layout = PL::compute_patch_layout(in.mesh, graph);
    auto patch = in.mesh.add_property_map<tool::Mesh::Face_index, std::size_t>("f:patch").first;
    auto type = in.mesh.add_property_map<tool::Mesh::Face_index, PL::Cell_type>("f:type").first;
    auto source = in.mesh.add_property_map<tool::Mesh::Face_index, std::size_t>("f:source").first;
    PL::split_along_patch_layout(in.mesh, graph, layout, patch, type, source);
  }
  catch(const tool::Input_error&) {}
  catch(const PL::Invalid_input&) {}
  return 0;
}
