include(GoogleTest)

# clumpflow_add_gtest(NAME LABEL SOURCES... LIBS...): one GoogleTest executable whose tests carry LABEL.
function(clumpflow_add_gtest name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main clumpflow::options)
  target_compile_definitions(${name} PRIVATE
    CLUMPFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CLUMPFLOW_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(integration)
  add_subdirectory(validation)
endif()
