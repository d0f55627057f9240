# Detection evaluation: detection records, per-frame errors against ground truth, summaries,
# the undistorted points, and the sensitivity sweeps over rendered views.
vservo_add_module(eval DEPENDS features io synth)
