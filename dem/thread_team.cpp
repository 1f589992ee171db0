#include "dem/thread_team.hpp"

#include <mutex>
#include <thread>
#include <vector>

namespace gr::dem {

namespace {

// True on a thread while it runs a region's job (a nested region then runs
// on that thread alone).
thread_local bool in_region = false;

// The process's team: size() - 1 worker threads that run each region's job
// beside the caller. Workers and the caller meet at two barriers per region,
// `start` (the job is published; release/acquire makes it visible) and
// `done` (every member has finished it).
class Team {
 public:
  static Team& instance() {
    static Team team;
    return team;
  }
  ~Team() { stop_workers(); }

  void run(std::size_t nt, const std::function<void(const TeamMember&)>& job) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (nt != size_) resize(nt);
    job_ = &job;
    start_.wait(size_);
    in_region = true;
    job(TeamMember{0, size_});
    in_region = false;
    done_.wait(size_);
    job_ = nullptr;
  }

 private:
  Team() = default;

  void resize(std::size_t nt) {
    stop_workers();
    size_ = nt;
    for (std::size_t t = 1; t < nt; ++t) workers_.emplace_back([this, t] { work(t); });
  }

  void stop_workers() {
    if (workers_.empty()) return;
    stop_ = true;
    start_.wait(size_);  // releases every worker into its stop check
    for (std::thread& w : workers_) w.join();
    workers_.clear();
    stop_ = false;
    size_ = 1;
  }

  void work(std::size_t t) {
    in_region = true;
    const std::size_t nt = size_;
    for (;;) {
      start_.wait(nt);
      if (stop_) return;
      (*job_)(TeamMember{t, nt});
      done_.wait(nt);
    }
  }

  std::mutex mutex_;
  std::vector<std::thread> workers_;
  std::size_t size_ = 1;
  // Written by the caller before `start`, read by the workers after it.
  const std::function<void(const TeamMember&)>* job_ = nullptr;
  bool stop_ = false;
  SpinBarrier start_, done_;
};

}  // namespace

void run_in_team(const std::function<void(const TeamMember&)>& job) {
  const std::size_t nt = max_team_size();
  if (in_region || nt <= 1) {
    const bool outer = !in_region;
    in_region = true;
    job(TeamMember{0, 1});
    if (outer) in_region = false;
    return;
  }
  Team::instance().run(nt, job);
}

}  // namespace gr::dem
