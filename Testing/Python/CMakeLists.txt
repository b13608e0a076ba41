# Python pipelines, run with the interpreter that sees python3-vtk9 and the build tree's package.
set(PARTAWARE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter for the Python tests")
set(_pythonpath "${CMAKE_BINARY_DIR}/${PARTAWARE_PYTHON_DESTINATION}")
function(partaware_add_python_test name)
  add_test(NAME Python.${name}
    COMMAND ${PARTAWARE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py ${ARGN})
  set_tests_properties(Python.${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${_pythonpath};PARTAWARE_DATA_DIR=${PARTAWARE_DATA_DIR};PARTAWARE_PSB_DIR=${PARTAWARE_PSB_DIR};PARTAWARE_BASELINE_DIR=${PARTAWARE_BASELINE_DIR}"
    SKIP_RETURN_CODE 77)
endfunction()

partaware_add_python_test(TestPythonDistancePipeline)
partaware_add_python_test(TestPythonMeshReader)
# Testing/Benchmark/automatic_k.py on a hand-made grid
partaware_add_python_test(TestAutomaticKScript)

# The examples run as tests (in a scratch folder): their exit codes and outputs are checked.
function(partaware_add_example_test test program)
  add_test(NAME ${test}
    COMMAND ${PARTAWARE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/RunExample.py ${program})
  set_tests_properties(${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${_pythonpath};PARTAWARE_DATA_DIR=${PARTAWARE_DATA_DIR}")
endfunction()
partaware_add_example_test(Python.Example.Distance
  ${PROJECT_SOURCE_DIR}/Examples/Python/part_aware_distance.py)
partaware_add_example_test(Python.Example.Segmentation
  ${PROJECT_SOURCE_DIR}/Examples/Python/part_aware_segmentation.py)
partaware_add_example_test(Python.Example.Sampling
  ${PROJECT_SOURCE_DIR}/Examples/Python/part_aware_sampling.py)
partaware_add_example_test(Examples.FilterPipeline $<TARGET_FILE:FilterPipeline>)
if(embree_FOUND)
  partaware_add_example_test(Examples.CoreOnlyDistance $<TARGET_FILE:CoreOnlyDistance>)
endif()
partaware_add_python_test(TestPythonRendering)

# The paper's figures (Examples/Cxx/PaperFigures, `./dev.sh figures`): a quick run into a scratch
# folder; the PNGs must exist, have the grid's size and show pictures (CheckPaperFigures.py).
add_test(NAME Examples.PaperFigures
  COMMAND ${PARTAWARE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/CheckPaperFigures.py
    $<TARGET_FILE:PaperFigures> ${PARTAWARE_DATA_DIR} ${PARTAWARE_PSB_DIR})
set_tests_properties(Examples.PaperFigures PROPERTIES TIMEOUT 900)
partaware_add_python_test(TestPythonShapeDistribution)
partaware_add_python_test(TestPythonRegistration)
partaware_add_python_test(TestPythonSegmentationSampling)
# partaware.pyvista against the VTK chain and the tool, with its example and the README's block;
# skipped (77) where pyvista is not installed (Debian 12)
partaware_add_python_test(TestPyVista $<TARGET_FILE:partaware>
  ${PROJECT_SOURCE_DIR}/Examples/Python/pyvista_segmentation.py)

# partaware.batch (Dask): TestBatchReference writes the 8-mesh set and the tool's segmentations
# of it (the fixture); the others compare the batch with them. PARTAWARE_TOOL_EXE is the tool the
# tests call themselves; the batch finds it next to the package on its own.
set(_batch_work "${CMAKE_CURRENT_BINARY_DIR}/Batch")
function(partaware_add_batch_test name)
  add_test(NAME Python.${name} COMMAND ${PARTAWARE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(Python.${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${_pythonpath};PARTAWARE_DATA_DIR=${PARTAWARE_DATA_DIR};PARTAWARE_PSB_DIR=${PARTAWARE_PSB_DIR};PARTAWARE_BATCH_WORK=${_batch_work};PARTAWARE_TOOL_EXE=$<TARGET_FILE:partaware>"
    SKIP_RETURN_CODE 77 TIMEOUT 600 ${ARGN})
endfunction()
partaware_add_batch_test(TestBatchReference FIXTURES_SETUP PartAwareBatch)
partaware_add_batch_test(TestBatchWorkerHeap)
partaware_add_batch_test(TestBatchConcurrent)
partaware_add_batch_test(TestBatchScale)
foreach(_t TestBatchLocalCluster TestBatchScheduler TestBatchErrors TestBatchResume
    TestBatchEvaluate TestBatchDescriptors TestBatchCrash TestBatchMessages
    TestBatchNotRegular TestBatchPartsFile)
  partaware_add_batch_test(${_t} FIXTURES_REQUIRED PartAwareBatch)
endforeach()
# the package installed by `cmake --install` into a temporary prefix, run from there
partaware_add_batch_test(TestBatchInstalled FIXTURES_REQUIRED PartAwareBatch)
set_property(TEST Python.TestBatchInstalled APPEND PROPERTY ENVIRONMENT
  "CMAKE_COMMAND=${CMAKE_COMMAND}" "PARTAWARE_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "PARTAWARE_PYTHON_DESTINATION=${PARTAWARE_PYTHON_DESTINATION}")
