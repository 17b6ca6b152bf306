# A plugin project outside swell's tree: it sees only the installed SDK.
cmake_minimum_required(VERSION 3.25)
project(my_plugin LANGUAGES CXX)

find_package(swell 0.3 REQUIRED)

swell_add_plugin(my_eos
  SOURCES background_pressure_tait.cpp
  PROVIDES eos:tait_background)
