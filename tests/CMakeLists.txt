# One test program per area (tests/<area>/*.cpp -> nhmd_<area>_tests), mirroring src/ and
# reference/. Each GoogleTest case becomes one CTest test.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# The tests read the surfaces of data/surfaces (in the repository). Tests that need the original
# libigl-tutorial-data files whose licence keeps them out of the repository read them from
# NHMD_TEST_DATA (a folder holding 3holes.off, camelhead.off, ...; scripts/fetch-test-data.sh
# fetches it) and skip, naming the missing file, where it is not set.
set(NHMD_TEST_DATA "" CACHE PATH "Folder of the original libigl-tutorial-data surfaces (optional)")
# RapidCheck properties run from an explicit seed under CTest, so CI is reproducible; a failure
# prints the seed and the shrunk case. Explore other seeds with -DNHMD_RC_SEED=N (or run a test
# program directly with RC_PARAMS="seed=N").
set(NHMD_RC_SEED "20261213" CACHE STRING "RapidCheck seed used by CTest")

# The test-support library (tests/support/): what several test programs and the corpus checker
# share. The tests' own independent checks (insert_cases: insertion guarantees, own_inside: the
# tool's surface and an exact inside test, mesh_checks: validity and conformity of generated
# meshes; none of them uses src/insert), temporary folders and commands (files), and the
# helpers for the oracles' verdicts (verdicts.hpp, header-only, for programs with reference).
# Included as "support/NAME.hpp"; the project root is on the path for reference/cell_tables.hpp,
# which the own checks read even where nhmd::reference is not built.
file(GLOB _support_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(nhmd_test_support STATIC ${_support_src})
add_library(nhmd::test_support ALIAS nhmd_test_support)
target_include_directories(nhmd_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_link_libraries(nhmd_test_support PUBLIC nhmd::core nhmd::generators GTest::gtest fmt::fmt)
if(TARGET nhmd::reference)
  target_link_libraries(nhmd_test_support PUBLIC nhmd::reference)
  target_compile_definitions(nhmd_test_support PUBLIC NHMD_HAVE_REFERENCE=1)
endif()

file(GLOB _areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS _areas)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} OR area STREQUAL "support" OR area STREQUAL "campaign")
    continue()
  endif()
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT _src)
    continue()
  endif()
  if(area STREQUAL "reference" AND NOT TARGET nhmd::reference)
    continue()
  endif()
  set(exe nhmd_${area}_tests)
  add_executable(${exe} ${_src})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # test_data.hpp
  target_link_libraries(${exe} PRIVATE nhmd::test_support nhmd::core nhmd::generators GTest::gtest_main GTest::gmock
                        rapidcheck rapidcheck_gtest nlohmann_json::nlohmann_json fmt::fmt)
  if(TARGET nhmd::reference)
    target_link_libraries(${exe} PRIVATE nhmd::reference)
    target_compile_definitions(${exe} PRIVATE NHMD_HAVE_REFERENCE=1)
  endif()
  if(area STREQUAL "reference" AND TARGET nhmd::reference_gmsh)
    target_link_libraries(${exe} PRIVATE nhmd::reference_gmsh)
    target_compile_definitions(${exe} PRIVATE NHMD_HAVE_GMSH_API=1)
  endif()
  if(area STREQUAL "io" OR area STREQUAL "reference" OR area STREQUAL "mesh")
    target_link_libraries(${exe} PRIVATE OpenMeshCore)
  endif()
  target_compile_definitions(${exe} PRIVATE
    NHMD_TEST_DATA="${NHMD_TEST_DATA}"
    NHMD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NHMD_CLI="$<TARGET_FILE:nhmd>")
  add_dependencies(${exe} nhmd)
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${area}" ENVIRONMENT "RC_PARAMS=seed=${NHMD_RC_SEED}")
endforeach()

# The volume campaign (issue 13's figures): a driver, not a test program; scripts/volume-campaign.sh
# runs it. CTest runs it on a few cases per target type so that it keeps working.
if(TARGET nhmd::reference)
  add_executable(nhmd_volume_campaign campaign/volume_campaign.cpp)
  target_link_libraries(nhmd_volume_campaign PRIVATE nhmd::core nhmd::generators nhmd::reference fmt::fmt
                        nlohmann_json::nlohmann_json)
endif()

# The installed package as a consumer sees it: examples/check_mesh built against
# `cmake --install` into a temporary prefix (examples/test_package.cmake).
if(TARGET nhmd::reference)
  add_test(NAME package.example
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-example -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${PROJECT_SOURCE_DIR}/examples/test_package.cmake)
  set_tests_properties(package.example PROPERTIES LABELS "package;smoke" TIMEOUT 600)
endif()
