cmake_minimum_required(VERSION 3.25)
project(momentum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOMENTUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOMENTUM_BUILD_TESTS "Build the tests" ON)
option(MOMENTUM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(MOMENTUM_FUZZ "Build the libFuzzer targets (clang) with coverage, ASan and UBSan" OFF)

# Warnings as errors for our code only (generated protobuf code is compiled without -Werror).
set(MOMENTUM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror)
if(MOMENTUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting glibc's 16-byte malloc alignment under ASan and switches allocators, which
  # breaks matrices allocated inside the (non-ASan) DART library and freed in ours.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(MOMENTUM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# ccache when installed (install-deps.sh installs it): paths under the source tree hashed relative
# to it, so a fresh clone elsewhere (CI) reuses the objects of an earlier build of the same sources.
find_program(CCACHE ccache)
if(CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR} CCACHE_NOHASHDIR=true ${CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(CLI11 2.1 REQUIRED CONFIG)

# momentum/version.hpp: the version and the git revision, rewritten at every build when they change.
set(MOMENTUM_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/momentum/version.hpp)
add_custom_target(momentum_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${MOMENTUM_VERSION_HEADER}
    -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${MOMENTUM_VERSION_HEADER}
  COMMENT "momentum/version.hpp")

# Installed binaries find our shared KKT solver (lib/libhsl.so) beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

set(MOMENTUM_CONFIG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/config")

# No absolute path of this checkout in any target's compile flags: only install_paths.cpp and the
# report command's file carry one (as their own source properties), so that ccache's base_dir can
# share compiled objects between checkouts (a CI clone, the developer's tree).
function(momentum_target_defaults target)
  target_compile_options(${target} PRIVATE ${MOMENTUM_WARNINGS})
  target_compile_definitions(${target} PRIVATE MOMENTUM_VERSION="${PROJECT_VERSION}")
endfunction()

add_subdirectory(proto)
add_subdirectory(solver)
add_subdirectory(idl)
add_subdirectory(server)
add_subdirectory(report)
add_subdirectory(client)
add_subdirectory(controller)

# cmake --install: the three binaries in bin/, what they read in share/momentum/ (found from the
# binary's own location, solver/include/momentum/common/install_paths.hpp), so the tree can move.
install(TARGETS momentumd momentum momentum-controller RUNTIME DESTINATION bin)
install(DIRECTORY config/ DESTINATION share/momentum/config)
install(FILES ${viewer} report/src/template.html DESTINATION share/momentum/report)

if(MOMENTUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOMENTUM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
