# A project outside the tree that uses an installed aip through find_package. It sets no C++
# standard of its own: aip::aip brings C++20.
cmake_minimum_required(VERSION 3.25)
project(aip_consumer LANGUAGES CXX)
find_package(aip 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE aip::aip)
# docs/embedding.md's first C++ example, extracted by consumer.cmake.
add_executable(embedding_example ${EMBEDDING_EXAMPLE})
target_link_libraries(embedding_example PRIVATE aip::aip)
