// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Names of the instances of parameterised tests: what the parameter is (a part's name, a
// mesh size, a noise level), so that a test's name is the same from build to build and
// says what it runs on. GoogleTest's default would name them by index, and CTest's
// discovery would add the parameter's printed value (for a char pointer, its address).

#ifndef SMPL_TEST_TEST_NAMES_H
#define SMPL_TEST_TEST_NAMES_H

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <utility>

namespace test_names {

// letters, digits and underscores only, as GoogleTest requires
inline std::string identifier(const std::string& s)
{
  std::string out;
  for(char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return out.empty() ? std::string("unnamed") : out;
}

inline std::string name_of(const char* part) { return identifier(part); }
inline std::string name_of(const std::string& part) { return identifier(part); }
inline std::string name_of(std::size_t n) { return std::to_string(n); }
// a fraction, in per mille: 0.005 -> "5permille"
inline std::string fraction_name(double x) { return std::to_string(long(std::lround(x * 1000))) + "permille"; }
template <class A>
std::string name_of(const std::pair<A, double>& p) { return name_of(p.first); }
template <class A>
std::string name_of(const std::tuple<A, double>& t) { return name_of(std::get<0>(t)) + "_" + fraction_name(std::get<1>(t)); }

// The name generator for INSTANTIATE_TEST_SUITE_P.
struct By_parameter
{
  template <class P>
  std::string operator()(const ::testing::TestParamInfo<P>& info) const { return name_of(info.param); }
};

} // namespace test_names

#endif
