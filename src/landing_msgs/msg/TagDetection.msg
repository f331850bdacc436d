# One AprilTag found in an image.
int32 id                           # tag id within the family
string family                      # e.g. tag36h11
float64 size                       # m, black-square edge length (0 = unknown, no pose)
float64[8] corners                 # px, undistorted, u0 v0 u1 v1 u2 v2 u3 v3 in the AprilTag library's order
bool pose_valid                    # pose below is meaningful (size and intrinsics known)
geometry_msgs/Pose pose            # tag frame in camera_optical_frame, m (ViSP / AprilTag tag frame: origin at the centre, x right and y down as the tag is printed, z into the tag, i.e. down into a pad lying flat)
float64 reprojection_error         # px, RMS of the chosen pose solution
float64 reprojection_error_alt     # px, RMS of the other planar solution (flip ambiguity)
