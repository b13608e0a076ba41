# Python package `partaware`: the wrapped PartAware::Filters module (partaware.PartAwareFilters)
# plus an __init__.py that imports the VTK modules it needs and re-exports the classes, so that
#   from partaware import vtkPartAwareDistance
# works with /usr/bin/python3 (python3-vtk9).
vtk_module_python_default_destination(PARTAWARE_PYTHON_DESTINATION)
set(PARTAWARE_PYTHON_DESTINATION "${PARTAWARE_PYTHON_DESTINATION}" PARENT_SCOPE)

vtk_module_wrap_python(
  MODULES PartAware::Filters
  TARGET PartAware::PythonModules
  PYTHON_PACKAGE partaware
  MODULE_DESTINATION "${PARTAWARE_PYTHON_DESTINATION}"
  CMAKE_DESTINATION "${PARTAWARE_CMAKE_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS OFF
  INSTALL_EXPORT PartAwarePython
  BUILD_STATIC OFF)

set(_init "${CMAKE_BINARY_DIR}/${PARTAWARE_PYTHON_DESTINATION}/partaware/__init__.py")
configure_file(partaware/__init__.py "${_init}" COPYONLY)
install(FILES "${_init}" DESTINATION "${PARTAWARE_PYTHON_DESTINATION}/partaware")
