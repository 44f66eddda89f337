# dem/ holds two targets: the geometry of spheres and clumps, and the DEM engine.
add_subdirectory(geometry)
add_subdirectory(engine)
