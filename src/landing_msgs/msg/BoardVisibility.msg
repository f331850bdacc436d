# From which heights the downward camera sees the landing board (tag_servo, latched,
# republished when camera_info changes). landing_fsm derives its search height,
# tracking height and blind final descent from it (docs/architecture.md).
std_msgs/Header header          # stamp = the camera_info it was derived from
float64 fit_height              # m above the pad: below it no tag of the board is sure to fit the image
float64 detect_height           # m above the pad: above it no tag is large enough to decode
float64 footprint_half_per_m    # half the narrower image side on the ground per m of height
float64 min_tag_px              # px, the decode limit detect_height assumes (~min_tag_px)
