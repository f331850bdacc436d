# All ranges of one ranging epoch of one UWB tag.
std_msgs/Header header  # stamp = ranging epoch, frame_id = the tag's frame (e.g. base_link)
UwbRange[] ranges
