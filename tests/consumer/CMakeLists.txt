# A project outside mapfbench that uses an installed mapfbench: its own planner, registered
# against the installed framework, run through the installed harness next to the built-in
# planners. tests/consumer/consumer_test.sh installs mapfbench into a temporary prefix and
# builds this against it.
cmake_minimum_required(VERSION 3.22)
project(mapfbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The version asked for is a cache variable so the test can check that an incompatible one fails.
set(MAPFBENCH_WANTED_VERSION 0.1 CACHE STRING "the mapfbench version find_package asks for")
find_package(mapfbench ${MAPFBENCH_WANTED_VERSION} REQUIRED)

add_executable(consumer consumer.cpp)
# mapfbench::components: the built-in planners (pibt, lacam, fhhf, ...), linked as object files
# so their registrars run; the consumer's own planner registers itself in consumer.cpp.
target_link_libraries(consumer PRIVATE mapfbench::harness mapfbench::components)
