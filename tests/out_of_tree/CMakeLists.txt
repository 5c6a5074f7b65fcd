# A user's own project: one optimizer, written against the installed quadtune package.
cmake_minimum_required(VERSION 3.22)
project(my_quadtune LANGUAGES CXX)
find_package(quadtune CONFIG REQUIRED)
add_executable(my-quadtune main.cpp)
target_link_libraries(my-quadtune PRIVATE quadtune::cli)
