# A project outside this tree that uses the installed stack through find_package.
cmake_minimum_required(VERSION 3.18)
project(FormationStackConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(FormationStack 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE formation::stack)
