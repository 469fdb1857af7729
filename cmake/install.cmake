# `cmake --install`: the nhmd binary, the headers under include/nhmd/ (src/<area>/*.hpp as
# nhmd/<area>/*.hpp, reference/*.hpp as nhmd/reference/*.hpp, the API as nhmd/api.hpp), the
# static libraries and a CMake package: find_package(nhmd) gives nhmd::core (no CGAL or TetGen
# in its link interface) and, where it was built, nhmd::reference (the oracles).
# The headers include each other as "mesh/...", "io/...", "reference/...", so the package puts
# both include/ and include/nhmd/ on the consumer's include path; write #include <nhmd/...>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(NHMD_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/nhmd)

set_target_properties(nhmd_core PROPERTIES EXPORT_NAME core)
install(TARGETS nhmd_core EXPORT nhmdCoreTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT nhmdCoreTargets NAMESPACE nhmd:: DESTINATION ${NHMD_INSTALL_CMAKEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nhmd
        FILES_MATCHING PATTERN "*.hpp" PATTERN "cli" EXCLUDE)
if(TARGET nhmd_reference)
  set_target_properties(nhmd_reference PROPERTIES EXPORT_NAME reference)
  install(TARGETS nhmd_reference EXPORT nhmdReferenceTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT nhmdReferenceTargets NAMESPACE nhmd:: DESTINATION ${NHMD_INSTALL_CMAKEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/reference/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/nhmd/reference
          FILES_MATCHING PATTERN "*.hpp")
endif()
install(TARGETS nhmd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/nhmdConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/nhmdConfig.cmake INSTALL_DESTINATION ${NHMD_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/nhmdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/nhmdConfig.cmake ${PROJECT_BINARY_DIR}/nhmdConfigVersion.cmake
        DESTINATION ${NHMD_INSTALL_CMAKEDIR})
