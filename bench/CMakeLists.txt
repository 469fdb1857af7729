# Benchmarks (-DNHMD_BUILD_BENCH=ON; build Release for numbers). nhmd_links_bench times NHMD's
# construction and queries; with VTK found (NHMD_WITH_VTK=1 scripts/install-deps.sh) the same
# program times vtkStaticCellLinksTemplate<int> on the same connectivity. Without VTK it builds
# NHMD-only. See bench/README.md.
find_package(benchmark REQUIRED)
find_package(VTK COMPONENTS CommonCore CommonDataModel QUIET)

add_executable(nhmd_links_bench links_bench.cpp hex_case.cpp bench_alloc.cpp)
target_link_libraries(nhmd_links_bench PRIVATE nhmd::core nhmd::generators benchmark::benchmark fmt::fmt)
if(VTK_FOUND)
  # VTK 9.1's vtkSMPTools.h does not compile as C++20 (template-id constructors, an error in
  # g++ >= 11), so VTK is seen only by this C++17 library with a plain interface.
  add_library(nhmd_bench_vtk STATIC vtk_links.cpp)
  set_target_properties(nhmd_bench_vtk PROPERTIES CXX_STANDARD 17)
  target_link_libraries(nhmd_bench_vtk PRIVATE VTK::CommonCore VTK::CommonDataModel)
  target_link_libraries(nhmd_links_bench PRIVATE nhmd_bench_vtk)
  target_compile_definitions(nhmd_links_bench PRIVATE NHMD_BENCH_HAVE_VTK=1)
  message(STATUS "nhmd bench: VTK ${VTK_VERSION} found, comparing against vtkStaticCellLinksTemplate")
else()
  message(STATUS "nhmd bench: VTK not found, building the NHMD-only benchmark")
endif()

# nhmd_queries_bench (issue 21): edge->cells, edge->(cell, local edge), face->cells across and
# node->nodes against VTK's links in the same run, and the whole-mesh passes against a
# sort-based baseline and the time nhmd takes to read the mesh. See bench/README.md.
add_executable(nhmd_queries_bench queries_bench.cpp)
target_link_libraries(nhmd_queries_bench PRIVATE nhmd::core nhmd::generators benchmark::benchmark fmt::fmt)
if(VTK_FOUND)
  target_link_libraries(nhmd_queries_bench PRIVATE nhmd_bench_vtk)
  target_compile_definitions(nhmd_queries_bench PRIVATE NHMD_BENCH_HAVE_VTK=1)
endif()

# nhmd_inside_bench: nhmd's inside test against CGAL's Side_of_triangle_mesh on 1M points and
# a ~100k-triangle torus, answers compared before timing. CGAL is allowed here (not in src/).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(nhmd_inside_bench inside_bench.cpp)
  target_link_libraries(nhmd_inside_bench PRIVATE nhmd::core benchmark::benchmark CGAL::CGAL)
else()
  message(STATUS "nhmd bench: CGAL not found, nhmd_inside_bench not built")
endif()

# nhmd_insert_bench: insert_mesh itself (the main job), by phase, on a quad plane of 62.5k,
# 250k and 1M cells with a 20k-triangle sphere through it. See bench/README.md.
add_executable(nhmd_insert_bench insert_bench.cpp)
target_link_libraries(nhmd_insert_bench PRIVATE nhmd::core nhmd::generators benchmark::benchmark)

# nhmd_gap_bench: the gap of a volume insertion filled by nhmd's front, TetGen (through
# reference/tetgen_wrap) and Gmsh's C++ API (libgmsh-dev), same run. Needs the reference
# library (-DNHMD_BUILD_REFERENCE=ON) and libgmsh-dev. See bench/README.md.
find_path(GMSH_INC gmsh.h)
find_library(GMSH_LIB gmsh)
if(TARGET nhmd::reference AND GMSH_INC AND GMSH_LIB)
  # Gmsh in a program of its own (bench/gap_gmsh.hpp: libgmsh exports TetGen's symbols, and
  # one process must not have two TetGens).
  add_executable(nhmd_gap_gmsh gap_gmsh.cpp)
  target_include_directories(nhmd_gap_gmsh PRIVATE ${PROJECT_SOURCE_DIR} ${GMSH_INC})
  target_link_libraries(nhmd_gap_gmsh PRIVATE ${GMSH_LIB})
  add_executable(nhmd_gap_bench gap_bench.cpp gap_peers.cpp)
  target_include_directories(nhmd_gap_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(nhmd_gap_bench PRIVATE NHMD_GAP_GMSH_PROGRAM="$<TARGET_FILE:nhmd_gap_gmsh>"
                                                  NHMD_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
  target_link_libraries(nhmd_gap_bench PRIVATE nhmd::core nhmd::generators nhmd::reference benchmark::benchmark fmt::fmt)
  add_dependencies(nhmd_gap_bench nhmd_gap_gmsh)
else()
  message(STATUS "nhmd bench: nhmd_gap_bench needs -DNHMD_BUILD_REFERENCE=ON and libgmsh-dev; not built")
endif()
