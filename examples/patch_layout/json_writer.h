// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A minimal streaming JSON writer for the tool's report.

#ifndef PATCH_LAYOUT_TOOL_JSON_WRITER_H
#define PATCH_LAYOUT_TOOL_JSON_WRITER_H

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

class Json_writer
{
public:
  explicit Json_writer(std::ostream& os) : os_(os) {}

  Json_writer& begin_object() { value_prefix(); os_ << '{'; first_.push_back(true); return *this; }
  Json_writer& end_object() { first_.pop_back(); os_ << '}'; return *this; }
  Json_writer& begin_array() { value_prefix(); os_ << '['; first_.push_back(true); return *this; }
  Json_writer& end_array() { first_.pop_back(); os_ << ']'; return *this; }

  Json_writer& key(const std::string& k)
  {
    separator();
    write_string(k);
    os_ << ':';
    after_key_ = true;
    return *this;
  }

  Json_writer& value(const std::string& s) { value_prefix(); write_string(s); return *this; }
  Json_writer& value(const char* s) { return value(std::string(s)); }
  Json_writer& value(bool b) { value_prefix(); os_ << (b ? "true" : "false"); return *this; }
  Json_writer& null_value() { value_prefix(); os_ << "null"; return *this; }
  Json_writer& value(double d)
  {
    value_prefix();
    if(!std::isfinite(d)) { os_ << "null"; return *this; }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", d);
    os_ << buf;
    return *this;
  }
  Json_writer& value(int i) { value_prefix(); os_ << i; return *this; }
  Json_writer& value(long i) { value_prefix(); os_ << i; return *this; }
  Json_writer& value(unsigned long i) { value_prefix(); os_ << i; return *this; }
  Json_writer& value(unsigned i) { value_prefix(); os_ << i; return *this; }

  template <class T> Json_writer& field(const std::string& k, const T& v) { key(k); return value(v); }

private:
  void separator()
  {
    if(first_.empty()) return;
    if(!first_.back()) os_ << ',';
    first_.back() = false;
  }
  void value_prefix()
  {
    if(after_key_) { after_key_ = false; return; }
    separator();
  }
  void write_string(const std::string& s)
  {
    os_ << '"';
    for(char c : s)
    {
      switch(c)
      {
        case '"': os_ << "\\\""; break;
        case '\\': os_ << "\\\\"; break;
        case '\n': os_ << "\\n"; break;
        case '\t': os_ << "\\t"; break;
        case '\r': os_ << "\\r"; break;
        default:
          if(static_cast<unsigned char>(c) < 0x20)
          {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            os_ << buf;
          }
          else
            os_ << c;
      }
    }
    os_ << '"';
  }

  std::ostream& os_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

#endif
