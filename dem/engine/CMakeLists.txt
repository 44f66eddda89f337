# SPDX-License-Identifier: BSD-3-Clause
# The DEM engine (docs/dem.md): rigid multi-sphere clumps from the geometry target, Hertz–Mindlin
# contacts, walls, cell-list neighbours, NO_SQUISH rotation, time-step checks. Serial for now; no PETSc.
add_library(clumpflow_dem_engine
  src/material.cpp
  src/clump_template.cpp
  src/particles.cpp
  src/contact_model.cpp
  src/walls.cpp
  src/mesh_wall.cpp
  src/mesh_wall_tree.cpp
  src/engine_walls.cpp
  src/engine_pairs.cpp
  src/pair_block.cpp
  src/isotropic_rotation.cpp
  src/neighbour_list.cpp
  src/rigid_body.cpp
  src/time_step.cpp
  src/engine.cpp
  src/engine_fluid.cpp
  src/engine_state.cpp
  src/insertion_region.cpp
  src/insertion.cpp
  src/rate_insertion.cpp
)
add_library(clumpflow::dem_engine ALIAS clumpflow_dem_engine)
target_include_directories(clumpflow_dem_engine PUBLIC include)
target_link_libraries(clumpflow_dem_engine PUBLIC clumpflow::geometry clumpflow::core Eigen3::Eigen PRIVATE clumpflow::options fmt::fmt CGAL::CGAL)
# CGAL stays inside src/mesh_wall_tree.cpp; its boost::optional trips -Wmaybe-uninitialized when inlined.
set_source_files_properties(src/mesh_wall_tree.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The SIMD kernels built with CLUMPFLOW_ARCH=x86-64-v4: GCC 12's avx512fintrin.h seeds _mm512_sqrt_pd with a
# self-initialised _mm512_undefined_pd(), which -Wmaybe-uninitialized reports once inlined here.
set_source_files_properties(src/pair_block.cpp src/isotropic_rotation.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
