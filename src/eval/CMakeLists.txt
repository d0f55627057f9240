# SPDX-License-Identifier: GPL-2.0-or-later
# Detection evaluation: detection records, per-frame errors against ground truth, summaries and
# the undistorted records.
vservo_add_module(eval LAYER 4 DEPENDS core camera features io
                  PUBLIC_HEADERS DetectionEvaluation.h DetectionRecord.h)
