# A tiny project built against an *installed* far_polar (tests/install_test.cpp):
#   cmake -S tests/install_project -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
cmake_minimum_required(VERSION 3.25)
project(far_polar_install_project LANGUAGES CXX)
# C++11 on purpose: far_polar::far_polar's usage requirement (cxx_std_14)
# must raise it, and the installed headers must compile as C++14.
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(far_polar 0.1 REQUIRED)

add_executable(app main.cpp)
target_link_libraries(app PRIVATE far_polar::far_polar)
target_compile_options(app PRIVATE -Wall -Wextra)

# far_polar::openmesh where the package was built with OpenMesh.
if(TARGET far_polar::openmesh)
    add_executable(app_openmesh openmesh_app.cpp)
    target_link_libraries(app_openmesh PRIVATE far_polar::openmesh)
    target_compile_options(app_openmesh PRIVATE -Wall -Wextra)
endif()
