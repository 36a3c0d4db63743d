cmake_minimum_required(VERSION 3.25)
project(Hello LANGUAGES CXX)

# Inside a tree that already added Facet (add_subdirectory, FetchContent) the targets exist; otherwise find
# the installed package.
if(NOT TARGET Facet::Facet)
  find_package(Facet 0.1 CONFIG REQUIRED)
endif()

add_executable(hello main.cpp)
target_link_libraries(hello PRIVATE Facet::Facet)
