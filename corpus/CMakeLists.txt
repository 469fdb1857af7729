# The corpus as CTest tests: one test per manifest row (corpus.<id>, with the row's labels; rows
# of corpus/manifest and corpus/regressions/manifest), run by nhmd_corpus_case, plus
# corpus.regenerate, which re-runs every provenance command and fails if a committed byte differs.
# Our own checks (always): the generator tests' mesh checks and the insertion tests' guarantee
# check; the reference oracles too when they are built.
add_executable(nhmd_corpus_case check_case.cpp manifest.cpp case_paths.cpp run.cpp judge.cpp gate.cpp boundary_cells.cpp)
target_include_directories(nhmd_corpus_case PRIVATE ${PROJECT_SOURCE_DIR})
# Our own checks come from the test-support library (tests/support: insert_cases, mesh_checks).
target_link_libraries(nhmd_corpus_case PRIVATE nhmd::test_support nhmd::core nhmd::generators fmt::fmt
                      nlohmann_json::nlohmann_json)
if(TARGET nhmd::reference)
  target_link_libraries(nhmd_corpus_case PRIVATE nhmd::reference)
  target_compile_definitions(nhmd_corpus_case PRIVATE NHMD_HAVE_REFERENCE=1)
endif()
add_dependencies(nhmd_corpus_case nhmd)

# corpus/manifest (the cases) and corpus/regressions/manifest (minimised failures), same format.
foreach(_manifest manifest regressions/manifest)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_manifest})
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${_manifest} _rows REGEX "^[^#]")
foreach(_row IN LISTS _rows)
  string(REPLACE "|" ";" _fields "${_row}")
  list(LENGTH _fields _n)
  if(NOT _n EQUAL 7)
    message(FATAL_ERROR "corpus/${_manifest}: row '${_row}' has ${_n} fields, expected 7")
  endif()
  list(GET _fields 0 _id)
  list(GET _fields 5 _labels)
  string(STRIP "${_id}" _id)
  string(STRIP "${_labels}" _labels)
  string(REPLACE "," ";" _labels "${_labels}")
  if(TEST corpus.${_id})
    message(FATAL_ERROR "corpus/${_manifest}: case id '${_id}' is used twice")
  endif()
  add_test(NAME corpus.${_id}
           COMMAND nhmd_corpus_case --corpus ${CMAKE_CURRENT_SOURCE_DIR} --data ${PROJECT_SOURCE_DIR}/data
                   --nhmd $<TARGET_FILE:nhmd> ${_id})
  set_tests_properties(corpus.${_id} PROPERTIES LABELS "corpus;${_labels}" TIMEOUT 300)
  # nightly: the large rows (paper-fig11-large inserts twice for `deterministic`: 246 s at load 4.5)
  if("nightly" IN_LIST _labels)
    set_tests_properties(corpus.${_id} PROPERTIES TIMEOUT 900)
  endif()
  # unfilled, and pending rows that are nightly: every remedy runs before the failure is
  # reported (real-decimated-max: 32 room rounds of a growing hole, then two thicker-gap runs of
  # 32 rounds each: 2815 s at load 4-7)
  if("unfilled" IN_LIST _labels OR ("pending" IN_LIST _labels AND "nightly" IN_LIST _labels))
    set_tests_properties(corpus.${_id} PROPERTIES TIMEOUT 3600)
  endif()
  # "pending" rows run too: a known failure must be reported and write nothing (judge.cpp).
endforeach()
endforeach()

add_test(NAME corpus.regenerate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regenerate.sh --check $<TARGET_FILE:nhmd>)
set_tests_properties(corpus.regenerate PROPERTIES LABELS "corpus;smoke" TIMEOUT 300)

# Unit tests of the corpus's own checks (the boundary-cells property, the per-row gate) and of
# the committed Gmsh-made meshes (corpus/gmsh).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(nhmd_corpus_tests tests/boundary_cells_test.cpp tests/gate_test.cpp tests/gmsh_cases_test.cpp
                                 tests/catalog_corpus_test.cpp boundary_cells.cpp gate.cpp manifest.cpp)
target_include_directories(nhmd_corpus_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(nhmd_corpus_tests PRIVATE nhmd::test_support nhmd::core nhmd::generators GTest::gtest_main
                      fmt::fmt)
target_compile_definitions(nhmd_corpus_tests PRIVATE NHMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(nhmd_corpus_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "corpus;smoke")

# corpus/gmsh/regenerate.sh --check: the committed Gmsh meshes come out byte for byte from their
# .geo files with the Gmsh they were made with (4.8.4); with another Gmsh it skips (exit 77).
find_program(NHMD_GMSH_EXE gmsh)
if(NHMD_GMSH_EXE)
  add_test(NAME corpus.gmsh-regenerate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gmsh/regenerate.sh --check)
  set_tests_properties(corpus.gmsh-regenerate PROPERTIES LABELS "corpus;gmsh" TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "GMSH=${NHMD_GMSH_EXE}")
endif()

# The real `nhmd check` passes every Gmsh-made mesh (targets with their boundary cells, tools).
file(GLOB _gmsh_meshes RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/gmsh ${CMAKE_CURRENT_SOURCE_DIR}/gmsh/*.msh)
foreach(_msh IN LISTS _gmsh_meshes)
  string(REPLACE ".msh" "" _name "${_msh}")
  add_test(NAME corpus.gmsh-check.${_name} COMMAND nhmd check ${CMAKE_CURRENT_SOURCE_DIR}/gmsh/${_msh})
  set_tests_properties(corpus.gmsh-check.${_name} PROPERTIES LABELS "corpus;gmsh;smoke" TIMEOUT 120)
endforeach()
