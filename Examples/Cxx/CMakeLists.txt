# C++ examples: a pipeline of PartAware filters, and the core driven without VTK.
add_executable(FilterPipeline FilterPipeline.cxx)
target_link_libraries(FilterPipeline PRIVATE PartAware::Filters VTK::IOXML)
vtk_module_autoinit(TARGETS FilterPipeline MODULES PartAware::Filters)
add_executable(CoreOnlyDistance CoreOnlyDistance.cpp)
target_link_libraries(CoreOnlyDistance PRIVATE partaware_core)
if(PARTAWARE_BUILD_TESTING)
  add_test(NAME Examples.FilterPipeline
    COMMAND FilterPipeline ${PROJECT_SOURCE_DIR}/Data/t_shape.off
      ${CMAKE_CURRENT_BINARY_DIR}/t_shape_pipeline.vtp 2)
  set_tests_properties(Examples.FilterPipeline PROPERTIES PASS_REGULAR_EXPRESSION "parts: 2")
  if(embree_FOUND)
    add_test(NAME Examples.CoreOnlyDistance
      COMMAND CoreOnlyDistance ${PROJECT_SOURCE_DIR}/Data/snake.off 0)
    set_tests_properties(Examples.CoreOnlyDistance PROPERTIES
      PASS_REGULAR_EXPRESSION "faces 4512, dual edges 6768")
  endif()
endif()

# The paper's figures (Figs. 1, 3, 6, 7, 9) as PNG files: `./dev.sh figures`. Renders with the
# tool's picture code (Tools/PartAwareRender.h). Its test: Testing/Python (Examples.PaperFigures).
add_executable(PaperFigures PaperFigures.cxx)
target_link_libraries(PaperFigures PRIVATE partaware_tool_support VTK::FiltersCore)
vtk_module_autoinit(TARGETS PaperFigures
  MODULES PartAware::Filters VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
