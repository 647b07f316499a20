// The search thread: conflicts' searches, most urgent first, while the engine's thread goes on
// with the samples (DESIGN.md: "on its own thread ... most urgent first").
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "atc/policy/policy.hpp"
#include "atc/service/resolution_advisor.hpp"
#include "atc/service/search_job.hpp"

namespace atc::service {

/// Runs SearchJobs with a ResolutionAdvisor of its own, the job with the earliest loss first.
/// With `threaded` false there is no thread: submit() runs the job at once on the caller's
/// thread (deterministic: tests and offline use). All members are called from one thread (the
/// engine's); the jobs run on the worker's.
class SearchWorker {
 public:
  /// `policy` may be null; it must outlive the worker.
  SearchWorker(const policy::Policy* policy, AdviceSettings settings, bool threaded);
  ~SearchWorker();
  SearchWorker(const SearchWorker&) = delete;
  SearchWorker& operator=(const SearchWorker&) = delete;

  /// Holds a search until release(); a held or queued (not yet running) search of the same
  /// conflict is dropped.
  void submit(std::unique_ptr<SearchJob> job);
  /// Queues the searches held, for the thread: the caller releases them once it has published
  /// the advice that started them, so that the search does not take a core from the advice's
  /// computation and publication. The thread starts none until kDeliveryGrace after the last
  /// release.
  void release();
  /// How long the searches released wait for the advice just published to be delivered. On this
  /// 2-core VM a search started at once delayed the delivery of the advice that started it by 3
  /// to 5.5 ms (a pair and a cluster advised by one sample: 30 aircraft p99 5.2-6.8 ms, the
  /// single advisories' delivery 0.3 ms), whatever the search thread's nice level; 5 ms later,
  /// p99 2.0-3.1 ms in four runs (BENCHMARKS.md, 2026-12-24).
  static constexpr std::chrono::milliseconds kDeliveryGrace{5};
  /// Drops the held or queued search of the conflict, if any (one running finishes; its result
  /// is the caller's to drop).
  void cancel(const std::string& conflict_id);
  /// The searches finished since the last call, in the order they finished.
  std::vector<std::unique_ptr<SearchJob>> finished();
  /// Releases the held searches and blocks until none is queued or running (tests).
  void wait_idle();

 private:
  void run();

  ResolutionAdvisor advisor_;
  bool threaded_;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::vector<std::unique_ptr<SearchJob>> held_;  ///< the caller's thread's only
  std::vector<std::unique_ptr<SearchJob>> queued_, done_;
  bool running_ = false;
  bool stop_ = false;
  std::chrono::steady_clock::time_point start_after_;  ///< no search starts before
  std::thread thread_;                                 // last: started once the rest is built
};

}  // namespace atc::service
