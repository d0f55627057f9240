# SPDX-License-Identifier: GPL-2.0-or-later
# The PA10: DH model, forward kinematics, Jacobians, joint limits. Knows nothing of images.
vservo_add_module(robot LAYER 1 DEPENDS core
                  PUBLIC_HEADERS Pa10Model.h Pa10Kinematics.h PoseConversion.h RobotLimits.h)
