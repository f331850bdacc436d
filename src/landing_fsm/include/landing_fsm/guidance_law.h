// The guidance law: from pad_estimator's estimate to a velocity command (before the
// command limiter). Two laws, one per phase:
//  - approach (UWB_GUIDANCE, FOLLOW): towards the pad at uwb_max_speed, slowing within
//    uwb_slowdown_radius, the pad's velocity fed forward; the height held at the search
//    height (uwb_kp_z);
//  - track (TRACKING, DESCENDING, TOUCHDOWN): the paper's eq. 20-22 (PID, or ViSP's PBVS:
//    ServoLaw) on the position error over the pad, the pad's velocity and its
//    acceleration times the vehicle's lead fed forward.
// It estimates nothing and decides nothing: the state machine says which law, at which
// height, with which lead.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "landing_fsm/params.h"
#include "landing_fsm/servo_law.h"

namespace landing_fsm {

class GuidanceLaw {
 public:
  explicit GuidanceLaw(const Params& params);

  // A change of controller makes a new law; otherwise the law keeps its state.
  void setParams(const Params& params);
  void reset() { law_->reset(); }  // the PID's integral and derivative history
  void setHorizontalGains(double kp, double kd) { law_->setHorizontalGains(kp, kd); }

  // UWB guidance: `relative` the pad minus the vehicle (m, ENU), `height` above the pad (m,
  // NaN: the height is not controlled), `pad_velocity` the pad's own (m/s, ENU).
  Eigen::Vector3d approach(const Eigen::Vector2d& relative, double height, double search_height,
                           const Eigen::Vector2d& pad_velocity) const;

  // Eq. 20 with p_b = 0: the vehicle relative to the pad is -relative, the desired one
  // (0, 0, setpoint_z); `height` is the measured one (NaN: taken as the setpoint).
  // `pad_acceleration` (m/s^2, ENU) times `lead` (s) is fed forward with the velocity.
  Eigen::Vector3d track(const Eigen::Vector2d& relative, double height, double setpoint_z,
                        const Eigen::Vector2d& pad_velocity,
                        const Eigen::Vector2d& pad_acceleration, double lead, double dt);

 private:
  Params params_;
  std::unique_ptr<ServoLaw> law_;
};

}  // namespace landing_fsm
