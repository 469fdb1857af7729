# nhmd::generators: seeded, deterministic mesh generators producing plain MeshArrays.
file(GLOB NHMD_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nhmd_generators STATIC ${NHMD_GEN_SOURCES})
add_library(nhmd::generators ALIAS nhmd_generators)
target_include_directories(nhmd_generators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(nhmd_generators PUBLIC nhmd::core)
# Byte-stable output everywhere: no fused multiply-add contraction of our arithmetic.
target_compile_options(nhmd_generators PRIVATE -ffp-contract=off)
# TetGen makes the tet ball (generators/tet_ball.cpp, the one file that includes tetgen.h).
find_library(TETGEN_LIB tet REQUIRED)
target_link_libraries(nhmd_generators PRIVATE ${TETGEN_LIB})
