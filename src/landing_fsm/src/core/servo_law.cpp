#include "landing_fsm/servo_law.h"

#include "landing_fsm/pid_law.h"
#include "landing_fsm/visp_pbvs_law.h"

namespace landing_fsm {

std::unique_ptr<ServoLaw> makeServoLaw(const Params& params) {
  if (params.controller == ControllerType::kVispPbvs) return std::make_unique<VispPbvsLaw>(params);
  return std::make_unique<PidLaw>(params);
}

}  // namespace landing_fsm
