# Another project using the installed averaging library: find_package(rotavg)
# and rotavg::core alone, with no VTK or Qt (tests/install/check-consumer.sh).
cmake_minimum_required(VERSION 3.20)
project(rotavg_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(rotavg 0.1 REQUIRED COMPONENTS core)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rotavg::core)
