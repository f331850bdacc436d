// Rendered test scenes for tag_servo's tests, rostest publisher and benchmark:
// landing_sim's PadRenderer and paper camera (640x480, 94 deg), a vehicle at a
// given pose above the pad with the downward camera of docs/integration.md.
// Built only when landing_sim is available (tests and bench).
#pragma once

#include <landing_sim/camera_model.h>
#include <landing_sim/pad_renderer.h>

#include <Eigen/Core>
#include <random>

#include "tag_servo/camera_model.h"
#include "tag_servo/pad_board.h"

namespace tag_servo {

class RenderedScene {
 public:
  explicit RenderedScene(const landing_sim::Board& board,
                         const landing_sim::CameraConfig& camera = landing_sim::CameraConfig());

  // The same camera as tag_servo sees it (what camera_info would carry).
  CameraModel camera() const;
  // The same board as tag_servo reads it.
  PadBoard board() const;

  // Vehicle body (FLU) in the pad frame: at (x, y, height) with roll, pitch, yaw (rad).
  static vpHomogeneousMatrix bodyInPad(double x, double y, double height, double roll = 0.0,
                                       double pitch = 0.0, double yaw = 0.0);
  // The camera optical frame in the pad frame for that body pose (zero mount).
  vpHomogeneousMatrix cameraInPad(const vpHomogeneousMatrix& pMb) const;
  // 'Up' (the pad normal, as the pad lies level) in the camera frame.
  static Eigen::Vector3d upInCamera(const vpHomogeneousMatrix& pMc);

  // Renders the view from pMc with the camera's sensor noise (noise_std grey levels).
  void render(const vpHomogeneousMatrix& pMc, double noise_std, std::mt19937& rng,
              vpImage<unsigned char>& image) const;

  const landing_sim::CameraModel& simCamera() const { return camera_; }

 private:
  landing_sim::CameraModel camera_;
  landing_sim::PadRenderer renderer_;
};

// A board that stays measurable from 10 m to touchdown on a 1 m pad: a 0.38 m tag
// (far), a 0.15 m tag (middle) and a 0.06 m tag next to the pad centre, which is
// still in view when the camera is 0.15 m above it (tag36h11 ids 0, 2, 1).
landing_sim::Board landingBoard();

}  // namespace tag_servo
