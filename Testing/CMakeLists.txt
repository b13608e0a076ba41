# All tests run through ctest: GoogleTest units of the core (Cxx/Core), GoogleTest tests of the
# VTK filters (Cxx), Python pipelines (Python), the command-line tool's behaviour (Tool), and the
# ParaView plugin and the files ParaView opens (ParaView).
include(GoogleTest)
find_package(GTest REQUIRED)
# (the default in its own variable: a normal PARTAWARE_PSB_DIR would hide a -D value)
get_filename_component(_partaware_default_psb "${PROJECT_SOURCE_DIR}/../shared/psb" ABSOLUTE)
set(PARTAWARE_PSB_DIR "${_partaware_default_psb}" CACHE PATH
  "Princeton Segmentation Benchmark subset (tests that need it skip when it is absent)")
set(PARTAWARE_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(PARTAWARE_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")

add_subdirectory(Cxx/Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Tool)
add_subdirectory(ParaView)

# cmake --install gives a package that find_package(PartAware) and Python find, and that brings
# the VTK it was built against.
add_test(NAME Install.DownstreamProject
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Install/run_install_test.sh ${CMAKE_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${VTK_DIR})
set_tests_properties(Install.DownstreamProject PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
