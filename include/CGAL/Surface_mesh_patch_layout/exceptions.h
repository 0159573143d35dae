// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_EXCEPTIONS_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

Thrown by the functions of this package when the data handed in cannot be processed:
a mesh that is not a triangle mesh, that is empty, that has non-finite coordinates, or
parameters outside their valid range. `what()` says what is wrong, in one line.
Programming errors (violated preconditions) are reported by `CGAL_precondition` instead.
*/
class Invalid_input : public std::invalid_argument
{
public:
  /// An exception with the message `what`.
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
