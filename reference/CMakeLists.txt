# nhmd::reference: independent oracles. CGAL, TetGen and OpenMesh are used here and only here.
# The oracles read plain arrays (MeshArrays) and never call src/insert or the src/mesh queries; the
# file ids beside the arrays (mesh/file_ids.hpp) are plain data they print in messages, nothing more.
find_package(CGAL REQUIRED)
find_library(TETGEN_LIB tet REQUIRED)
file(GLOB NHMD_REF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT NHMD_REF_SOURCES)
  return()
endif()
add_library(nhmd_reference STATIC ${NHMD_REF_SOURCES})
add_library(nhmd::reference ALIAS nhmd_reference)
target_include_directories(nhmd_reference PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(nhmd_reference PUBLIC nhmd::core nlohmann_json::nlohmann_json PRIVATE CGAL::CGAL ${TETGEN_LIB} OpenMeshCore)
# ref::nhmd_version() for the JSON report; only check.cpp reads it.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/check.cpp PROPERTIES COMPILE_DEFINITIONS
                            NHMD_VERSION="${PROJECT_VERSION}")

# Gmsh's C++ API (libgmsh-dev) as a third validity opinion, in its own library so that the nhmd
# command does not link Gmsh; only the tests use it. Optional: without libgmsh-dev the tests
# that need it are not built.
find_path(GMSH_INC gmsh.h)
find_library(GMSH_LIB gmsh)
if(GMSH_INC AND GMSH_LIB)
  add_library(nhmd_reference_gmsh STATIC ${CMAKE_CURRENT_SOURCE_DIR}/gmsh/validity_gmsh.cpp)
  add_library(nhmd::reference_gmsh ALIAS nhmd_reference_gmsh)
  target_include_directories(nhmd_reference_gmsh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${GMSH_INC})
  target_link_libraries(nhmd_reference_gmsh PUBLIC nhmd::core PRIVATE ${GMSH_LIB})
else()
  message(STATUS "libgmsh-dev not found: the Gmsh validity oracle (reference/gmsh) is not built")
endif()
