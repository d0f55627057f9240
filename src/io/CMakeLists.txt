# SPDX-License-Identifier: GPL-2.0-or-later
# Files and streams in and out: CSV cells, tables and their declared columns, ground truth, output folders that refuse
# foreign files, tagged images, frame sources (image folders, videos, cameras), ViSP camera
# files read through the camera module, the command-line parser. The CRC of the PNG text chunk that tags images is zlib's.
vservo_add_module(io LAYER 2 DEPENDS core camera PRIVATE_LIBRARIES ZLIB::ZLIB
                  PUBLIC_HEADERS FrameSource.h CameraFrameSource.h GroundTruth.h CsvColumns.h)
