#include "tag_servo/json_output.h"

#include <Eigen/Geometry>
#include <cstdio>
#include <sstream>

#include "tag_servo/frames.h"

namespace tag_servo {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

}  // namespace

std::string detectionJson(const TagObservation& obs, const PoseCandidate* pose) {
  std::ostringstream s;
  s << "{\"id\": " << obs.id << ", \"corners\": [";
  for (int k = 0; k < 4; ++k) {
    s << (k ? ", " : "") << "[" << num(obs.corners[k].x()) << ", " << num(obs.corners[k].y())
      << "]";
  }
  s << "]";
  if (pose != nullptr) {
    const Eigen::Isometry3d T = toEigen(pose->cMt);
    const Eigen::Quaterniond q(T.linear());
    const Eigen::Vector3d t = T.translation();
    s << ", \"pose\": {\"t\": [" << num(t.x()) << ", " << num(t.y()) << ", " << num(t.z())
      << "], \"q\": [" << num(q.x()) << ", " << num(q.y()) << ", " << num(q.z()) << ", "
      << num(q.w()) << "]}, \"residual\": " << num(pose->residual_px);
  }
  s << "}";
  return s.str();
}

}  // namespace tag_servo
