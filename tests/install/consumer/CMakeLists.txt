# A project that uses an installed trackline as any user's would: find_package in CONFIG
# mode, the exported targets, nothing from trackline's source tree. Built and run by
# tests/install/check_install.cmake against `cmake --install --prefix`.
cmake_minimum_required(VERSION 3.23)
project(trackline_consumer LANGUAGES CXX)
find_package(trackline CONFIG REQUIRED)
add_executable(core_consumer core_consumer.cpp)
target_link_libraries(core_consumer PRIVATE trackline::trackline)
add_executable(io_consumer io_consumer.cpp)
target_link_libraries(io_consumer PRIVATE trackline::io)
