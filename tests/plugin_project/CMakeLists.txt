# SPDX-License-Identifier: BSD-3-Clause
# An outside author's plugin project: built against an installed neuraltailor.
cmake_minimum_required(VERSION 3.18)
project(my_stages CXX)
find_package(neuraltailor REQUIRED)
neuraltailor_add_stage_plugin(scale_truth SOURCES scale_truth.cpp)
