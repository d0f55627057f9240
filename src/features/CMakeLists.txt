# SPDX-License-Identifier: GPL-2.0-or-later
# Marker detectors: an image in, the ordered reference points out (MarkerDetection,
# vpFeaturePoint). The shared interface sits here; each detector, its parameters and its marker
# layout in a folder of its own (color/, linegrid/, texture/, apriltag/); gathered from those
# layouts, each marker's one definition (its name, its reference points, the plate carrying it)
# and the marker's pose from a detection. Knows nothing of robots, scenes or files beyond its
# own parameter files. The AprilTag families that Debian's ViSP build leaves out come from the
# apriltag library.
vservo_add_module(features LAYER 2 DEPENDS core camera PRIVATE_LIBRARIES apriltag::apriltag
                  PUBLIC_HEADERS DetectorFactory.h MarkerDetector.h MarkerDetection.h FeatureAdapters.h MarkerKind.h MarkerGeometry.h
                  MarkerPlate.h MarkerPose.h ServoedPoints.h
                  color/ColorMarkerDetector.h color/ColorMarkerParams.h color/ColorMarkerLayout.h
                  linegrid/LineGridDetector.h linegrid/LineGridParams.h linegrid/LineGridMarker.h linegrid/StripeCandidates.h
                  texture/TextureMarkerDetector.h texture/TextureMarkerParams.h texture/KeypointFeatures.h texture/PlateAlignment.h
                  apriltag/AprilTagMarkerDetector.h apriltag/AprilTagParams.h apriltag/AprilTagLibrary.h)
