# A pack written by someone else: built against an installed MorphoMap with find_package only.
cmake_minimum_required(VERSION 3.25)
project(third_party_pack LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(MorphoMap REQUIRED)
morphomap_add_component_pack(thirdparty SOURCES pack.cpp)
