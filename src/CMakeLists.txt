# libpvr: every algorithm, in modules that depend downward only, in the order
# modules.txt draws (held by the ModuleOrder test); programs in apps/ are thin.
# The data modules (core io regular irregular tin): readers, casters, Greedy-Cuts.
set(pvr_data_sources
  core/error.cpp
  core/number_parsing.cpp
  core/strings.cpp
  core/memory_limit.cpp
  core/image_size.cpp
  core/rotation.cpp
  core/frame_path.cpp
  core/time_selection.cpp
  core/bsp_tree.cpp
  core/view_order.cpp
  core/volume.cpp
  core/transfer_function.cpp
  core/transfer_table.cpp
  core/camera.cpp
  core/camera_path.cpp
  core/image.cpp
  core/rle.cpp
  core/sub_image.cpp
  core/progress.cpp
  core/gaussian_integrals.cpp
  io/binary_data.cpp
  io/header_lines.cpp
  io/time_series.cpp
  io/series_plan.cpp
  io/scalar_type_names.cpp
  io/slc_reader.cpp
  io/nrrd_reader.cpp
  io/metaimage_reader.cpp
  io/vtk_reader.cpp
  io/procedural_volume.cpp
  io/read_volume.cpp
  io/oiio_loader.cpp
  io/image_io.cpp
  io/height_field.cpp
  io/procedural_height_field.cpp
  io/tin_writer.cpp
  io/height_field_writer.cpp
  io/json_file.cpp
  io/base64.cpp
  io/vtk_xml_file.cpp
  io/vtk_xml_image.cpp
  io/xdmf_file.cpp
  io/frame_sequence.cpp
  tin/tin_checker.cpp
  irregular/mesh/tet_mesh.cpp
  irregular/mesh/vertex_star.cpp
  irregular/mesh/mesh_readers.cpp
  irregular/mesh/cell_splitting.cpp
  irregular/mesh/vtk_xml_mesh.cpp
  irregular/mesh/xdmf_mesh.cpp
  irregular/mesh/plot3d_reader.cpp
  irregular/sweep/mesh_camera.cpp
  irregular/integration/segment_integration.cpp
  irregular/integration/stretch_lanes.cpp
  irregular/sweep/mesh_render_settings.cpp
  irregular/mesh/tet_box_tree.cpp
  irregular/sweep/segment_builder.cpp
  irregular/sweep/band_planner.cpp
  irregular/sweep/active_tets.cpp
  irregular/sweep/slice_sweep.cpp
  irregular/sweep/row_buckets.cpp
  irregular/sweep/sweep_caster.cpp
  irregular/sweep/naive_caster.cpp
  irregular/mesh_render_job.cpp
  irregular/parallel/mesh_partition.cpp
  irregular/parallel/stencils.cpp
  tin/tin_features.cpp
  tin/tin_preview.cpp
  tin/polygon_set.cpp
  tin/domain_polygons.cpp
  tin/vertical_error.cpp
  tin/tin_mesh.cpp
  tin/polygon_triangulation.cpp
  tin/tin_decimation.cpp
  tin/safe_edges.cpp
  tin/greedy_cuts.cpp
  tin/tin_job.cpp
  regular/supervoxel_grid.cpp
  regular/volume_render_settings.cpp
  regular/partition.cpp
  regular/preintegrated_table.cpp
  regular/voxel_quantization.cpp
  regular/ray_caster.cpp
  regular/volume_render_job.cpp
  core/knob_table.cpp
  core/frame_job.cpp
  irregular/mesh/mesh_source.cpp
  tin/tin_knobs.cpp
  tin/tin_simplifiers.cpp
  io/text_tokens.cpp
  irregular/mesh/tet_file_reader.cpp
  irregular/mesh/tetgen_reader.cpp
  irregular/mesh/vtk_unstructured_reader.cpp
  io/esri_ascii_reader.cpp
  io/usgs_dem_reader.cpp
  io/raw_dem_reader.cpp
  io/srtm_hgt_reader.cpp
  io/geotiff_reader.cpp
)
# The running system on top of them: the wire, the MPI pipeline, sessions.
set(pvr_service_sources
  net/frame.cpp
  net/payload.cpp
  net/messages.cpp
  net/socket.cpp
  net/token.cpp
  pipeline/cluster_layout.cpp
  pipeline/pipeline_context.cpp
  pipeline/load_and_scatter.cpp
  pipeline/renderer_role.cpp
  pipeline/compositing_strategy.cpp
  pipeline/tree_compositing.cpp
  pipeline/binary_swap.cpp
  pipeline/scanline_compositing.cpp
  pipeline/collector_role.cpp
  pipeline/actions.cpp
  pipeline/serving_rank.cpp
  pipeline/master.cpp
  pipeline/performance_model.cpp
  pipeline/pipeline_job.cpp
  pipeline/image_uplink.cpp
  scenes/volume_scene.cpp
  scenes/scene_decoder.cpp
  scenes/volume_pipeline_job.cpp
  scenes/mesh_scene.cpp
  scenes/mesh_pipeline_job.cpp
  session/session_log.cpp
  session/session_settings.cpp
  session/renderer_service.cpp
  session/launcher_report.cpp
  session/renderer_process.cpp
  session/tin_request.cpp
  session/tin_process.cpp
  session/client_session.cpp
  session/daemon.cpp
  pipeline/pipeline_options.cpp
)
add_library(pvr ${pvr_data_sources} ${pvr_service_sources})
# Batches of 8 sources a translation unit: the heavy headers (glm, JSON, CLI11,
# OpenMPI) are parsed an eighth as often, which is most of a clean build's time.
set_target_properties(pvr PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_include_directories(pvr PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(pvr
  PUBLIC glm::glm OpenMP::OpenMP_CXX MPI::MPI_CXX nlohmann_json::nlohmann_json pugixml::pugixml
  PRIVATE ZLIB::ZLIB PkgConfig::PVR_HDF5 ${CMAKE_DL_LIBS} ${PVR_CGAL_LINK_LIBRARIES})

# OpenImageIO in a plugin loaded on first use (include/pvr/io/oiio_plugin.hpp):
# processes that write no image never pay for its 260 libraries.
add_library(pvr_oiio MODULE io/oiio_plugin.cpp)
target_include_directories(pvr_oiio PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(pvr_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(pvr_oiio PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
  CXX_VISIBILITY_PRESET hidden)
add_dependencies(pvr pvr_oiio)
target_compile_definitions(pvr PRIVATE PVR_OIIO_PLUGIN_PATH="$<TARGET_FILE:pvr_oiio>")

# The code that uses CGAL (greedy insertion's constrained Delaunay triangulation)
# compiles with CGAL's flags (-frounding-math among them) on its own, so they do
# not slow the rest.
add_library(pvr_cgal OBJECT tin/greedy_insertion.cpp)
target_include_directories(pvr_cgal PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(pvr_cgal PRIVATE CGAL::CGAL glm::glm)
target_compile_options(pvr_cgal PRIVATE -O3)
target_sources(pvr PRIVATE $<TARGET_OBJECTS:pvr_cgal>)
target_compile_options(pvr PRIVATE -O3)

# pvr's subcommands: their command lines (CLI11) over the library's jobs. A
# library of their own, so CLI11 is no dependency of libpvr.
add_library(pvr_commands STATIC
  commands/knob_options.cpp
  commands/render_command.cpp
  commands/tin_command.cpp
  commands/compare_command.cpp
  commands/serve_command.cpp
  commands/info_command.cpp
  commands/dataset_info.cpp
)
target_link_libraries(pvr_commands PUBLIC pvr CLI11::CLI11)
target_compile_options(pvr_commands PRIVATE -O3)

add_executable(pvr_cli apps/pvr.cpp)
set_target_properties(pvr_cli PROPERTIES OUTPUT_NAME pvr RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pvr_cli PRIVATE pvr_commands)

add_executable(pvrd apps/pvrd.cpp)
set_target_properties(pvrd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pvrd PRIVATE pvr CLI11::CLI11)
add_dependencies(pvrd pvr_cli)  # pvrd starts pvr serve from beside itself

add_executable(pvr_load_bench bench/load_bench.cpp)
set_target_properties(pvr_load_bench PROPERTIES OUTPUT_NAME pvr-load-bench RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pvr_load_bench PRIVATE pvr CLI11::CLI11)

add_executable(pvr_bench bench/regular_bench.cpp)
set_target_properties(pvr_bench PROPERTIES OUTPUT_NAME pvr-bench RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(pvr_bench PRIVATE pvr CLI11::CLI11 nlohmann_json::nlohmann_json)

# The unit tests of the data modules also run under ASan + UBSan in every ctest
# run (tests/CMakeLists.txt): the same sources, built once more with the
# sanitizers at -O1 (the whole project sanitized is PVR_SANITIZE, scripts/sanitize.sh).
option(PVR_SANITIZED_UNIT_TESTS "Build the data modules' unit tests once more under ASan + UBSan" ON)
if(PVR_SANITIZED_UNIT_TESTS AND NOT PVR_SANITIZE)
  set(pvr_sanitizer_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_library(pvr_cgal_sanitized OBJECT tin/greedy_insertion.cpp)
  target_include_directories(pvr_cgal_sanitized PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(pvr_cgal_sanitized PRIVATE CGAL::CGAL glm::glm)
  add_library(pvr_sanitized STATIC ${pvr_data_sources} $<TARGET_OBJECTS:pvr_cgal_sanitized>)
  target_include_directories(pvr_sanitized PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(pvr_sanitized
    PUBLIC glm::glm OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json pugixml::pugixml
    PRIVATE ZLIB::ZLIB PkgConfig::PVR_HDF5 ${CMAKE_DL_LIBS} ${PVR_CGAL_LINK_LIBRARIES})
  target_compile_definitions(pvr_sanitized PRIVATE PVR_OIIO_PLUGIN_PATH="$<TARGET_FILE:pvr_oiio>")
  # What links it links the sanitizers' runtimes; its own code need not be
  # instrumented (the tests' is not: the library is what is under test).
  # -g1: line tables, which is all a sanitizer's report needs; full -g made
  # this half of a clean build 15% slower.
  target_compile_options(pvr_cgal_sanitized PRIVATE -O1 -g1 ${pvr_sanitizer_flags})
  target_compile_options(pvr_sanitized PRIVATE -O1 -g1 ${pvr_sanitizer_flags})
  target_link_options(pvr_sanitized PUBLIC ${pvr_sanitizer_flags})
  add_dependencies(pvr_sanitized pvr_oiio)
  set_target_properties(pvr_sanitized PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)  # as pvr
endif()
