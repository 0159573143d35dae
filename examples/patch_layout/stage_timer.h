// Copyright (c) 2026 The Surface_mesh_patch_layout authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's stages timed, and a progress line on stderr for every stage that runs longer
// than a second: one when it has run for a second, one with its time when it ends.

#ifndef SMPL_TOOL_STAGE_TIMER_H
#define SMPL_TOOL_STAGE_TIMER_H

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace tool {

class Stage_timer
{
public:
  typedef std::chrono::steady_clock Clock;

  // progress: print the progress lines (otherwise the stages are only timed)
  explicit Stage_timer(bool progress) : m_progress(progress)
  {
    if(m_progress) m_watcher = std::thread([this] { watch(); });
  }
  ~Stage_timer()
  {
    if(!m_progress) return;
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_done = true;
    }
    m_wake.notify_all();
    m_watcher.join();
  }
  Stage_timer(const Stage_timer&) = delete;
  Stage_timer& operator=(const Stage_timer&) = delete;

  // Runs f() as the stage `name` and returns what it returns; its time is recorded even
  // if it throws.
  template <class F>
  auto run(const std::string& name, F&& f)
  {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_current = name;
      m_start = Clock::now();
      m_announced = false;
      ++m_stage;
    }
    m_wake.notify_all();
    struct Record
    {
      Stage_timer* t;
      ~Record() { t->end_stage(); }
    } record{this};
    return f();
  }

  // (name, wall-clock seconds) of the stages in the order they first ran
  const std::vector<std::pair<std::string, double>>& stages() const { return m_stages; }
  double total() const
  {
    double s = 0;
    for(const auto& st : m_stages) s += st.second;
    return s;
  }

private:
  void end_stage()
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    const double d = std::chrono::duration<double>(Clock::now() - m_start).count();
    // a stage run twice (writing before and after the cut) is one entry, its times summed
    auto same = std::find_if(m_stages.begin(), m_stages.end(), [&](const auto& s) { return s.first == m_current; });
    if(same != m_stages.end()) same->second += d;
    else m_stages.emplace_back(m_current, d);
    if(m_progress && d > 1.) std::cerr << "patch_layout: " << m_current << " took " << d << " s" << std::endl;
    m_current.clear();
    ++m_stage;
  }
  void watch()
  {
    std::unique_lock<std::mutex> lock(m_mutex);
    while(!m_done)
    {
      if(m_current.empty() || m_announced) { m_wake.wait(lock); continue; }
      const std::size_t stage = m_stage;
      const Clock::time_point due = m_start + std::chrono::seconds(1);
      m_wake.wait_until(lock, due, [&] { return m_done || m_stage != stage; });
      if(!m_done && m_stage == stage && Clock::now() >= due)
      {
        std::cerr << "patch_layout: " << m_current << " ..." << std::endl;
        m_announced = true;
      }
    }
  }

  const bool m_progress;
  std::vector<std::pair<std::string, double>> m_stages;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::thread m_watcher;
  std::string m_current; // the stage running, empty between stages
  Clock::time_point m_start;
  std::size_t m_stage = 0; // counts starts and ends, so that the watcher sees a change
  bool m_announced = false, m_done = false;
};

} // namespace tool

#endif
