# nhmd::core: the implementation under test (NHMD structure, I/O, geometry, insertion).
# It must not link CGAL or TetGen: those belong to reference/ (the oracles).
file(GLOB NHMD_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/insert/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/check/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_library(nhmd_core STATIC ${NHMD_CORE_SOURCES})
add_library(nhmd::core ALIAS nhmd_core)
target_include_directories(nhmd_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/nhmd>)
target_compile_features(nhmd_core PUBLIC cxx_std_20)
if(NHMD_INDEX64)
  target_compile_definitions(nhmd_core PUBLIC NHMD_INDEX64=1)
endif()
# No OpenMesh here: OpenMesh 9 rounds coordinates to float, so src/io (surface_io.cpp, off/obj/stl/ply.cpp)
# parses the surface formats itself and OpenMesh is the independent reader in the tests.
target_link_libraries(nhmd_core PUBLIC fmt::fmt PRIVATE ZLIB::ZLIB)
# GMP rationals: the exact fallback of the geometric predicates (src/geometry/predicates.cpp).
# GMP's C++ integers: the exact path of whole-cell validity (src/geometry/cell_validity.cpp).
find_library(NHMD_GMP_LIB gmp REQUIRED)
find_library(NHMD_GMPXX_LIB gmpxx REQUIRED)
target_link_libraries(nhmd_core PRIVATE ${NHMD_GMPXX_LIB} ${NHMD_GMP_LIB})
# Exodus II (src/io/exodus.cpp): Debian's libexodusii-dev 6.02 (it brings netCDF).
find_path(NHMD_EXODUS_INCLUDE exodusII.h REQUIRED)
find_library(NHMD_EXODUS_LIB exoIIv2c REQUIRED)
find_library(NHMD_NETCDF_LIB netcdf REQUIRED)
target_include_directories(nhmd_core SYSTEM PRIVATE ${NHMD_EXODUS_INCLUDE})
target_link_libraries(nhmd_core PRIVATE ${NHMD_EXODUS_LIB} ${NHMD_NETCDF_LIB})
# CGNS (src/io/cgns.cpp): Debian's libcgns-dev 3.4 (HDF5).
find_path(NHMD_CGNS_INCLUDE cgnslib.h REQUIRED)
find_library(NHMD_CGNS_LIB cgns REQUIRED)
target_include_directories(nhmd_core SYSTEM PRIVATE ${NHMD_CGNS_INCLUDE})
target_link_libraries(nhmd_core PRIVATE ${NHMD_CGNS_LIB})

# The rule that keeps the oracles independent: fail the configure if core links them.
get_target_property(_nhmd_core_libs nhmd_core LINK_LIBRARIES)
foreach(_lib IN LISTS _nhmd_core_libs)
  if(_lib MATCHES "CGAL|tet")
    message(FATAL_ERROR "nhmd::core must not link ${_lib}: CGAL and TetGen belong to reference/")
  endif()
endforeach()
