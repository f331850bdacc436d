#include "landing_fsm/ros/instance_slot.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>

namespace landing_fsm {

namespace {

struct Registry {
  std::mutex mutex;
  std::condition_variable released;
  std::set<std::string> held;
};

Registry& registry() {
  static Registry r;  // the library stays loaded while the manager runs
  return r;
}

}  // namespace

bool InstanceSlot::acquire(const std::string& name, double timeout_s, double* waited_s) {
  Registry& r = registry();
  std::unique_lock<std::mutex> lock(r.mutex);
  *waited_s = 0.0;
  if (r.held.count(name) != 0) {
    const auto start = std::chrono::steady_clock::now();
    const bool free = r.released.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                          [&] { return r.held.count(name) == 0; });
    *waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!free) return false;
  }
  r.held.insert(name);
  name_ = name;
  return true;
}

InstanceSlot::~InstanceSlot() {
  if (name_.empty()) return;
  Registry& r = registry();
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    r.held.erase(name_);
  }
  r.released.notify_all();
}

}  // namespace landing_fsm
