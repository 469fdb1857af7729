# The nhmd command-line tool: one file per command (cmd_<name>.cpp), registered in main.cpp.
file(GLOB NHMD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(nhmd ${NHMD_CLI_SOURCES})
target_link_libraries(nhmd PRIVATE nhmd::core nhmd::generators CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
if(TARGET nhmd::reference)
  target_link_libraries(nhmd PRIVATE nhmd::reference)
  target_compile_definitions(nhmd PRIVATE NHMD_HAVE_REFERENCE=1)
endif()
