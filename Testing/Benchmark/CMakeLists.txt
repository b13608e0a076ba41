# Benchmarks: programs that print tables (never run by ctest). Core-only by default; when the
# VTK module target PartAware::Filters exists, BenchRayCasting also times the VTK backend.
# They link PartAware::Core, and the private headers of a module (its constants and the
# alternatives only benchmarks vary) through partaware_core_<module>_private.
add_executable(BenchRayCasting BenchRayCasting.cpp)
target_link_libraries(BenchRayCasting PRIVATE partaware_core partaware_core_rays_private
  partaware_core_metric_private)
if(TARGET PartAware::Filters)
  target_link_libraries(BenchRayCasting PRIVATE PartAware::Filters)
  target_compile_definitions(BenchRayCasting PRIVATE PARTAWARE_BENCH_WITH_VTK=1)
endif()

# Reference points + VSIs: the ray-loop modes side by side against bare Embree, ray-count
# sensitivity, part-boundary contrast.
# With Embree, partaware_core_rays_private brings it and EmbreeApi.h.
add_executable(BenchMetric BenchMetric.cpp)
target_link_libraries(BenchMetric PRIVATE partaware_core partaware_core_rays_private
  partaware_core_metric_private)
if(embree_FOUND)
  target_compile_definitions(BenchMetric PRIVATE PARTAWARE_BENCH_WITH_EMBREE=1)
endif()

# Segmentation scored on the Princeton Segmentation Benchmark subset.
add_executable(BenchSegmentation BenchSegmentation.cpp)
target_link_libraries(BenchSegmentation PRIVATE partaware_core partaware_evaluation
  partaware_core_metric_private partaware_core_segmentation_private)

# PartAware's SDF against CGAL's sdf_values, and CGAL's SDF segmentation scored on the PSB
# subset, when CGAL is installed (libcgal-dev).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(BenchShapeDiameter BenchShapeDiameter.cpp)
  target_link_libraries(BenchShapeDiameter PRIVATE partaware_core partaware_evaluation CGAL::CGAL)
endif()

# Part-aware against geodesic max-min sampling near part boundaries.
add_executable(BenchSampling BenchSampling.cpp)
target_link_libraries(BenchSampling PRIVATE partaware_core partaware_evaluation
  partaware_core_metric_private)
# Shape retrieval by shape distributions on the PSB subset (paper §5.4).
add_executable(BenchRetrieval BenchRetrieval.cpp)
target_link_libraries(BenchRetrieval PRIVATE partaware_core partaware_core_metric_private
  partaware_core_retrieval_private)
# Spectral registration on PSB humans with known correspondences.
add_executable(BenchRegistration BenchRegistration.cpp)
target_link_libraries(BenchRegistration PRIVATE partaware_core)
# The segmentation's boundary-score stage on cached intermediates: variant grids, split-half
# tables, the automatic k's histogram (docs/results-segmentation.md).
add_executable(BenchSegmentationCuts BenchSegmentationCuts.cpp)
target_link_libraries(BenchSegmentationCuts PRIVATE partaware_core partaware_evaluation
  partaware_core_segmentation_private)

# The diffusion distance: spectrum, time, and the truncation of its series (docs/results-metric.md).
add_executable(BenchDiffusion BenchDiffusion.cpp)
target_link_libraries(BenchDiffusion PRIVATE partaware_core)
