#include "tag_servo/board_visibility.h"

#include <algorithm>
#include <limits>

namespace tag_servo {

BoardVisibility boardVisibility(const PadBoard& board, const CameraModel& camera,
                                double min_tag_px) {
  // The image's inscribed circle around the principal point, in pixels: the distance to
  // the nearest edge (pixel centres are integers, the edges at -0.5 and size - 0.5).
  const double inscribed = std::min({camera.cx + 0.5, camera.width - 0.5 - camera.cx,
                                     camera.cy + 0.5, camera.height - 0.5 - camera.cy});
  const double focal_max = std::max(camera.fx, camera.fy);
  const double focal_min = std::min(camera.fx, camera.fy);
  BoardVisibility v;
  v.fit_height = std::numeric_limits<double>::infinity();
  for (const PadTag& tag : board.tags) {
    double radius = 0.0;  // m, the outline's farthest corner from the pad centre
    for (const Eigen::Vector3d& corner : board.outline(tag)) {
      radius = std::max(radius, corner.head<2>().norm());
    }
    // The corner at `radius` projects radius * f / h from the principal point.
    v.fit_height = std::min(v.fit_height, radius * focal_max / std::max(inscribed, 1.0));
    v.detect_height = std::max(v.detect_height, focal_min * tag.size / min_tag_px);
  }
  v.footprint_half_per_m = std::max(inscribed, 1.0) / focal_max;
  return v;
}

}  // namespace tag_servo
