# SPDX-License-Identifier: GPL-2.0-or-later
# The camera: its intrinsics and image size (CameraModel), ViSP camera files, undistortion.
vservo_add_module(camera LAYER 1 DEPENDS core
                  PUBLIC_HEADERS CameraModel.h CameraParameterFile.h CameraProjection.h Undistortion.h)
