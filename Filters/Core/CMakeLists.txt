# partaware_core: the VTK-free algorithm library (namespace partaware).
# Links Eigen, Boost.Graph, OpenMP and (optionally) Embree — never VTK.
# Can be configured on its own (cmake -S Filters/Core -B build-core) to build and test the core
# without VTK; the top-level project adds it with add_subdirectory().
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(PartAwareCore LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Boost 1.70 REQUIRED)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  option(PARTAWARE_USE_EMBREE "Use Embree 3 for ray casting when it is found" ON)
  if(PARTAWARE_USE_EMBREE)
    find_package(embree 3 QUIET)
  endif()
  set(_partaware_core_standalone ON)
endif()

set(PARTAWARE_CORE_SOURCES
  SegmentationEvaluation.cpp
  SegIO.cpp
  Mesh.cpp
  DualGraph.cpp
  ShortestPaths.cpp
  RayCaster.cpp
  RayCasterInternal.h # private: not installed
  RayLoops.cpp
  RayLoops.h # private: not installed
  SegmentationPostProcessing.cpp
  SpectralSegmentation.cpp
  FuzzySegmentation.cpp
  OffIO.cpp
  MeshCheck.cpp
  PartAwareMetric.cpp
  ReferencePoints.cpp
  VolumetricShapeImage.cpp
  VsiWeights.cpp
  FarthestPointSampling.cpp
  SampleTessellation.cpp
  SamplingEvaluation.cpp
  ShapeDistribution.cpp
  VertexGraph.cpp
  SpectralRegistration.cpp
  Parallel.h # private: not installed
)
set(PARTAWARE_CORE_HEADERS
  SegmentationEvaluation.h
  SegIO.h
  Mesh.h
  Progress.h
  DualGraph.h
  ShortestPaths.h
  RayCaster.h
  SegmentationPostProcessing.h
  SpectralSegmentation.h
  FuzzySegmentation.h
  OffIO.h
  MeshCheck.h
  PartAwareMetric.h
  ReferencePoints.h
  VolumetricShapeImage.h
  VsiWeights.h
  FarthestPointSampling.h
  SampleTessellation.h
  SamplingEvaluation.h
  ShapeDistribution.h
  KdTree.h
  VertexGraph.h
  SpectralRegistration.h
)

include(GNUInstallDirs)
add_library(partaware_core STATIC ${PARTAWARE_CORE_SOURCES} ${PARTAWARE_CORE_HEADERS})
add_library(PartAware::Core ALIAS partaware_core)
set_target_properties(partaware_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Core)
target_include_directories(partaware_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/PartAware/Core>)
target_compile_features(partaware_core PUBLIC cxx_std_17)
target_link_libraries(partaware_core PUBLIC Eigen3::Eigen Boost::boost OpenMP::OpenMP_CXX)
if(embree_FOUND)
  target_link_libraries(partaware_core PRIVATE embree)
  target_compile_definitions(partaware_core PRIVATE PARTAWARE_HAS_EMBREE=1)
  message(STATUS "PartAware: ray casting with Embree ${embree_VERSION}")
else()
  message(STATUS "PartAware: Embree not found, only the VTK ray-casting backend is available")
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(partaware_core PRIVATE -Wall -Wextra)
endif()

if(NOT _partaware_core_standalone)
  list(TRANSFORM PARTAWARE_CORE_HEADERS PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/"
    OUTPUT_VARIABLE _partaware_core_headers)
  set(PARTAWARE_CORE_PUBLIC_HEADERS ${_partaware_core_headers} PARENT_SCOPE)
endif()

if(_partaware_core_standalone)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Cxx/Core
    ${CMAKE_CURRENT_BINARY_DIR}/Testing/Core)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Benchmark
    ${CMAKE_CURRENT_BINARY_DIR}/Testing/Benchmark)
endif()
