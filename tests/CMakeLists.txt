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
file(GLOB _areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS _areas)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area})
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
  target_link_libraries(${exe} PRIVATE nhmd::core nhmd::generators GTest::gtest_main GTest::gmock
                        rapidcheck rapidcheck_gtest nlohmann_json::nlohmann_json fmt::fmt)
  if(TARGET nhmd::reference)
    target_link_libraries(${exe} PRIVATE nhmd::reference)
    target_compile_definitions(${exe} PRIVATE NHMD_HAVE_REFERENCE=1)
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

# The installed package as a consumer sees it: examples/check_mesh built against
# `cmake --install` into a temporary prefix (examples/test_package.cmake).
if(TARGET nhmd::reference)
  add_test(NAME package.example
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-example -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${PROJECT_SOURCE_DIR}/examples/test_package.cmake)
  set_tests_properties(package.example PROPERTIES LABELS "package;smoke" TIMEOUT 600)
endif()
