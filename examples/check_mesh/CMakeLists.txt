# Builds the example against an installed nhmd: cmake -S examples/check_mesh -B b
# -DCMAKE_PREFIX_PATH=<nhmd's install prefix> && cmake --build b
cmake_minimum_required(VERSION 3.25)
project(nhmd_check_mesh_example LANGUAGES CXX)
find_package(nhmd 0.1 REQUIRED COMPONENTS reference)
add_executable(check_mesh check_mesh.cpp)
target_link_libraries(check_mesh PRIVATE nhmd::reference)
