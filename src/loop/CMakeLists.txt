# SPDX-License-Identifier: GPL-2.0-or-later
# The servo loop and its two configurations, the closed loop and the tracking experiment: the
# servo task driven by detections of the rendered scene or by exact projections, delay
# handling, logs and videos.
vservo_add_module(loop LAYER 4 DEPENDS core camera features robot control io sim
                  PUBLIC_HEADERS ServoLoop.h ImageSource.h RenderedScene.h ExactProjections.h CameraImageSource.h ClosedLoop.h
                  DetectionTiming.h LoopMetrics.h TrackingExperiment.h)
