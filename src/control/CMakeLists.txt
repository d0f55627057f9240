# SPDX-License-Identifier: GPL-2.0-or-later
# The servo task and the robots it drives: vpServo point-feature tasks, the PA10 and a free
# camera behind one interface, delay prediction. Knows nothing of images, detectors or the scene.
vservo_add_module(control LAYER 2 DEPENDS core robot
                  PUBLIC_HEADERS ServoRobot.h JointWeights.h RobotModel.h RobotActuator.h Pa10KinematicModel.h SimulatedRobot.h FreeCameraModel.h
                  FreeCamera.h StillCamera.h ViSPArmModel.h VpRobotActuator.h SynchronousSimulator.h Viper850Robot.h Afma6Robot.h RobotKind.h
                  ServoController.h JointLimitAvoidance.h PointServoTask.h TargetPrediction.h AdaptivePrediction.h)
