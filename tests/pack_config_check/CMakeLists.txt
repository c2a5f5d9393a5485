# A pack project that only finds MorphoMap: what find_package accepts or refuses at configure time.
cmake_minimum_required(VERSION 3.25)
project(pack_config_check LANGUAGES CXX)
find_package(MorphoMap REQUIRED)
