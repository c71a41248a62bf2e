# SPDX-License-Identifier: BSD-3-Clause
"""MRNav's version: the one place it is written. CMakeLists.txt reads it for the project (and so the
plugin), and the study writes it into study.json and its output marker."""
VERSION = "0.2.0"
