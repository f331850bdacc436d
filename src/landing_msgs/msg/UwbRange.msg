# One two-way-ranging measurement between the tag and one anchor.
string anchor_id        # as in the uwb_localizer ~anchors parameter
float64 range           # m, tag antenna to anchor antenna
float64 range_std       # m, 1-sigma; 0 = use the node's default
float32 quality         # driver-specific (e.g. first-path RSSI, dBm); NaN if unknown
