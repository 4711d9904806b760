# GoogleTest suites, one executable per module, registered with ctest.
# Real datasets are read from ../shared/data (PVR_DATA_DIR overrides it).
include(GoogleTest)

set(PVR_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Directory of the shared real datasets")

# pvr_test(NAME SOURCES...): a GoogleTest executable linking libpvr. Its code
# is compiled once, as NAME_objects (where compile settings go): the sanitized
# copy of the unit tests below links the same objects against libpvr_sanitized.
function(pvr_test name)
  add_library(${name}_objects OBJECT ${ARGN})
  target_link_libraries(${name}_objects PRIVATE pvr GTest::gtest)  # their headers and flags
  target_include_directories(${name}_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  # The test code at -O1: a third less to compile, and the time is spent in libpvr (-O3).
  target_compile_options(${name}_objects PRIVATE -O1)
  target_compile_definitions(${name}_objects PRIVATE
    PVR_TEST_DATA_DIR="${PVR_TEST_DATA_DIR}"
    PVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PVR_EXECUTABLE="$<TARGET_FILE:pvr_cli>")
  add_executable(${name} $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name} PRIVATE pvr GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ${PVR_TEST_PROPERTIES})
endfunction()

# Suites that run mpirun with up to 12 oversubscribed ranks: one at a time
# (two such jobs on 2 cores spin against each other and both take longer);
# the other tests run beside them.
function(pvr_mpi_test name)
  set(PVR_TEST_PROPERTIES RESOURCE_LOCK mpirun)
  pvr_test(${name} ${ARGN})
endfunction()

pvr_test(test_optical_model unit/test_optical_model.cpp)
pvr_test(test_transfer_function unit/test_transfer_function.cpp)
pvr_test(test_camera unit/test_camera.cpp)
pvr_test(test_readers unit/test_readers.cpp)
pvr_test(test_vtk_xml unit/test_vtk_xml.cpp)
target_link_libraries(test_vtk_xml_objects PRIVATE ZLIB::ZLIB)  # writes the zlib blocks it reads
target_link_libraries(test_vtk_xml PRIVATE ZLIB::ZLIB)
add_dependencies(test_vtk_xml pvr_cli)
pvr_test(test_supervoxels unit/test_supervoxels.cpp)
pvr_test(test_ray_caster unit/test_ray_caster.cpp)
pvr_test(test_accuracy unit/test_accuracy.cpp)
pvr_test(test_preintegrated unit/test_preintegrated.cpp)
pvr_test(test_voxel_types unit/test_voxel_types.cpp)
pvr_test(test_partition unit/test_partition.cpp)
pvr_test(test_leaf_rendering unit/test_leaf_rendering.cpp)
pvr_test(test_cluster_layout unit/test_cluster_layout.cpp)
pvr_test(test_rle unit/test_rle.cpp)
pvr_test(test_height_field unit/test_height_field.cpp)
target_link_libraries(test_height_field PRIVATE OpenImageIO::OpenImageIO)  # writes the TIFFs it reads
target_link_libraries(test_height_field_objects PRIVATE OpenImageIO::OpenImageIO)
pvr_test(test_tin_checker unit/test_tin_checker.cpp)
pvr_test(test_frame unit/test_frame.cpp)
pvr_test(test_pipeline_messages unit/test_pipeline_messages.cpp)
pvr_test(test_tin_writer unit/test_tin_writer.cpp)
pvr_test(test_greedy_cuts unit/test_greedy_cuts.cpp)
pvr_test(test_tin_decimation unit/test_tin_decimation.cpp)
pvr_test(test_tet_mesh unit/test_tet_mesh.cpp)
pvr_test(test_sweep_degenerate unit/test_sweep_degenerate.cpp)
pvr_test(test_gaussian_integrals unit/test_gaussian_integrals.cpp)
pvr_test(test_stretch_batches unit/test_stretch_batches.cpp)
pvr_test(test_mesh_analytic unit/test_mesh_analytic.cpp)
pvr_test(test_tet_slot_map unit/test_tet_slot_map.cpp)
pvr_test(test_mesh_stencils unit/test_mesh_stencils.cpp)
pvr_test(test_cli cli/test_cli.cpp)
add_dependencies(test_cli pvr_cli)

# The MPI pipeline, run through mpirun with oversubscribed ranks.
pvr_mpi_test(test_pipeline pipeline/test_pipeline.cpp)
add_dependencies(test_pipeline pvr_cli)
target_include_directories(test_pipeline_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
add_executable(reconfigure_session pipeline/reconfigure_session.cpp)
target_link_libraries(reconfigure_session PRIVATE pvr)
add_dependencies(test_pipeline reconfigure_session)
target_compile_definitions(test_pipeline_objects PRIVATE RECONFIGURE_SESSION="$<TARGET_FILE:reconfigure_session>")
pvr_mpi_test(test_mesh_pipeline pipeline/test_mesh_pipeline.cpp)
add_dependencies(test_mesh_pipeline pvr_cli)
target_include_directories(test_mesh_pipeline_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
pvr_mpi_test(test_vtk_xml_pipeline pipeline/test_vtk_xml_pipeline.cpp)
add_dependencies(test_vtk_xml_pipeline pvr_cli)
target_include_directories(test_vtk_xml_pipeline_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
target_link_libraries(test_vtk_xml_pipeline_objects PRIVATE ZLIB::ZLIB)
target_link_libraries(test_vtk_xml_pipeline PRIVATE ZLIB::ZLIB)

# pvrd against broken and hostile clients.
pvr_test(test_pvrd net/test_pvrd.cpp)
add_dependencies(test_pvrd pvrd)
target_compile_definitions(test_pvrd_objects PRIVATE PVRD_EXECUTABLE="$<TARGET_FILE:pvrd>")

# The frame parser under libFuzzer (clang), for a bounded time from a seed corpus.
find_program(PVR_CLANGXX NAMES clang++ clang++-14)
if(NOT PVR_CLANGXX)
  pvr_missing("clang++ (for the libFuzzer target)" "clang and libclang-rt-14-dev")
endif()
# pvr_clang_fuzzer(TARGET OUTPUT SOURCES... [LIBS flags...]): each source compiled
# apart (so ninja builds them side by side, and a change recompiles one), then
# linked with libFuzzer; ASan + UBSan throughout.
function(pvr_clang_fuzzer target output)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  set(flags -std=c++20 -O1 -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/include
            ${OIIO_CFLAGS})
  set(objects)
  foreach(source ${F_SOURCES})
    file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${source})
    string(REPLACE "/" "_" name ${name})
    set(object ${CMAKE_CURRENT_BINARY_DIR}/${target}_objects/${name}.o)
    add_custom_command(OUTPUT ${object}
      COMMAND ${PVR_CLANGXX} ${flags} -fsanitize=fuzzer-no-link -MD -MF ${object}.d -c ${source} -o ${object}
      DEPENDS ${source} DEPFILE ${object}.d
      COMMENT "clang (fuzzer) ${name}")
    list(APPEND objects ${object})
  endforeach()
  add_custom_command(OUTPUT ${output}
    COMMAND ${PVR_CLANGXX} -fsanitize=fuzzer,address,undefined ${objects} ${F_LIBS} -o ${output}
    DEPENDS ${objects}
    COMMENT "Linking the libFuzzer target ${target}")
  add_custom_target(${target} ALL DEPENDS ${output})
endfunction()

set(fuzzer ${PROJECT_BINARY_DIR}/bin/pvr-frame-fuzzer)
set(frame_fuzz_sources ${PROJECT_SOURCE_DIR}/tests/fuzz/frame_fuzzer.cpp)
foreach(source net/frame.cpp net/payload.cpp net/messages.cpp core/rle.cpp core/error.cpp)
  list(APPEND frame_fuzz_sources ${PROJECT_SOURCE_DIR}/src/${source})
endforeach()
pvr_clang_fuzzer(pvr_frame_fuzzer ${fuzzer} SOURCES ${frame_fuzz_sources})
add_executable(make_fuzz_seeds fuzz/make_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE pvr)
set(fuzz_dir ${PROJECT_BINARY_DIR}/fuzz)
add_test(NAME fuzz_seeds COMMAND ${CMAKE_COMMAND} -E env sh -c
  "rm -rf ${fuzz_dir} && $<TARGET_FILE:make_fuzz_seeds> ${fuzz_dir}/seeds && mkdir -p ${fuzz_dir}/found")
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_corpus)
# The fuzzers in ctest start from one seed and run a fixed number of inputs
# (about 20 s each on the 2-core machine), so CI's run is close to this one's;
# not the same, as threads and allocations vary. Fresh seeds, longer runs:
# scripts/fuzz.sh.
add_test(NAME fuzz_frame_parser COMMAND ${fuzzer} -seed=1 -runs=300000 -timeout=10 -rss_limit_mb=2048
  -print_final_stats=1 ${fuzz_dir}/found ${fuzz_dir}/seeds)
set_tests_properties(fuzz_frame_parser PROPERTIES FIXTURES_REQUIRED fuzz_corpus TIMEOUT 300)

# Every reader family under libFuzzer (tests/fuzz/readers_fuzzer.cpp: the first
# byte picks the family), seeded with small files of each (make_reader_seeds.sh).
set(readers_fuzz_sources ${PROJECT_SOURCE_DIR}/tests/fuzz/readers_fuzzer.cpp)
foreach(source core/volume.cpp core/memory_limit.cpp core/error.cpp core/strings.cpp core/number_parsing.cpp core/transfer_function.cpp
               io/binary_data.cpp io/header_lines.cpp io/scalar_type_names.cpp io/slc_reader.cpp io/nrrd_reader.cpp
               io/metaimage_reader.cpp io/vtk_reader.cpp io/procedural_volume.cpp io/read_volume.cpp io/height_field.cpp
               io/procedural_height_field.cpp io/base64.cpp io/vtk_xml_file.cpp io/vtk_xml_image.cpp
               irregular/mesh_readers.cpp irregular/cell_splitting.cpp irregular/tet_mesh.cpp irregular/vertex_star.cpp irregular/plot3d_reader.cpp
               irregular/vtk_xml_mesh.cpp tin/tin_features.cpp io/oiio_loader.cpp)
  list(APPEND readers_fuzz_sources ${PROJECT_SOURCE_DIR}/src/${source})
endforeach()
set(readers_fuzzer ${PROJECT_BINARY_DIR}/bin/pvr-readers-fuzzer)
pvr_clang_fuzzer(pvr_readers_fuzzer ${readers_fuzzer} SOURCES ${readers_fuzz_sources}
  LIBS -lpugixml -lz -ldl)
add_dependencies(pvr_readers_fuzzer pvr_oiio)
set(readers_fuzz_dir ${PROJECT_BINARY_DIR}/fuzz-readers)
add_test(NAME fuzz_reader_seeds COMMAND ${CMAKE_COMMAND} -E env sh -c
  "rm -rf ${readers_fuzz_dir} && mkdir -p ${readers_fuzz_dir}/found && ${PROJECT_SOURCE_DIR}/tests/fuzz/make_reader_seeds.sh ${PROJECT_SOURCE_DIR} ${PVR_TEST_DATA_DIR} ${readers_fuzz_dir}/seeds")
set_tests_properties(fuzz_reader_seeds PROPERTIES FIXTURES_SETUP readers_corpus)
add_test(NAME fuzz_readers COMMAND ${readers_fuzzer} -seed=1 -runs=30000 -timeout=10 -rss_limit_mb=2048 -max_len=65536
  -print_final_stats=1 ${readers_fuzz_dir}/found ${readers_fuzz_dir}/seeds)
set_tests_properties(fuzz_readers PROPERTIES FIXTURES_REQUIRED readers_corpus TIMEOUT 300)

# pvrsh: tcltest files, each its own ctest; a private pvrd per file.
set(pvrsh_test_env PVRSH_LIBDIR=${PROJECT_BINARY_DIR}/lib PVR_BIN_DIR=${PROJECT_BINARY_DIR}/bin
  PVR_TEST_DATA_DIR=${PVR_TEST_DATA_DIR} PVR_SOURCE_DIR=${PROJECT_SOURCE_DIR})
foreach(t arguments session faults tin)
  add_test(NAME pvrsh.${t} COMMAND tclsh8.6 ${PROJECT_SOURCE_DIR}/pvrsh/tests/${t}.test)
  set_tests_properties(pvrsh.${t} PROPERTIES ENVIRONMENT "${pvrsh_test_env}" TIMEOUT 600)
  if(t STREQUAL "session" OR t STREQUAL "tin")
    set_tests_properties(pvrsh.${t} PROPERTIES RESOURCE_LOCK mpirun)  # pvrd starts mpirun jobs
  endif()
endforeach()
# The long ones first (a clean clone has no timings for ctest to order by): the
# soak alone takes two minutes and would otherwise run last, by itself.
set_tests_properties(pvrsh.faults PROPERTIES COST 10000)
add_test(NAME pvrsh.gui COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" wish8.6 ${PROJECT_SOURCE_DIR}/pvrsh/tests/gui.test)
set_tests_properties(pvrsh.gui PROPERTIES ENVIRONMENT "${pvrsh_test_env}" TIMEOUT 600)
pvr_test(test_sweep_caster unit/test_sweep_caster.cpp)
pvr_test(test_crash_regressions unit/test_crash_regressions.cpp)
pvr_test(test_module_order unit/test_module_order.cpp)
pvr_test(test_binary_swap unit/test_binary_swap.cpp)

# The data modules' unit tests once more, against libpvr_sanitized (ASan + UBSan,
# src/CMakeLists.txt), as one executable; each test is a ctest named asan.SUITE.NAME.
# The test code itself is not instrumented (it is not what is under test): the
# objects are the plain tests' own, compiled once. Leaks are reported too:
# these tests start no MPI and no Tcl.
if(TARGET pvr_sanitized)
  set(sanitized_unit_tests accuracy camera crash_regressions gaussian_integrals greedy_cuts height_field
      leaf_rendering mesh_analytic optical_model partition preintegrated ray_caster readers rle stretch_batches supervoxels sweep_caster
      sweep_degenerate tet_mesh tet_slot_map tin_checker tin_decimation tin_writer transfer_function voxel_types vtk_xml)
  list(TRANSFORM sanitized_unit_tests REPLACE "(.+)" "$<TARGET_OBJECTS:test_\\1_objects>")
  add_executable(test_sanitized_units ${sanitized_unit_tests})
  target_link_libraries(test_sanitized_units PRIVATE pvr_sanitized GTest::gtest_main OpenImageIO::OpenImageIO ZLIB::ZLIB)
  add_dependencies(test_sanitized_units pvr_cli)
  gtest_discover_tests(test_sanitized_units TEST_PREFIX "asan." DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
