// At most one live instance per nodelet name in a process.
//
// nodelet's unload_nodelet can return before the nodelet has been destroyed. If a
// callback of the nodelet is running on a manager worker thread at that moment, that
// callback keeps the nodelet alive (nodelet's callback queue locks a weak pointer to
// it), and the destructor runs on that thread once the callback returns. landing_fsm's
// set_parameters callback writes every value back to the parameter server, so it takes
// tens of milliseconds. A load_nodelet of the same name right after (a quick restart)
// then runs onInit while the previous instance still exists:
//   - its services still hold landing_fsm/start, landing_fsm/abort and ~set_parameters;
//     roscpp refuses to advertise them a second time in one process and only logs an
//     error, which leaves a nodelet without start and abort;
//   - its unregistration at the master can remove the new instance's registration of
//     the same names;
//   - its service worker may still be talking to the autopilot.
// An InstanceSlot is the first member of the nodelet, so it is destroyed last, after
// every service, timer and thread. onInit acquires it first, and so waits until the
// previous instance of the same name is gone.
#pragma once

#include <string>

namespace landing_fsm {

class InstanceSlot {
 public:
  InstanceSlot() = default;
  ~InstanceSlot();  // releases the name
  InstanceSlot(const InstanceSlot&) = delete;
  InstanceSlot& operator=(const InstanceSlot&) = delete;

  // Holds `name` once no other slot in the process holds it, waiting at most
  // `timeout_s` (wall time) for that. Returns false on timeout; *waited_s is how long
  // it waited (0 when the name was free).
  bool acquire(const std::string& name, double timeout_s, double* waited_s);

 private:
  std::string name_;  // empty: not held
};

}  // namespace landing_fsm
