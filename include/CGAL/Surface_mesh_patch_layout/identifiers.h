// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The identifiers shared by the package's data types and algorithms.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_IDENTIFIERS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_IDENTIFIERS_H

#include <cstddef>
#include <limits>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The region id of a face that belongs to no region; in the feature graph and the patch
/// layout, the index of no element.
constexpr std::size_t no_region = (std::numeric_limits<std::size_t>::max)();

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
