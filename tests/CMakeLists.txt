# GoogleTest suites, one executable per module of src/, registered with ctest.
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

# The unit tests mirror src/: tests/MODULE/ holds the tests of src/MODULE/, built
# into one executable test_MODULE (each case a ctest of its own: Suite.Case).
function(pvr_module_test module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  pvr_test(test_${module} ${sources})
endfunction()

pvr_module_test(core)
pvr_module_test(io)
target_link_libraries(test_io_objects PRIVATE ZLIB::ZLIB OpenImageIO::OpenImageIO)  # writes the zlib blocks and TIFFs it reads
target_link_libraries(test_io PRIVATE ZLIB::ZLIB OpenImageIO::OpenImageIO)
add_dependencies(test_io pvr_cli)
pvr_module_test(regular)
pvr_module_test(irregular)
pvr_module_test(tin)
pvr_module_test(net)
pvr_module_test(scenes)
pvr_test(test_module_order test_module_order.cpp)  # src/modules.txt: the order of all of them
# Every C++ source as .clang-format has it.
add_test(NAME clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
pvr_module_test(commands)
add_dependencies(test_commands pvr_cli)

# The pipeline's units; then the MPI pipeline itself, run through mpirun with
# oversubscribed ranks (tests/pipeline/mpi/: one executable each, one at a time).
pvr_module_test(pipeline)
pvr_mpi_test(test_pipeline_mpi pipeline/mpi/test_pipeline.cpp)
add_dependencies(test_pipeline_mpi pvr_cli)
add_executable(reconfigure_session pipeline/mpi/reconfigure_session.cpp)
target_link_libraries(reconfigure_session PRIVATE pvr)
add_dependencies(test_pipeline_mpi reconfigure_session)
target_compile_definitions(test_pipeline_mpi_objects PRIVATE RECONFIGURE_SESSION="$<TARGET_FILE:reconfigure_session>")
pvr_mpi_test(test_mesh_pipeline_mpi pipeline/mpi/test_mesh_pipeline.cpp)
add_dependencies(test_mesh_pipeline_mpi pvr_cli)
pvr_mpi_test(test_vtk_xml_pipeline_mpi pipeline/mpi/test_vtk_xml_pipeline.cpp)
add_dependencies(test_vtk_xml_pipeline_mpi pvr_cli)
target_link_libraries(test_vtk_xml_pipeline_mpi_objects PRIVATE ZLIB::ZLIB)
target_link_libraries(test_vtk_xml_pipeline_mpi PRIVATE ZLIB::ZLIB)
pvr_mpi_test(test_time_series_pipeline_mpi pipeline/mpi/test_time_series_pipeline.cpp)
add_dependencies(test_time_series_pipeline_mpi pvr_cli)
foreach(t test_pipeline_mpi test_mesh_pipeline_mpi test_vtk_xml_pipeline_mpi test_time_series_pipeline_mpi)
  target_include_directories(${t}_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/mpi)
endforeach()

# The sessions: their settings, and pvrd against broken and hostile clients.
pvr_module_test(session)
add_dependencies(test_session pvrd)
target_compile_definitions(test_session_objects PRIVATE PVRD_EXECUTABLE="$<TARGET_FILE:pvrd>")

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
            ${OIIO_CFLAGS} ${PVR_HDF5_CFLAGS})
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
               core/knob_table.cpp
               io/binary_data.cpp io/header_lines.cpp io/scalar_type_names.cpp io/slc_reader.cpp io/nrrd_reader.cpp
               io/metaimage_reader.cpp io/vtk_reader.cpp io/procedural_volume.cpp io/read_volume.cpp io/height_field.cpp
               io/esri_ascii_reader.cpp io/usgs_dem_reader.cpp io/raw_dem_reader.cpp io/srtm_hgt_reader.cpp io/geotiff_reader.cpp
               io/procedural_height_field.cpp io/base64.cpp io/vtk_xml_file.cpp io/vtk_xml_image.cpp
               io/text_tokens.cpp irregular/mesh/tet_file_reader.cpp irregular/mesh/tetgen_reader.cpp
               irregular/mesh/vtk_unstructured_reader.cpp
               irregular/mesh/mesh_readers.cpp irregular/mesh/cell_splitting.cpp irregular/mesh/tet_mesh.cpp irregular/mesh/vertex_star.cpp irregular/mesh/plot3d_reader.cpp
               irregular/mesh/vtk_xml_mesh.cpp tin/tin_features.cpp io/oiio_loader.cpp
               io/time_series.cpp core/time_selection.cpp core/frame_path.cpp io/xdmf_file.cpp irregular/mesh/xdmf_mesh.cpp)
  list(APPEND readers_fuzz_sources ${PROJECT_SOURCE_DIR}/src/${source})
endforeach()
set(readers_fuzzer ${PROJECT_BINARY_DIR}/bin/pvr-readers-fuzzer)
pvr_clang_fuzzer(pvr_readers_fuzzer ${readers_fuzzer} SOURCES ${readers_fuzz_sources}
  LIBS -lpugixml -lz -ldl ${PVR_HDF5_LDFLAGS})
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

# The data modules' unit tests once more, against libpvr_sanitized (ASan + UBSan,
# src/CMakeLists.txt), as one executable; each test is a ctest named asan.SUITE.NAME.
# The test code itself is not instrumented (it is not what is under test): the
# objects are the plain tests' own, compiled once. Leaks are reported too:
# these tests start no MPI and no Tcl.
if(TARGET pvr_sanitized)
  set(sanitized_unit_tests core io regular irregular tin)
  list(TRANSFORM sanitized_unit_tests REPLACE "(.+)" "$<TARGET_OBJECTS:test_\\1_objects>")
  add_executable(test_sanitized_units ${sanitized_unit_tests})
  target_link_libraries(test_sanitized_units PRIVATE pvr_sanitized GTest::gtest_main OpenImageIO::OpenImageIO ZLIB::ZLIB)
  add_dependencies(test_sanitized_units pvr_cli)
  gtest_discover_tests(test_sanitized_units TEST_PREFIX "asan." DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
