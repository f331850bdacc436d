// uwb_localizer as a nodelet (uwb_localizer/UwbLocalizerNodelet), so that the whole stack
// runs in one manager; the same UwbLocalizerRos as uwb_localizer_node. Its callbacks are
// on the nodelet's single-threaded queue (getNodeHandle), as in the node's ros::spin().
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <stdexcept>

#include "uwb_localizer/ros/uwb_localizer_ros.h"

namespace uwb_localizer {

class UwbLocalizerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    node_ = std::make_unique<UwbLocalizerRos>(getNodeHandle(), getPrivateNodeHandle());
    // A configuration the localizer cannot run with fails the load (the node exits on it):
    // the manager reports it and the nodelet is not loaded, rather than running inert.
    if (!node_->start()) {
      node_.reset();
      throw std::runtime_error("uwb_localizer: configuration invalid, not loaded");
    }
  }

  std::unique_ptr<UwbLocalizerRos> node_;
};

}  // namespace uwb_localizer

PLUGINLIB_EXPORT_CLASS(uwb_localizer::UwbLocalizerNodelet, nodelet::Nodelet)
