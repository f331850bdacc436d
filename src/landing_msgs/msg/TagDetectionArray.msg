# Every configured tag found in one image; published for every processed image,
# empty when nothing was found, so that consumers can tell "seen nothing" from "no image".
std_msgs/Header header  # stamp = image capture stamp, frame_id = camera_optical_frame
TagDetection[] detections
