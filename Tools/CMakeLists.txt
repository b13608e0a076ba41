# The `partaware` command-line tool (build/bin/partaware) and its support library, which the
# examples and tests also use (option tables, mesh I/O by extension, off-screen pictures). It
# includes installed headers of PartAware::Filters, ::Core and ::Evaluation only.
add_library(partaware_tool_support STATIC
  PartAwareOptions.cxx
  PartAwareIO.cxx
  PartAwareRender.cxx
  PartAwarePipeline.cxx
  PartAwareCommands.cxx
  PartAwareCommandsRender.cxx
  PartAwareCommandsSegment.cxx
  PartAwareCommandsSample.cxx
  PartAwareCommandsRetrieve.cxx
  PartAwareCommandsRegister.cxx)
target_include_directories(partaware_tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(partaware_tool_support PRIVATE PARTAWARE_VERSION="${PROJECT_VERSION}")
target_link_libraries(partaware_tool_support PUBLIC
  PartAware::Filters PartAware::Core PartAware::Evaluation
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  VTK::IOCore VTK::IOLegacy VTK::IOXML VTK::IOPLY VTK::IOGeometry VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingAnnotation
  VTK::RenderingFreeType)
# dlopen of libX11 for the X server check before rendering (PartAwareRender.cxx)
target_link_libraries(partaware_tool_support PRIVATE ${CMAKE_DL_LIBS})

add_executable(partaware partaware.cxx)
target_link_libraries(partaware PRIVATE partaware_tool_support)
vtk_module_autoinit(TARGETS partaware partaware_tool_support
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS partaware RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
