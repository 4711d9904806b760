# GoogleTest suites, one executable per module, registered with ctest.
# Real datasets are read from ../shared/data (PVR_DATA_DIR overrides it).
include(GoogleTest)

set(PVR_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Directory of the shared real datasets")

function(pvr_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pvr GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    PVR_TEST_DATA_DIR="${PVR_TEST_DATA_DIR}"
    PVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PVR_EXECUTABLE="$<TARGET_FILE:pvr_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

pvr_test(test_optical_model unit/test_optical_model.cpp)
pvr_test(test_transfer_function unit/test_transfer_function.cpp)
pvr_test(test_camera unit/test_camera.cpp)
pvr_test(test_readers unit/test_readers.cpp)
pvr_test(test_supervoxels unit/test_supervoxels.cpp)
pvr_test(test_ray_caster unit/test_ray_caster.cpp)
pvr_test(test_accuracy unit/test_accuracy.cpp)
pvr_test(test_partition unit/test_partition.cpp)
pvr_test(test_leaf_rendering unit/test_leaf_rendering.cpp)
pvr_test(test_cluster_layout unit/test_cluster_layout.cpp)
pvr_test(test_rle unit/test_rle.cpp)
pvr_test(test_height_field unit/test_height_field.cpp)
pvr_test(test_tin_checker unit/test_tin_checker.cpp)
pvr_test(test_frame unit/test_frame.cpp)
pvr_test(test_tin_writer unit/test_tin_writer.cpp)
pvr_test(test_greedy_cuts unit/test_greedy_cuts.cpp)
pvr_test(test_cli cli/test_cli.cpp)
add_dependencies(test_cli pvr_cli)

# The MPI pipeline, run through mpirun with oversubscribed ranks.
pvr_test(test_pipeline pipeline/test_pipeline.cpp)
add_dependencies(test_pipeline pvr_cli)
target_include_directories(test_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
add_executable(reconfigure_session pipeline/reconfigure_session.cpp)
target_link_libraries(reconfigure_session PRIVATE pvr)
add_dependencies(test_pipeline reconfigure_session)
target_compile_definitions(test_pipeline PRIVATE RECONFIGURE_SESSION="$<TARGET_FILE:reconfigure_session>")
