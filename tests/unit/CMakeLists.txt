add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(shapes)
add_subdirectory(drag)
