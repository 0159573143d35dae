// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pipeline as the tests run it: the feature graph with the defaults (or the named
// parameters given), and the patch layout of that graph.

#ifndef SMPL_TEST_PIPELINE_RUN_H
#define SMPL_TEST_PIPELINE_RUN_H

#include "cad_parts.h"

#include <CGAL/Surface_mesh_patch_layout/compute_feature_graph.h>
#include <CGAL/Surface_mesh_patch_layout/compute_patch_layout.h>

#include <cstddef>
#include <vector>

namespace cad {

struct Pipeline_run
{
  CGAL::Surface_mesh_patch_layout::Feature_graph<Mesh> graph;
  std::vector<std::size_t> region; // by face index, as compute_feature_graph() fills it
  CGAL::Surface_mesh_patch_layout::Patch_layout<Mesh, K::FT> layout; // empty unless computed
  std::size_t cells(CGAL::Surface_mesh_patch_layout::Cell_type t) const { return layout.number_of_cells(t); }
};

// The feature graph of m (steps 1 to 4), with the region map filled by compute_feature_graph().
template <class NP = CGAL::parameters::Default_named_parameters>
Pipeline_run feature_graph_of(const Mesh& m, const NP& np = CGAL::parameters::default_values())
{
  Pipeline_run r;
  r.region.assign(m.number_of_faces(), CGAL::Surface_mesh_patch_layout::no_region);
  r.graph = CGAL::Surface_mesh_patch_layout::compute_feature_graph(
    m, boost::make_iterator_property_map(r.region.begin(), get(boost::face_index, m)), np);
  return r;
}

// The feature graph (with `np`) and the patch layout (with the defaults) of m.
template <class NP = CGAL::parameters::Default_named_parameters>
Pipeline_run layout_of(const Mesh& m, const NP& np = CGAL::parameters::default_values())
{
  Pipeline_run r = feature_graph_of(m, np);
  r.layout = CGAL::Surface_mesh_patch_layout::compute_patch_layout(m, r.graph);
  return r;
}

} // namespace cad

#endif
