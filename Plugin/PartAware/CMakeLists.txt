# No sources of its own: the plugin is the module PartAware::Filters plus the XML of ../xmls.
paraview_add_plugin(PartAware
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES PartAware::Filters
  SERVER_MANAGER_XML ${PARTAWARE_PLUGIN_XMLS}
  XML_DOCUMENTATION OFF)
