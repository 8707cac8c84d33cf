# A project outside the toolkit that finds the installed package: the two lines a user writes.
cmake_minimum_required(VERSION 3.25)
project(ilc_consumer LANGUAGES CXX)
find_package(ilc 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE ilc::ilc)
