# A tiny project built against an *installed* far_polar (tests/install_test.cpp):
#   cmake -S tests/install_project -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
cmake_minimum_required(VERSION 3.25)
project(far_polar_install_project LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(far_polar 0.1 REQUIRED)

add_executable(app main.cpp)
target_link_libraries(app PRIVATE far_polar::far_polar)
target_compile_options(app PRIVATE -Wall -Wextra)
