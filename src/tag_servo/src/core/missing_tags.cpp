#include "tag_servo/missing_tags.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tag_servo/frames.h"

namespace tag_servo {
namespace {

// Mean projected edge (px) of a square of `size` centred at (x, y) on the pad, or -1
// when a corner is behind the camera.
double projectedEdge(const Eigen::Isometry3d& T, const CameraModel& cam, double x, double y,
                     double size) {
  const double h = size / 2.0;
  const Eigen::Vector3d corners[4] = {
      {x - h, y - h, 0.0}, {x + h, y - h, 0.0}, {x + h, y + h, 0.0}, {x - h, y + h, 0.0}};
  Eigen::Vector2d px[4];
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d c = T * corners[i];
    if (!(c.z() > 0.0)) return -1.0;
    px[i] = cam.project(c);
  }
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) sum += (px[(i + 1) % 4] - px[i]).norm();
  return sum / 4.0;
}

// Every corner in front of the camera and at least `margin` px inside `region`.
bool whollyInside(const Eigen::Isometry3d& T, const CameraModel& cam,
                  const std::vector<Eigen::Vector3d>& outline, const Roi& region, double margin) {
  for (const Eigen::Vector3d& corner : outline) {
    const Eigen::Vector3d c = T * corner;
    if (!(c.z() > 0.0)) return false;
    const Eigen::Vector2d px = cam.projectToImage(c);  // the region is of the raw image
    if (!(px.x() >= region.x - 0.5 + margin && px.x() <= region.x + region.width - 0.5 - margin &&
          px.y() >= region.y - 0.5 + margin && px.y() <= region.y + region.height - 0.5 - margin)) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string MissingTagConfig::invalidReason() const {
  if (!(min_tag_px > 0.0) || !std::isfinite(min_tag_px)) return "min_tag_px must be > 0";
  if (!(ratio == 0.0 || (ratio >= 1.0 && std::isfinite(ratio)))) {
    return "missing_tag_ratio must be 0 or >= 1";
  }
  return "";
}

std::string missingTagContradiction(const PadBoard& board, const vpHomogeneousMatrix& cMp,
                                    const std::set<int>& found, const CameraModel& cam,
                                    const Roi& searched, const MissingTagConfig& config) {
  if (config.ratio <= 0.0 || found.empty() || !cam.valid()) return "";
  const Eigen::Isometry3d T = toEigen(cMp);
  double largest_found = 0.0;
  for (const PadTag& tag : board.tags) {
    if (found.count(tag.id) == 0) continue;
    largest_found = std::max(largest_found, projectedEdge(T, cam, tag.x, tag.y, tag.size));
  }
  if (!(largest_found > 0.0)) return "";
  const Roi region = searched.fullFrame() ? Roi{0, 0, cam.width, cam.height} : searched;
  const double threshold = std::max(config.min_tag_px, config.ratio * largest_found);
  for (const PadTag& tag : board.tags) {
    if (found.count(tag.id) != 0) continue;
    const double edge = projectedEdge(T, cam, tag.x, tag.y, tag.size);
    if (!(edge >= threshold)) continue;
    // The outline must clear the region's edge by a margin: the prediction is the fused
    // pose's, a lens moves the image edge by a few pixels that the ideal projection does
    // not see (as in BoardVisibility), and a tag that just fits may still be missed. One
    // eighth of the edge (a bit of tag36h11's square), 3 px at least.
    if (!whollyInside(T, cam, board.outline(tag), region, std::max(3.0, edge / 8.0))) continue;
    char why[160];
    std::snprintf(why, sizeof(why),
                  "board tag %d would be wholly in view at %.0f px and was not found (largest "
                  "found tag %.0f px): a false detection",
                  tag.id, edge, largest_found);
    return why;
  }
  return "";
}

}  // namespace tag_servo
