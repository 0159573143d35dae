// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What fit_cell_geometry() tells of each cell: the surface fitted to it, the radius of a
// blend, its area, and the cells beside it along its boundary.

#ifndef CGAL_SURFACE_MESH_PATCH_LAYOUT_CELL_GEOMETRY_H
#define CGAL_SURFACE_MESH_PATCH_LAYOUT_CELL_GEOMETRY_H

#include <CGAL/Surface_mesh_patch_layout/Patch_layout.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Surface_mesh_patch_layout {

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The kind of surface fitted to a cell (see `fit_cell_geometry()`).
enum class Surface_type : unsigned char
{
  PLANE = 0,    ///< `point` on it, `axis` its unit normal (oriented as the faces)
  CYLINDER = 1, ///< `point` on its axis, `axis` the unit axis, `radius`
  CONE = 2,     ///< `point` its apex, `axis` the unit axis pointing into the cone, `half_angle`
  SPHERE = 3,   ///< `point` its centre, `radius`
  TORUS = 4,    ///< `point` its centre, `axis` the unit axis, `radius` the major radius, `minor_radius`
  FREE_FORM = 5 ///< none of the above within the fitting tolerance
};

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// The name of a surface type: "plane", "cylinder", "cone", "sphere", "torus" or "free-form".
inline const char* surface_type_name(Surface_type t)
{
  switch(t)
  {
    case Surface_type::PLANE: return "plane";
    case Surface_type::CYLINDER: return "cylinder";
    case Surface_type::CONE: return "cone";
    case Surface_type::SPHERE: return "sphere";
    case Surface_type::TORUS: return "torus";
    default: return "free-form";
  }
}

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// A cell beside another one (see `Cell_geometry::neighbors`).
template <class FT>
struct Cell_neighbor
{
  std::size_t cell = std::size_t(-1); ///< its index
  FT length = 0; ///< the length of the boundary the two share
  /// The mean dihedral angle across that boundary (weighted by edge length), in radians:
  /// the angle between the normals of the faces on its two sides, positive where the
  /// surface is convex there (the normals turn away from each other), negative where it is
  /// concave. About 0 where a fillet meets the faces it is tangent to; between two face
  /// patches, the angle of the crease they meet at.
  FT angle = 0;
};

/// \ingroup PkgSurfaceMeshPatchLayoutRef
/// A stretch of a cell's boundary along which it has one neighbour (see `Cell_geometry::boundary`).
template <class FT>
struct Cell_boundary_run
{
  /// the neighbour along it, or `Cell_geometry::no_cell` along the border of the mesh
  std::size_t cell = std::size_t(-1);
  FT length = 0; ///< its length
};

/*!
\ingroup PkgSurfaceMeshPatchLayoutRef

The geometry of one cell of a labelled mesh and its place among the other cells, as
`fit_cell_geometry()` finds it: with the cells' boundaries, a user walks the layout as a
B-rep, from a face patch along its boundary to its fillets, across a fillet to the face
patch on its other side, around a node patch through the fillets and faces that meet
there. A crease is a pair of face patches that are neighbours: its length and angle are
those of their `Cell_neighbor`.

\tparam GeomTraits a model of `Kernel`
*/
template <class GeomTraits>
struct Cell_geometry
{
  typedef typename GeomTraits::FT FT;             ///< number type
  typedef typename GeomTraits::Point_3 Point_3;   ///< point type
  typedef typename GeomTraits::Vector_3 Vector_3; ///< vector type

  std::size_t number_of_faces = 0; ///< its faces
  FT area = 0;                     ///< the sum of their areas
  /// The surface of fewest parameters that fits its vertices about as well as any of
  /// plane, sphere, cylinder, cone and torus; FREE_FORM when none fits within the tolerance.
  Surface_type surface = Surface_type::FREE_FORM;
  Point_3 point;   ///< see `Surface_type`; for FREE_FORM, the area-weighted centroid
  Vector_3 axis;   ///< see `Surface_type`; for FREE_FORM, the normal of the least-squares plane
  FT radius = 0;     ///< CYLINDER and SPHERE: the radius; TORUS: the major radius
  FT minor_radius = 0; ///< TORUS: the minor radius
  FT half_angle = 0; ///< CONE: the angle between its axis and its surface lines, in radians
  FT rms_distance = 0; ///< the root mean square distance of its vertices to the surface (area-weighted; to the least-squares plane for FREE_FORM)
  FT max_distance = 0; ///< the largest distance of a vertex to the surface
  /// FACE_PATCH cells: the share of the cell (by the area its vertices stand for) farther
  /// from the surface than two robust standard deviations of the distances (at least half
  /// the fitting tolerance): a part of a blend the face patch reached into, which the fit
  /// leaves out; 0 for other cells.
  FT outlier_share = 0;
  /// FACE_PATCH cells: the RMS distance of the other vertices (`rms_distance` of all of
  /// them); the surface is chosen by this one where the outliers are at most half of it.
  FT inlier_rms_distance = 0;
  /// FILLET and NODE_PATCH cells: the radius of the balls whose envelope it is (a
  /// constant-radius blend along a straight or circular edge), positive where the cell is
  /// convex (its normals point away from the centres of the balls), negative where it is
  /// concave; 0 for other cells. Where `surface` is a cylinder or a sphere, it is its
  /// radius; a torus, its minor radius. A FILLET whose `joined_faces` are two planes, or
  /// faces of revolution about one axis (a plane across it, cylinders, cones), has the
  /// cylinder or torus tangent to both of them as fitted, of the radius that fits its
  /// vertices between the two tangency lines best, where that follows them at most twice as
  /// far as the free fit does and its radius is within 15 % of the free fit's (else the
  /// fillet is not tangent to the faces as fitted, and the free fit stays).
  FT blend_radius = 0;
  /// With `blend_radius`: the root mean square distance of the balls' centres (each vertex
  /// moved by the radius against its normal) to the line or circle they run along; small
  /// against the radius for a constant-radius blend, large for a variable one.
  FT blend_spread = 0;
  /// The cells that share an edge with it, by increasing index, with the length of the
  /// boundary shared with each and the angle across it.
  std::vector<Cell_neighbor<FT>> neighbors;

  /// The index of no cell: the neighbour along the border of an open mesh, a missing face
  /// patch of `joined_faces`.
  static constexpr std::size_t no_cell = std::size_t(-1);
  /// The type of its faces (the face type of its first face).
  Cell_type type = Cell_type::FACE_PATCH;
  /// Its boundary: one closed loop per boundary component, longest first (a disc has one, a
  /// ring around a hole two), each the runs of its neighbours in the order met walking
  /// the boundary with the cell on the left (counterclockwise seen from the side the face
  /// normals point to); consecutive edges beside the same neighbour are one run, and a
  /// loop starts where its neighbour changes. A fillet's outer loop reads: face patch,
  /// node patch (or whatever ends it), the other face patch, the other end; a node patch's
  /// loop alternates fillets and the face patches between them.
  std::vector<std::vector<Cell_boundary_run<FT>>> boundary;

  /// FILLET cells: the two face patches it joins, its face-patch neighbours of the longest
  /// shared boundary (`no_cell` where it has fewer than two); else both `no_cell`.
  std::array<std::size_t, 2> joined_faces = {{std::size_t(-1), std::size_t(-1)}};
  /// FILLET cells with a `blend_radius`: the path of the centres of the balls whose
  /// envelope it is, a polyline from the end next to its first end run to the other (the
  /// centres of the balls at its end vertices, and between them one point per station
  /// about a radius apart, at least three edge lengths); a fillet that closes on itself (a
  /// ring around a hole or a boss) repeats its first point last. Empty for other cells.
  std::vector<Point_3> spine;
  FT spine_length = 0; ///< the length of `spine`: the length of the fillet along its edge
  /// FILLET cells with a `blend_radius`: the ball radius at the first and the last point
  /// of the spine (signed as `blend_radius`). The local radius of each station is that of
  /// the circle fitted to its vertices in the plane across the direction in which the
  /// station's normals do not turn (its centre and radius may vary linearly along the
  /// station), where it is within 15 % of the radius whose ball centres gather closest
  /// across the fillet, else the latter; where a line through these
  /// radii (robust to outliers: stations that reach into a corner) changes along the spine
  /// by more than 5 % of the radius, three times the stations' scatter about it and three
  /// standard errors, the fillet is of variable radius and each end radius is a robust
  /// parabola through the stations of the quarter of the spine next to it (at least six),
  /// weighted down with their distance from the end, taken at the end (a robust line where
  /// the parabola's bend is within three standard errors of none). Else (and for a ring)
  /// both are `blend_radius`.
  std::array<FT, 2> end_radii = {{0, 0}};
  /// The smallest and the largest magnitude of the radii along the spine of a
  /// variable-radius fillet (its end radii and the local radii, each the median of three
  /// consecutive stations), signed as `blend_radius`; both `blend_radius` for a constant one.
  std::array<FT, 2> radius_range = {{0, 0}};
};

} // namespace Surface_mesh_patch_layout
} // namespace CGAL

#endif
