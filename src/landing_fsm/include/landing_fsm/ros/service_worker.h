// Runs blocking service calls (mavros/set_mode, mavros/cmd/arming) on a thread of
// its own so the control timer never waits for the autopilot. A request of a kind
// already queued is dropped: the state machine rate-limits and retries anyway.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace landing_fsm {

class ServiceWorker {
 public:
  ServiceWorker();
  ~ServiceWorker();
  ServiceWorker(const ServiceWorker&) = delete;
  ServiceWorker& operator=(const ServiceWorker&) = delete;

  // False when a job of this kind is still pending.
  bool post(const std::string& kind, std::function<void()> job);

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::pair<std::string, std::function<void()>>> jobs_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace landing_fsm
