# The closed loop and the tracking experiment: the servo task driven by detections (or exact
# projections) of the rendered scene, delay handling, logs and videos.
vservo_add_module(loop LAYER 4 DEPENDS core camera features robot control io sim
                  PUBLIC_HEADERS ClosedLoop.h ClosedLoopMetrics.h TrackingExperiment.h)
