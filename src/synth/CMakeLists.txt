# SPDX-License-Identifier: GPL-2.0-or-later
# Synthetic sequences: sequence specs, the views they plan, their renders and exact ground truth;
# the sensitivity sweeps, which score a detector on rendered views one condition at a time.
vservo_add_module(synth LAYER 5 DEPENDS core camera features robot io sim eval
                  PUBLIC_HEADERS SyntheticScene.h SyntheticView.h SyntheticDegradations.h SensitivitySweep.h)
