# SPDX-License-Identifier: GPL-2.0-or-later
# The simulated world: scene poses, the marker plate and its textures, backgrounds, the renderer
# and its image degradations, motion files and the project's motion generator.
# The AprilTag marker artwork is drawn from the apriltag library's tag36h11 family.
vservo_add_module(sim LAYER 3 DEPENDS core camera features robot io PRIVATE_LIBRARIES apriltag::apriltag apriltag::apriltag-utils
                  PUBLIC_HEADERS Scene.h SceneRenderer.h ImageDegradation.h PlateGeometry.h MarkerTextures.h BackgroundTexture.h MotionFile.h)
