#include "rendered_scene.h"

#include "tag_servo/frames.h"

namespace tag_servo {

RenderedScene::RenderedScene(const landing_sim::Board& board,
                             const landing_sim::CameraConfig& camera)
    : camera_(camera), renderer_(board) {}

CameraModel RenderedScene::camera() const { return camera_.pinhole(); }

PadBoard RenderedScene::board() const { return renderer_.board(); }

vpHomogeneousMatrix RenderedScene::bodyInPad(double x, double y, double height, double roll,
                                             double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotationYawPitchRoll(yaw, pitch, roll);
  T.translation() = Eigen::Vector3d(x, y, height);
  return toVisp(T);
}

vpHomogeneousMatrix RenderedScene::cameraInPad(const vpHomogeneousMatrix& pMb) const {
  return pMb * camera_.baseToOptical();
}

Eigen::Vector3d RenderedScene::upInCamera(const vpHomogeneousMatrix& pMc) {
  return toEigen(pMc).linear().transpose() * Eigen::Vector3d::UnitZ();
}

void RenderedScene::render(const vpHomogeneousMatrix& pMc, double noise_std, std::mt19937& rng,
                           vpImage<unsigned char>& image) const {
  image.resize(camera_.config().height, camera_.config().width);
  renderer_.render(camera_.intrinsics(), pMc.inverse(), image);
  landing_sim::CameraModel::addGaussianNoise(image, noise_std, rng);
}

landing_sim::Board landingBoard() {
  // Keep in sync with config/landing_board.yaml.
  landing_sim::Board b;
  b.pad_size = 1.0;
  b.tags = {landing_sim::BoardTag{0, 0.38, 0.0, 0.25}, landing_sim::BoardTag{1, 0.06, 0.0, -0.07},
            landing_sim::BoardTag{2, 0.15, 0.0, -0.3}};
  return b;
}

}  // namespace tag_servo
