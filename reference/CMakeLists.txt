# nhmd::reference: independent oracles. CGAL, TetGen and OpenMesh are used here and only here.
# The oracles read plain arrays (MeshArrays) and never call src/insert or the src/mesh queries.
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
