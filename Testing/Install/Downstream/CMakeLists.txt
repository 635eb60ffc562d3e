# A project that builds on an installed Projected Tetrahedra, as a VTK user's
# would: find_package(projectedtetra), link PT::Rendering, render one frame.
# Configured and built by TestInstall.py against a temporary install prefix.
cmake_minimum_required(VERSION 3.16)
project(PTDownstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(projectedtetra 0.1 REQUIRED)
add_executable(ptdownstream ptdownstream.cxx)
target_link_libraries(ptdownstream PRIVATE PT::Rendering PT::Filters VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS ptdownstream MODULES VTK::RenderingOpenGL2)
