# Synthetic sequences: sequence specs, the views they plan, their renders and exact ground truth.
vservo_add_module(synth DEPENDS features robot io sim)
