# SPDX-License-Identifier: MIT
target_sources(chutewear PRIVATE triangle_fields.cpp worn_surface.cpp)
