# dem/ holds two targets: the geometry of spheres and clumps, and (later) the DEM engine.
add_subdirectory(geometry)
