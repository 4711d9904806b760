# pvrsh: the pvr Tcl package (Tcl + a C++ extension), the launcher, the GUI.
# In the build tree: lib/pvr/ (package), lib/pvrsh/ (start-up, GUI), bin/pvrsh.
find_package(TclStub QUIET)
if(NOT TCL_STUB_LIBRARY OR NOT TK_STUB_LIBRARY)
  pvr_missing("Tcl/Tk 8.6 stub libraries" "tcl8.6-dev and tk8.6-dev")
endif()

set(PVRSH_LIBDIR ${PROJECT_BINARY_DIR}/lib)

add_library(pvrtcl MODULE src/pvr_tcl.cpp)
target_compile_definitions(pvrtcl PRIVATE USE_TCL_STUBS USE_TK_STUBS)
target_include_directories(pvrtcl PRIVATE ${TCL_INCLUDE_PATH} ${TK_INCLUDE_PATH})
target_link_libraries(pvrtcl PRIVATE pvr ${TCL_STUB_LIBRARY} ${TK_STUB_LIBRARY})
target_link_options(pvrtcl PRIVATE -Wl,--as-needed)
set_target_properties(pvrtcl PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PVRSH_LIBDIR}/pvr)

# source file -> where it goes under the build tree
set(pvrsh_files lib/pvr/pkgIndex.tcl=lib/pvr/pkgIndex.tcl lib/pvr/session.tcl=lib/pvr/session.tcl
  lib/pvrsh/main.tcl=lib/pvrsh/main.tcl gui.tcl=lib/pvrsh/gui.tcl)
set(pvrsh_outputs)
foreach(pair ${pvrsh_files})
  string(REPLACE "=" ";" pair ${pair})
  list(GET pair 0 from)
  list(GET pair 1 to)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/${to}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${from} ${PROJECT_BINARY_DIR}/${to}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${from})
  list(APPEND pvrsh_outputs ${PROJECT_BINARY_DIR}/${to})
endforeach()
add_custom_target(pvrsh_package ALL DEPENDS ${pvrsh_outputs} pvrtcl)

configure_file(pvrsh.in ${PROJECT_BINARY_DIR}/bin/pvrsh @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
