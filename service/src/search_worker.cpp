// The search thread: a queue by loss time, one search at a time.
#include "atc/service/search_worker.hpp"

#include <algorithm>
#include <chrono>

namespace atc::service {

SearchWorker::SearchWorker(const policy::Policy* policy, AdviceSettings settings, bool threaded)
    : advisor_(policy, settings), threaded_(threaded) {
  if (threaded_) thread_ = std::thread([this] { run(); });
}

SearchWorker::~SearchWorker() {
  if (!threaded_) return;
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void SearchWorker::submit(std::unique_ptr<SearchJob> job) {
  if (!threaded_) {
    job->run(advisor_);
    done_.push_back(std::move(job));
    return;
  }
  const std::string& id = job->conflict_id();
  std::erase_if(held_, [&id](const auto& h) { return h->conflict_id() == id; });
  held_.push_back(std::move(job));
}

void SearchWorker::release() {
  if (held_.empty()) return;
  {
    const std::lock_guard lock(mutex_);
    for (std::unique_ptr<SearchJob>& job : held_) {
      const std::string& id = job->conflict_id();
      std::erase_if(queued_, [&id](const auto& q) { return q->conflict_id() == id; });
      queued_.push_back(std::move(job));
    }
    start_after_ = std::chrono::steady_clock::now() + kDeliveryGrace;
  }
  held_.clear();
  wake_.notify_one();
}

void SearchWorker::cancel(const std::string& conflict_id) {
  std::erase_if(held_, [&conflict_id](const auto& h) { return h->conflict_id() == conflict_id; });
  const std::lock_guard lock(mutex_);
  std::erase_if(queued_, [&conflict_id](const auto& q) { return q->conflict_id() == conflict_id; });
  if (queued_.empty() && !running_) idle_.notify_all();
}

std::vector<std::unique_ptr<SearchJob>> SearchWorker::finished() {
  const std::lock_guard lock(mutex_);
  return std::exchange(done_, {});
}

void SearchWorker::wait_idle() {
  if (!threaded_) return;
  release();
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return queued_.empty() && !running_; });
}

void SearchWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !queued_.empty(); });
    if (stop_) return;
    if (std::chrono::steady_clock::now() < start_after_) {
      wake_.wait_until(lock, start_after_);
      continue;  // stopped, cancelled or released again meanwhile: look again
    }
    const auto most_urgent =
        std::min_element(queued_.begin(), queued_.end(),
                         [](const auto& x, const auto& y) { return x->t_los_s() < y->t_los_s(); });
    std::unique_ptr<SearchJob> job = std::move(*most_urgent);
    queued_.erase(most_urgent);
    running_ = true;
    lock.unlock();
    job->run(advisor_);
    lock.lock();
    running_ = false;
    done_.push_back(std::move(job));
    if (queued_.empty()) idle_.notify_all();
  }
}

}  // namespace atc::service
