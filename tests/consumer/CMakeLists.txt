# A project of a gridnav user: find_package(gridnav CONFIG) against an installed gridnav.
cmake_minimum_required(VERSION 3.22)
project(gridnav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(gridnav 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gridnav::gridnav)
