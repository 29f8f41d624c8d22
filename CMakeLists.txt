cmake_minimum_required(VERSION 3.25)
project(Nereid VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NEREID_WERROR "Treat warnings as errors" OFF)
option(NEREID_BUILD_GUI "Build the editor and the GUI tests" ON)
option(NEREID_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NEREID_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
set(NEREID_SANITIZE "" CACHE STRING "Sanitizers to build with: address;undefined or thread")

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Concurrent Test)
if(NEREID_BUILD_GUI)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Warnings and project-wide definitions, carried by every target of ours.
add_library(nereid_options INTERFACE)
target_compile_options(nereid_options INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${NEREID_WERROR}>:-Werror>)
target_compile_definitions(nereid_options INTERFACE QT_NO_CAST_FROM_ASCII
                           QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING)
target_include_directories(nereid_options INTERFACE ${PROJECT_SOURCE_DIR})
if(NEREID_SANITIZE)
    string(REPLACE ";" "," _nereid_sanitizers "${NEREID_SANITIZE}")
    target_compile_options(nereid_options INTERFACE -fsanitize=${_nereid_sanitizers}
                           -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(nereid_options INTERFACE -fsanitize=${_nereid_sanitizers})
    # GCC's flow analysis reports false "maybe uninitialized" warnings in sanitized code.
    target_compile_options(nereid_options INTERFACE -Wno-maybe-uninitialized)
endif()

enable_testing()

add_subdirectory(animation)
add_subdirectory(model)
add_subdirectory(resources)
if(EXISTS ${PROJECT_SOURCE_DIR}/skin/CMakeLists.txt)
    add_subdirectory(skin)
endif()
if(NEREID_BUILD_GUI AND EXISTS ${PROJECT_SOURCE_DIR}/views/CMakeLists.txt)
    add_subdirectory(views)
endif()
add_subdirectory(app)
add_subdirectory(scripts)
add_subdirectory(tests)
