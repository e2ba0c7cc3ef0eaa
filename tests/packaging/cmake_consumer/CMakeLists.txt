# A CMake project that uses an installed zerotwo as a user's would
# (scripts/check_install.sh configures it against each fresh install):
# C and C++ (zerotwo.hpp) programs on zerotwo::zerotwo, and a static one
# on zerotwo::zerotwo_static.
cmake_minimum_required(VERSION 3.13)
project(zerotwo_consumer C CXX)

find_package(zerotwo 1.0 REQUIRED)
message(STATUS "zerotwo ${zerotwo_VERSION} from ${zerotwo_DIR}")

add_executable(consumer_c consumer.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(consumer_c PRIVATE zerotwo::zerotwo)

add_executable(consumer_cxx consumer.cpp)
set_target_properties(consumer_cxx PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF)
target_link_libraries(consumer_cxx PRIVATE zerotwo::zerotwo)

add_executable(consumer_static consumer.c)
set_target_properties(consumer_static PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(consumer_static PRIVATE zerotwo::zerotwo_static)
