// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's file reading: a polygon file into a polygon soup held in flat arrays.
// ASCII OFF and STL (ASCII and binary) are parsed here in one pass over the file, without
// an allocation per polygon or a tree of points; CGAL's readers (CGAL::IO::read_polygon_soup)
// take the other formats. Kept for speed: on a 2M-triangle file CGAL's readers and their
// std::map of points take several times as long as the pipeline (pipeline_benchmark,
// read_* rows).

#ifndef SMPL_TOOL_READ_POLYGON_FILE_H
#define SMPL_TOOL_READ_POLYGON_FILE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "triangle_soup.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

// Input the tool cannot process: reported as one "error: ..." line, exit code 1.
struct Input_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// Polygons as one array of corners: polygon i has the corners
// corners[first[i]] .. corners[first[i + 1] - 1], indices into points.
struct Polygon_soup
{
  std::vector<K::Point_3> points;
  std::vector<std::size_t> corners;
  std::vector<std::size_t> first{0};
  std::size_t number_of_polygons() const { return first.size() - 1; }
  void add_polygon_end() { first.push_back(corners.size()); }
};

namespace internal {

// white space, and NUL, which C-string parsers take for the end of a token
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f' || c == '\0'; }

// The lines of a text without their comments ('#' to the end of the line), and the
// white-space separated tokens of the current line; nothing is copied.
class Line_reader
{
public:
  explicit Line_reader(const std::string& text) : m_pos(text.data()), m_end(text.data() + text.size()) {}
  // moves to the next line with a token; false at the end of the text
  bool next_line()
  {
    while(m_pos < m_end)
    {
      const char* eol = static_cast<const char*>(std::memchr(m_pos, '\n', std::size_t(m_end - m_pos)));
      if(eol == nullptr) eol = m_end;
      const char* hash = static_cast<const char*>(std::memchr(m_pos, '#', std::size_t(eol - m_pos)));
      m_token = m_pos;
      m_line_end = hash != nullptr ? hash : eol;
      m_pos = eol + (eol < m_end ? 1 : 0);
      skip_blanks();
      if(m_token < m_line_end) return true;
    }
    return false;
  }
  // the next token of the line as [begin, end); false if the line has no more
  bool next_token(const char*& begin, const char*& end)
  {
    skip_blanks();
    if(m_token >= m_line_end) return false;
    begin = m_token;
    while(m_token < m_line_end && !is_blank(*m_token)) ++m_token;
    end = m_token;
    return true;
  }
  bool line_has_more() { skip_blanks(); return m_token < m_line_end; }

private:
  void skip_blanks() { while(m_token < m_line_end && is_blank(*m_token)) ++m_token; }
  const char* m_pos;
  const char* m_end;
  const char* m_token = nullptr;
  const char* m_line_end = nullptr;
};

inline bool parse_number(const char* begin, const char* end, double& value)
{
  if(begin < end && *begin == '+') ++begin; // from_chars takes no leading '+'
  const auto r = std::from_chars(begin, end, value);
  return r.ec == std::errc() && r.ptr == end;
}

inline bool parse_count(const char* begin, const char* end, std::size_t limit, std::size_t& value)
{
  unsigned long long v = 0;
  const auto r = std::from_chars(begin, end, v);
  if(r.ec != std::errc() || r.ptr != end || v > limit) return false;
  value = std::size_t(v);
  return true;
}

inline bool ends_with(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

inline std::string lower_extension(const std::string& path)
{
  std::string e = std::filesystem::path(path).extension().string();
  for(char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

} // namespace internal

// Reads an ASCII OFF file ("OFF" header, or a variant with colours, normals or texture
// coordinates after each vertex: only the coordinates are read), checking every count and
// index against what the file holds, so that a corrupt header cannot make it allocate or
// loop beyond the file's size. Returns false if `text` does not start with an OFF header;
// throws Input_error if it does but the rest is malformed.
inline bool read_plain_off(const std::string& text, const std::string& path, Polygon_soup& soup)
{
  auto bad = [&](const std::string& what) { return Input_error("'" + path + "' is not a valid OFF file: " + what); };
  internal::Line_reader lines(text);
  const char *b = nullptr, *e = nullptr;
  if(!lines.next_line() || !lines.next_token(b, e)) return false;
  const std::string header(b, e);
  const bool off = internal::ends_with(header, "OFF") && header.find_first_of("4n") == std::string::npos;
  if(!off) return false;
  std::vector<std::string> rest;
  while(lines.next_token(b, e)) rest.emplace_back(b, e);
  for(const std::string& t : rest)
    if(t == "BINARY") throw bad("binary OFF is not read, convert it to ASCII");
  // the counts may follow on the header line or on the next one
  if(rest.empty())
  {
    if(!lines.next_line()) throw bad("no vertex and face counts");
    while(lines.next_token(b, e)) rest.emplace_back(b, e);
  }
  if(rest.size() < 2) throw bad("no vertex and face counts");
  const std::size_t limit = text.size() / 2 + 1; // a vertex or a face takes at least two bytes
  std::size_t nv = 0, nf = 0;
  const std::string& v_count = rest[0];
  const std::string& f_count = rest[1];
  if(!internal::parse_count(v_count.data(), v_count.data() + v_count.size(), limit, nv)) throw bad("bad vertex count '" + v_count + "'");
  if(!internal::parse_count(f_count.data(), f_count.data() + f_count.size(), limit, nf)) throw bad("bad face count '" + f_count + "'");
  soup = Polygon_soup();
  soup.points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(!lines.next_line()) throw bad("vertex " + std::to_string(i) + " is missing or has fewer than 3 coordinates");
    double c[3];
    for(int k = 0; k < 3; ++k)
    {
      if(!lines.next_token(b, e)) throw bad("vertex " + std::to_string(i) + " is missing or has fewer than 3 coordinates");
      if(!internal::parse_number(b, e, c[k])) throw bad("vertex " + std::to_string(i) + " has a coordinate that is not a number");
    }
    soup.points.emplace_back(c[0], c[1], c[2]);
  }
  soup.first.reserve(nf + 1);
  soup.corners.reserve(3 * nf);
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(!lines.next_line() || !lines.next_token(b, e)) throw bad("face " + std::to_string(i) + " is missing");
    std::size_t n = 0;
    if(!internal::parse_count(b, e, limit, n)) throw bad("bad number of face corners '" + std::string(b, e) + "'");
    for(std::size_t k = 0; k < n; ++k)
    {
      std::size_t v = 0;
      if(!lines.next_token(b, e)) throw bad("bad number of face corners: face " + std::to_string(i) + " has fewer than " + std::to_string(n));
      if(!internal::parse_count(b, e, nv == 0 ? 0 : nv - 1, v) || nv == 0) throw bad("bad vertex index '" + std::string(b, e) + "'");
      soup.corners.push_back(v);
    }
    soup.add_polygon_end(); // what follows the indices (a colour) is not read
  }
  return true;
}

// Reads a binary STL file if `text` is one: the 80-byte header, the triangle count, and
// 50 bytes per triangle whose size matches the file's. Each triangle gets three points
// of its own.
inline bool read_binary_stl(const std::string& text, Polygon_soup& soup)
{
  if(text.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, text.data() + 80, 4);
  if(text.size() != 84 + 50 * std::size_t(n)) return false;
  soup = Polygon_soup();
  soup.points.reserve(3 * std::size_t(n));
  soup.corners.reserve(3 * std::size_t(n));
  soup.first.reserve(std::size_t(n) + 1);
  for(std::size_t t = 0; t < n; ++t)
  {
    const char* record = text.data() + 84 + 50 * t + 12; // after the facet normal
    for(int k = 0; k < 3; ++k)
    {
      float c[3];
      std::memcpy(c, record + 12 * k, 12);
      soup.corners.push_back(soup.points.size());
      soup.points.emplace_back(double(c[0]), double(c[1]), double(c[2]));
    }
    soup.add_polygon_end();
  }
  return true;
}

// Reads an ASCII STL file ("solid" ... "facet" ... "vertex x y z" ... "endsolid") if
// `text` is one; throws Input_error if it starts like one but is malformed.
inline bool read_ascii_stl(const std::string& text, const std::string& path, Polygon_soup& soup)
{
  internal::Line_reader lines(text);
  const char *b = nullptr, *e = nullptr;
  if(!lines.next_line() || !lines.next_token(b, e) || std::string(b, e) != "solid") return false;
  auto bad = [&](const std::string& what) { return Input_error("'" + path + "' is not a valid ASCII STL file: " + what); };
  soup = Polygon_soup();
  std::size_t in_facet = 0; // vertices of the current facet so far
  bool facet_open = false;
  while(lines.next_line())
  {
    lines.next_token(b, e);
    const std::string keyword(b, e);
    if(keyword == "vertex")
    {
      if(!facet_open) throw bad("a vertex outside a facet");
      double c[3];
      for(int k = 0; k < 3; ++k)
        if(!lines.next_token(b, e) || !internal::parse_number(b, e, c[k])) throw bad("a vertex without three numbers");
      soup.corners.push_back(soup.points.size());
      soup.points.emplace_back(c[0], c[1], c[2]);
      ++in_facet;
    }
    else if(keyword == "facet") { facet_open = true; in_facet = 0; }
    else if(keyword == "endfacet")
    {
      if(!facet_open || in_facet < 3) throw bad("a facet with fewer than three vertices");
      facet_open = false;
      soup.add_polygon_end();
    }
    else if(keyword == "outer" || keyword == "endloop" || keyword == "endsolid" || keyword == "solid") continue;
    else throw bad("unknown keyword '" + keyword + "'");
  }
  if(facet_open) throw bad("the last facet has no 'endfacet'");
  return true;
}

// Reads the polygon file `path` (OFF, STL, OBJ, PLY) into a soup, or throws Input_error
// with the reason.
inline Polygon_soup read_polygon_file(const std::string& path)
{
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec))
    throw Input_error("cannot read '" + path + "': no such file");
  Polygon_soup soup;
  const std::string extension = internal::lower_extension(path);
  bool read = false;
  if(extension == ".off" || extension == ".stl")
  {
    std::string text;
    {
      std::ifstream is(path, std::ios::binary);
      const auto size = std::filesystem::file_size(path, ec);
      if(!is || ec) throw Input_error("cannot read '" + path + "'");
      text.resize(std::size_t(size));
      if(!is.read(&text[0], std::streamsize(size))) throw Input_error("cannot read '" + path + "'");
    }
    if(extension == ".off")
    {
      // CGAL's OFF scanner is not given what is not plain OFF: a corrupt header can make it allocate without bound
      if(!read_plain_off(text, path, soup))
        throw Input_error("cannot read '" + path + "' as a polygon mesh: it does not start with an OFF header");
      read = true;
    }
    else
    {
      // a binary STL whose header starts with "solid" is read as binary first: its size tells
      read = read_binary_stl(text, soup) || read_ascii_stl(text, path, soup);
      // STL repeats the corners of every triangle: joined here, as CGAL's STL reader does,
      // so that the repairs count only what the file's format does not explain
      merge_duplicate_points(soup.points, soup.corners);
    }
  }
  if(!read)
  {
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    try { read = CGAL::IO::read_polygon_soup(path, points, polygons); }
    catch(const std::exception&) { read = false; } // e.g. std::bad_alloc for a corrupt count
    if(read)
    {
      soup = Polygon_soup();
      soup.points.swap(points);
      for(const auto& p : polygons)
      {
        soup.corners.insert(soup.corners.end(), p.begin(), p.end());
        soup.add_polygon_end();
      }
    }
  }
  if(!read)
    throw Input_error("cannot read '" + path + "' as a polygon mesh (OFF, OBJ, PLY or STL)");
  if(soup.number_of_polygons() == 0)
    throw Input_error("'" + path + "' has no faces");
  for(std::size_t i = 0; i < soup.points.size(); ++i)
  {
    const K::Point_3& p = soup.points[i];
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Input_error("'" + path + "': vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for(std::size_t v : soup.corners)
    if(v >= soup.points.size()) throw Input_error("'" + path + "': a face refers to vertex " + std::to_string(v) + ", which does not exist");
  return soup;
}

} // namespace tool

#endif
