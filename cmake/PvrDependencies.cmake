# Every dependency the project uses, found once, each with a message naming the
# Debian package that provides it (scripts/install-deps.sh installs them all).

function(pvr_missing what package)
  message(FATAL_ERROR
    "PVR: ${what} not found. Install the Debian package '${package}' "
    "(or run scripts/install-deps.sh, which installs everything PVR needs).")
endfunction()

find_package(OpenMP)
if(NOT OpenMP_CXX_FOUND)
  pvr_missing("OpenMP for C++" "g++ (libgomp)")
endif()

find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  pvr_missing("MPI (OpenMPI)" "libopenmpi-dev")
endif()

# pkg-config rather than OpenImageIO's CMake config: Debian 12's config names
# OpenCV and PyImath files that only optional packages install.
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  pvr_missing("pkg-config" "pkg-config")
endif()
pkg_check_modules(OIIO IMPORTED_TARGET OpenImageIO)
if(NOT OIIO_FOUND)
  pvr_missing("OpenImageIO" "libopenimageio-dev")
endif()
add_library(OpenImageIO::OpenImageIO ALIAS PkgConfig::OIIO)
set(OpenImageIO_VERSION ${OIIO_VERSION})

find_package(glm CONFIG QUIET)
if(NOT glm_FOUND)
  pvr_missing("GLM" "libglm-dev")
endif()

find_package(CGAL CONFIG QUIET)
if(NOT CGAL_FOUND)
  pvr_missing("CGAL" "libcgal-dev")
endif()

# CGAL is header-only; its exact predicates need GMP and MPFR at link time. Code
# that includes CGAL compiles in its own object library with CGAL's flags.
find_library(PVR_GMPXX gmpxx)
find_library(PVR_GMP gmp)
find_library(PVR_MPFR mpfr)
if(NOT PVR_GMP OR NOT PVR_MPFR OR NOT PVR_GMPXX)
  pvr_missing("GMP and MPFR (for CGAL)" "libgmp-dev and libmpfr-dev")
endif()
set(PVR_CGAL_LINK_LIBRARIES ${PVR_GMPXX} ${PVR_MPFR} ${PVR_GMP})

find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  pvr_missing("CLI11" "libcli11-dev")
endif()

find_package(nlohmann_json 3 CONFIG QUIET)
if(NOT nlohmann_json_FOUND)
  pvr_missing("nlohmann-json" "nlohmann-json3-dev")
endif()

find_package(pugixml CONFIG QUIET)
if(NOT pugixml_FOUND)
  pvr_missing("pugixml" "libpugixml-dev")
endif()

# HDF5 for XDMF's heavy data: Debian's MPI build (ranks may read their own hyperslabs).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PVR_HDF5 QUIET IMPORTED_TARGET hdf5-openmpi)
endif()
if(NOT PVR_HDF5_FOUND)
  pvr_missing("HDF5 (hdf5-openmpi.pc)" "libhdf5-openmpi-dev")
endif()

find_package(ZLIB QUIET)
if(NOT ZLIB_FOUND)
  pvr_missing("zlib" "zlib1g-dev")
endif()

find_package(TCL QUIET)
if(NOT TCL_FOUND OR NOT TK_FOUND)
  pvr_missing("Tcl/Tk 8.6 development files" "tcl8.6-dev and tk8.6-dev")
endif()

find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet)
if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  pvr_missing("TetGen (tetgen.h, libtet)" "libtet1.5-dev")
endif()
add_library(TetGen::tet UNKNOWN IMPORTED)
set_target_properties(TetGen::tet PROPERTIES
  IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
  INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  find_package(GTest QUIET)
endif()
if(NOT GTest_FOUND AND NOT GTEST_FOUND)
  pvr_missing("GoogleTest" "libgtest-dev")
endif()

message(STATUS "PVR dependencies: OpenMP ${OpenMP_CXX_VERSION}, MPI ${MPI_CXX_VERSION}, "
               "OpenImageIO ${OpenImageIO_VERSION}, GLM, CGAL ${CGAL_VERSION}, CLI11, "
               "nlohmann_json ${nlohmann_json_VERSION}, pugixml ${pugixml_VERSION}, zlib ${ZLIB_VERSION_STRING}, "
               "HDF5 ${PVR_HDF5_VERSION}, Tcl/Tk, TetGen, GoogleTest")
