# Fuzz targets (fuzz/<name>_fuzzer.cpp, OSS-Fuzz conventions; see fuzz/README.md).
# NHMD_BUILD_FUZZERS=ON: built as libFuzzer programs (clang; the root CMakeLists.txt
#   instruments the whole build with -fsanitize=fuzzer-no-link,address,undefined). The engine
#   linked is -fsanitize=fuzzer, or $LIB_FUZZING_ENGINE when that is set (OSS-Fuzz/ClusterFuzzLite).
# Otherwise (with the tests): each target links standalone_main.cpp and CTest runs it over
#   fuzz/seeds/<name>/ and fuzz/regressions/<name>/ (label "fuzz").
set(NHMD_FUZZ_TARGETS vtk vtu msh medit surface exodus cgns)
foreach(name IN LISTS NHMD_FUZZ_TARGETS)
  set(target ${name}_fuzzer)
  if(NHMD_BUILD_FUZZERS)
    add_executable(${target} ${name}_fuzzer.cpp)
    if(DEFINED ENV{LIB_FUZZING_ENGINE} AND NOT "$ENV{LIB_FUZZING_ENGINE}" STREQUAL "")
      separate_arguments(_engine UNIX_COMMAND "$ENV{LIB_FUZZING_ENGINE}")
      target_link_libraries(${target} PRIVATE ${_engine})
    else()
      target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    endif()
  else()
    add_executable(${target} ${name}_fuzzer.cpp standalone_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE nhmd::core)
  if(NHMD_BUILD_TESTS AND NOT NHMD_BUILD_FUZZERS)
    set(_inputs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND _inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.${name} COMMAND ${target} ${_inputs})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 60)
  endif()
endforeach()
