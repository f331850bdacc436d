#include "landing_fsm/ros/service_worker.h"

#include <algorithm>

namespace landing_fsm {

ServiceWorker::ServiceWorker() : thread_([this] { run(); }) {}

ServiceWorker::~ServiceWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool ServiceWorker::post(const std::string& kind, std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool pending = std::any_of(jobs_.begin(), jobs_.end(),
                                     [&](const auto& queued) { return queued.first == kind; });
    if (pending) return false;
    jobs_.emplace_back(kind, std::move(job));
  }
  wake_.notify_one();
  return true;
}

void ServiceWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
    if (stop_) return;
    auto job = std::move(jobs_.front().second);
    lock.unlock();
    job();
    lock.lock();
    jobs_.pop_front();
  }
}

}  // namespace landing_fsm
