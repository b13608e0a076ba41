# The VTK module PartAware::Filters: thin vtkPolyDataAlgorithm subclasses over partaware_core.
set(classes
  vtkPartAwareOFFReader
  vtkPartAwareMetricFilter
  vtkPartAwareReferencePoints
  vtkPartAwareVolumetricShapeImage
  vtkPartAwareDistance
  vtkPartAwareSegmentation
  vtkPartAwareSampling
  vtkPartAwareSampleTessellation
  vtkPartAwareShapeDistribution
  vtkPartAwareRegistration
)
set(private_sources
  PartAwareMeshAdapter.cxx
  PartAwareGraphCache.cxx
  PartAwareRayCasterFactory.cxx
  PartAwareLocatorRayCaster.cxx
)
set(private_headers
  PartAwareMeshAdapter.h
  PartAwareGraphCache.h
  PartAwareRayCasterFactory.h
  PartAwareLocatorRayCaster.h
)
vtk_module_add_module(PartAware::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(PartAware::Filters PRIVATE partaware_core)
