# The ParaView plugin "PartAware", built with -DPARTAWARE_BUILD_PARAVIEW_PLUGIN=ON against
# ParaView's own VTK: the module PartAware::Filters that the main project builds, client-server
# wrapped by paraview_add_plugin, plus the server-manager XML in xmls/, written by hand, one file
# per filter (TTK's layout; Testing/ParaView/TestPluginXML.py checks every property against the
# C++ class).
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/PartAware/paraview.plugin"
  PROVIDES_PLUGINS partaware_plugins
  REQUIRES_MODULES partaware_plugin_modules
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
foreach(module IN LISTS partaware_plugin_modules)
  if(NOT TARGET "${module}")
    message(FATAL_ERROR "The ParaView plugin needs the module ${module}")
  endif()
endforeach()

file(GLOB PARTAWARE_PLUGIN_XMLS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/xmls/*.xml")
paraview_plugin_build(
  PLUGINS ${partaware_plugins}
  TARGET PartAwareParaViewPlugins
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_FILE_NAME "partaware.plugins.xml"
  INSTALL_HEADERS OFF
  DISABLE_XML_DOCUMENTATION ON)
