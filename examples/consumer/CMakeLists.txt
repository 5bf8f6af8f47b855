# A separate project that uses an installed actpoly, as a user's would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<actpoly prefix>
cmake_minimum_required(VERSION 3.25)
project(actpoly_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(actpoly 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE actpoly::actpoly)
target_compile_definitions(consumer PRIVATE ACTPOLY_ROBOTS_DIR="${actpoly_ROBOTS_DIR}")
