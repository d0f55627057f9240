# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DVSERVO=<vservo binary> -DEXPECTED=<project version> -P CheckVersionOutput.cmake
#
# `vservo --version` prints "vservo <project(VERSION)>" and exits 0; `vservo --help` lists it.
cmake_minimum_required(VERSION 3.22)
execute_process(COMMAND ${VSERVO} --version RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out STREQUAL "vservo ${EXPECTED}\n")
  message(FATAL_ERROR "vservo --version: exit ${status}, printed '${out}${err}'; expected 'vservo ${EXPECTED}'")
endif()
execute_process(COMMAND ${VSERVO} --help RESULT_VARIABLE status OUTPUT_VARIABLE out)
if(NOT status EQUAL 0 OR NOT out MATCHES "vservo --version")
  message(FATAL_ERROR "vservo --help (exit ${status}) does not list --version:\n${out}")
endif()
message(STATUS "vservo --version: vservo ${EXPECTED}")
