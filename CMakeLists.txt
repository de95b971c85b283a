cmake_minimum_required(VERSION 3.25)
project(tava VERSION 0.1.0 LANGUAGES CXX)

# Build options. Each target in the Makefile picks a combination of these.
option(TAVA_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(TAVA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TAVA_BUILD_BENCH "Build the Google Benchmark suite in bench/" ON)
option(TAVA_BUILD_FUZZ "Build libFuzzer targets in fuzz/ (needs clang)" OFF)
option(TAVA_UNITY_BUILD "Compile each target's units in batches of 8 (make lint turns it off)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Batches: at -O3 every unit pays again for the inline code of CLI11, nlohmann/json, spdlog and
# GoogleTest (12-18 s each on CI's cores); in batches of 8 the build with make test fits CI's
# 15 minutes. Each unit's file-local names must therefore be unique within its target.
if(TAVA_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
# libtava's batches never mix modules: a new file can only meet the names of its own module.
function(tava_batch_by_module target)
  get_target_property(sources ${target} SOURCES)
  foreach(source ${sources})
    file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
    get_filename_component(module ${relative} DIRECTORY)
    string(MAKE_C_IDENTIFIER "${module}" module)
    if(NOT DEFINED count_${module})
      set(count_${module} 0)
    endif()
    math(EXPR batch "${count_${module}} / 8")
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP "${module}_${batch}")
    math(EXPR count_${module} "${count_${module}} + 1")
  endforeach()
  set_target_properties(${target} PROPERTIES UNITY_BUILD_MODE GROUP)
endfunction()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)

add_library(tava_warnings INTERFACE)
target_compile_options(tava_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                               -Wno-sign-conversion -Wnon-virtual-dtor)
if(TAVA_WERROR)
  target_compile_options(tava_warnings INTERFACE -Werror)
endif()

if(TAVA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TAVA_BUILD_FUZZ)
  # Every translation unit gets coverage instrumentation; the fuzz targets add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libtava: every src/<module>/*.cpp that is not a test. Modules are folders, not libraries,
# so new units need no CMake edits; the module rules are checked by scripts/check_layering.py.
file(GLOB_RECURSE TAVA_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER TAVA_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(tava STATIC ${TAVA_SOURCES})
target_include_directories(tava PUBLIC include PRIVATE src)
target_link_libraries(tava
  PUBLIC Eigen3::Eigen
  PRIVATE tava_warnings yaml-cpp nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog
          ${OCTOMAP_LIBRARIES} OpenMP::OpenMP_CXX ZLIB::ZLIB PkgConfig::ZSTD)
target_include_directories(tava SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(tava PUBLIC EIGEN_MPL2_ONLY)
tava_batch_by_module(tava)

# The command line: apps/tava/*.cpp, one file per subcommand.
file(GLOB TAVA_APP_SOURCES CONFIGURE_DEPENDS apps/tava/*.cpp)
list(FILTER TAVA_APP_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_executable(tava_cli ${TAVA_APP_SOURCES})
set_target_properties(tava_cli PROPERTIES OUTPUT_NAME tava)
target_link_libraries(tava_cli PRIVATE tava tava_warnings CLI11::CLI11 nlohmann_json::nlohmann_json
                                       fmt::fmt spdlog::spdlog)

# Tests: one GoogleTest executable per module, from src/<module>/*_test.cpp.
enable_testing()
include(GoogleTest)
file(GLOB TAVA_MODULE_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
foreach(module_dir ${TAVA_MODULE_DIRS})
  if(NOT IS_DIRECTORY ${module_dir})
    continue()
  endif()
  get_filename_component(module ${module_dir} NAME)
  file(GLOB module_tests CONFIGURE_DEPENDS ${module_dir}/*_test.cpp)
  if(NOT module_tests)
    continue()
  endif()
  add_executable(tava_${module}_test ${module_tests})
  target_include_directories(tava_${module}_test PRIVATE src)
  target_include_directories(tava_${module}_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(tava_${module}_test PRIVATE tava tava_warnings GTest::gtest_main GTest::gmock
                        nlohmann_json::nlohmann_json yaml-cpp ${OCTOMAP_LIBRARIES} ZLIB::ZLIB
                        PkgConfig::ZSTD)
  target_compile_definitions(tava_${module}_test PRIVATE
    TAVA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(tava_${module}_test WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)
endforeach()

# The command line's contract (exit codes, output keys, files), run as a user would.
file(GLOB TAVA_APP_TESTS CONFIGURE_DEPENDS apps/tava/*_test.cpp)
add_executable(tava_cli_test ${TAVA_APP_TESTS})
target_include_directories(tava_cli_test PRIVATE src)
target_link_libraries(tava_cli_test PRIVATE tava tava_warnings GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(tava_cli_test PRIVATE
  TAVA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  TAVA_CLI_PATH="$<TARGET_FILE:tava_cli>")
add_dependencies(tava_cli_test tava_cli)
gtest_discover_tests(tava_cli_test WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60)

# A recorded mission read back by the MCAP project's own reader (npm @mcap/core, installed by
# scripts/setup from package-lock.json), its Foxglove schemas against npm @foxglove/schemas.
find_program(TAVA_NODE NAMES node)
if(TAVA_NODE)
  add_test(NAME recording_reads_back_in_mcap_core
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/mcap/record_and_check.sh
                   $<TARGET_FILE:tava_cli> ${CMAKE_CURRENT_BINARY_DIR}/check-recording
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# Exported fields against independent references computed by SciPy/NumPy.
find_program(TAVA_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TAVA_SYSTEM_PYTHON)
  add_test(NAME cli_export_matches_scipy
           COMMAND ${TAVA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_export.py
                   --tava $<TARGET_FILE:tava_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/check-export
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME cli_cluster_matches_scipy
           COMMAND ${TAVA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_cluster.py
                   --tava $<TARGET_FILE:tava_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/check-cluster
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME module_rules
           COMMAND ${TAVA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layering.py)
  # Ten missions to manual viewpoints sampled over the shipped scenarios, 3 s holds: each clean
  # or refused (`make validate` flies 200 viewpoints x 3 seeds).
  add_test(NAME cli_sampled_viewpoints_fly_safely
           COMMAND ${TAVA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/validate_viewpoints.py
                   --tava $<TARGET_FILE:tava_cli> --count 10 --seeds 1 --hold 3 --jobs 2
                   --out ${CMAKE_CURRENT_BINARY_DIR}/sampled-viewpoints/validation.md
                   --work ${CMAKE_CURRENT_BINARY_DIR}/sampled-viewpoints
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli_sampled_viewpoints_fly_safely PROPERTIES PROCESSORS 2 TIMEOUT 600)
endif()

if(TAVA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB TAVA_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  if(TAVA_BENCH_SOURCES)
    # Built by make bench only: benchmarks are not part of make build or make test.
    add_executable(tava_bench EXCLUDE_FROM_ALL ${TAVA_BENCH_SOURCES})
    target_include_directories(tava_bench PRIVATE src)
    target_link_libraries(tava_bench PRIVATE tava tava_warnings benchmark::benchmark
                          nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
    target_compile_definitions(tava_bench PRIVATE TAVA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()

if(TAVA_BUILD_FUZZ)
  file(GLOB TAVA_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/*_fuzz.cpp)
  foreach(fuzz_source ${TAVA_FUZZ_SOURCES})
    get_filename_component(fuzz_name ${fuzz_source} NAME_WE)
    add_executable(${fuzz_name} ${fuzz_source})
    target_include_directories(${fuzz_name} PRIVATE src)
    target_link_libraries(${fuzz_name} PRIVATE tava -fsanitize=fuzzer)
  endforeach()
endif()
