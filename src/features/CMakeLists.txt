# Marker detectors: an image in, the ordered reference points out (MarkerDetection,
# vpFeaturePoint). Knows nothing of robots, scenes or files beyond its own parameter files.
# The AprilTag families that Debian's ViSP build leaves out come from the apriltag library.
vservo_add_module(features PRIVATE_LIBRARIES apriltag::apriltag)
