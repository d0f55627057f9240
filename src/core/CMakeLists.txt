# SPDX-License-Identifier: GPL-2.0-or-later
# What every other module builds on, and nothing of visual servoing: plain decimal numbers, text
# and YAML input, the numbers result files write, parameter files, image input, statistics, enum
# names, valid ranges.
vservo_add_module(core LAYER 0
                  PUBLIC_HEADERS ParameterFile.h TextInput.h YamlFile.h ValidRange.h ImageInput.h Homography.h)
