// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command line of the patch_layout tool.

#ifndef PATCH_LAYOUT_TOOL_OPTIONS_H
#define PATCH_LAYOUT_TOOL_OPTIONS_H

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

// Thrown for a command line the tool cannot take: it exits with code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Tool_options
{
  std::string input;
  std::string output_ply;     // -o
  std::string report_json;    // --report
  std::string curvature_ply;  // --curvature
  std::optional<double> ball_radius; // --curvature-radius
  std::optional<double> tau;         // --tau
  std::optional<double> t;           // --t
  double sharpness_angle = 20;       // --sharpness-angle
  std::optional<std::size_t> smoothing_steps; // --smoothing-steps
  bool raw_feature_curves = false;   // --raw-feature-curves
  std::string curves_txt;            // --curves
  std::string html;                  // --html
  bool no_cut = false;               // --no-cut
  bool no_refine = false;            // --no-refine
  bool refine = false;               // --refine
  bool quiet = false;                // --quiet
  std::optional<std::size_t> threads; // --threads (default: every core)
  bool help = false;
};

inline const char* usage_text()
{
  return
    "usage: patch_layout INPUT [-o OUTPUT.ply] [--report REPORT.json] [--curves CURVES.polylines.txt]\n"
    "                    [--html REPORT.html] [--tau X] [--t X] [--sharpness-angle DEG] [--smoothing-steps N] [--no-cut] [--[no-]refine]\n"
    "                    [--quiet] [--threads N] [--help] [--curvature CURV.ply] [--raw-feature-curves] [--curvature-radius R]\n"
    "\n"
    "Computes the patch layout of the triangle mesh INPUT (OFF, OBJ, PLY or STL).\n"
    "\n"
    "  -o OUTPUT.ply           the mesh cut along the layout, with int face properties patch,\n"
    "                          patch_type (0 face patch, 1 fillet, 2 node patch), region and\n"
    "                          source_face, and a colour per type (default: INPUT.patches.ply)\n"
    "  --curves FILE           every layout curve, one polyline a line: n x1 y1 z1 ... xn yn zn\n"
    "  --no-cut                label the input faces instead of cutting the mesh\n"
    "  --no-refine             run on INPUT as it is: a coarse tessellation (a CAD system's STL\n"
    "                          export: long thin triangles, curved faces as facets) is otherwise\n"
    "                          refined first, and -o writes the refined mesh cut (with --no-cut:\n"
    "                          the input, each face labelled by the cell that covers most of it)\n"
    "  --refine                refine INPUT first in any case (a mesh with two or three triangles\n"
    "                          across its fillets)\n"
    "  --quiet                 print nothing but errors (no progress, warnings or summary)\n"
    "  --threads N             run the parallel stages on at most N threads (default: every core;\n"
    "                          the layout is the same for any N)\n"
    "  --report REPORT.json    counts, parameters and timings as JSON\n"
    "  --html REPORT.html      one self-contained page (no network): the cut mesh in a 3-D view\n"
    "                          (rotate, zoom, click a cell: its type, area, radius, neighbours)\n"
    "                          and the report's tables\n"
    "  --curvature CURV.ply    the mesh with per-vertex k_max, k_min, dmin_x, dmin_y, dmin_z\n"
    "  --tau X                 flatness threshold: faces with |k_max| < X are flat\n"
    "                          (default: derived from the curvature distribution)\n"
    "  --t X                   stability threshold: free faces with |k_max - k_min| < X are\n"
    "                          unstable (default: half the typical blend curvature)\n"
    "  --sharpness-angle DEG   creases: edges whose faces turn by at least DEG degrees and the\n"
    "                          surface beside them as much (default 20; 180: no creases)\n"
    "  --smoothing-steps N     largest number of smoothing steps per feature curve (default 200)\n"
    "  --raw-feature-curves    also report the edge-based feature curves, as type feature_raw\n"
    "  --curvature-radius R    radius of the curvature neighbourhood (default: the mean edge length\n"
    "                          on a clean mesh; on a noisy one 2 x that, enlarged up to 4 x)\n"
    "  --help                  this text\n"
    "\n"
    "Exit status: 0 on success, 1 for input that cannot be processed, 2 for bad arguments.\n";
}

inline double parse_positive_number(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(x) || !(x > 0))
    throw Usage_error(flag + " expects a positive number, got '" + text + "'");
  return x;
}

inline std::size_t parse_count(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const long long x = std::strtoll(text.c_str(), &end, 10);
  if(text.empty() || *end != '\0' || x < 0 || x > 1000000)
    throw Usage_error(flag + " expects a whole number from 0 to 1000000, got '" + text + "'");
  return std::size_t(x);
}

inline Tool_options parse_tool_options(int argc, char** argv)
{
  Tool_options o;
  auto need_value = [&](int& i) -> std::string
  {
    if(i + 1 >= argc) throw Usage_error(std::string(argv[i]) + " expects a value");
    return argv[++i];
  };
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--help" || a == "-h") o.help = true;
    else if(a == "-o" || a == "--output") o.output_ply = need_value(i);
    else if(a == "--report") o.report_json = need_value(i);
    else if(a == "--curvature") o.curvature_ply = need_value(i);
    else if(a == "--curvature-radius") o.ball_radius = parse_positive_number(a, need_value(i));
    else if(a == "--tau") o.tau = parse_positive_number(a, need_value(i));
    else if(a == "--t") o.t = parse_positive_number(a, need_value(i));
    else if(a == "--sharpness-angle")
    {
      o.sharpness_angle = parse_positive_number(a, need_value(i));
      if(o.sharpness_angle > 180) throw Usage_error("--sharpness-angle expects degrees in (0, 180]");
    }
    else if(a == "--smoothing-steps") o.smoothing_steps = parse_count(a, need_value(i));
    else if(a == "--raw-feature-curves") o.raw_feature_curves = true;
    else if(a == "--curves") o.curves_txt = need_value(i);
    else if(a == "--html") o.html = need_value(i);
    else if(a == "--no-cut") o.no_cut = true;
    else if(a == "--no-refine") o.no_refine = true;
    else if(a == "--refine") o.refine = true;
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--threads")
    {
      o.threads = parse_count(a, need_value(i));
      if(*o.threads == 0) throw Usage_error("--threads expects at least 1 thread");
    }
    else if(!a.empty() && a[0] == '-') throw Usage_error("unknown option " + a);
    else if(o.input.empty()) o.input = a;
    else throw Usage_error("more than one input file: '" + o.input + "' and '" + a + "'");
  }
  if(!o.help && o.input.empty()) throw Usage_error("no input file");
  if(o.refine && o.no_refine) throw Usage_error("--refine and --no-refine exclude each other");
  if(!o.help && o.output_ply.empty())
  {
    const std::size_t dot = o.input.find_last_of('.');
    const std::size_t slash = o.input.find_last_of('/');
    const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    o.output_ply = (has_ext ? o.input.substr(0, dot) : o.input) + ".patches.ply";
  }
  return o;
}

#endif
