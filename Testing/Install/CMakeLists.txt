# A downstream project: find_package(PartAware) from an installed tree, link the filters and the
# core, run a tiny pipeline. Built and run by the ctest test Install.DownstreamProject, which
# reads found.txt: the VTK and the Python package folder that find_package(PartAware) gave.
cmake_minimum_required(VERSION 3.16)
project(PartAwareDownstream LANGUAGES C CXX)
find_package(PartAware REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources)
file(WRITE "${CMAKE_BINARY_DIR}/found.txt" "${VTK_DIR}\n${PartAware_PYTHON_PACKAGE_DIR}\n")
add_executable(downstream downstream.cxx)
target_link_libraries(downstream PRIVATE PartAware::Filters PartAware::Core VTK::FiltersSources)
vtk_module_autoinit(TARGETS downstream MODULES PartAware::Filters)
