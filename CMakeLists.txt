cmake_minimum_required(VERSION 3.20)
project(bendrt VERSION 0.1.0 LANGUAGES CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# No code reads errno after a maths call; without it sqrt needs no library fallback and the
# maths builtins inline (1.3% of a render).
add_compile_options(-fno-math-errno)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Test data and assets extracted from Debian packages by scripts/setup.sh (outside the checkout).
if(DEFINED ENV{BENDRT_CACHE_DIR})
  set(BENDRT_DATA_DEFAULT "$ENV{BENDRT_CACHE_DIR}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(BENDRT_DATA_DEFAULT "$ENV{XDG_CACHE_HOME}/bendrt")
else()
  set(BENDRT_DATA_DEFAULT "$ENV{HOME}/.cache/bendrt")
endif()
set(BENDRT_DATA_DIR "${BENDRT_DATA_DEFAULT}" CACHE PATH "Packages extracted by scripts/setup.sh")

# --- dependencies (the design card's table) --------------------------------
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs video videoio optflow shape quality ximgproc)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Tests and benchmarks are built where their libraries are installed (scripts/setup.sh installs
# them for `test` and `bench`; the demo needs neither).
find_package(GTest)
find_package(benchmark QUIET)
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
# Boost.Random: Joe and Kuo's Sobol' direction numbers (header only).
find_package(Boost 1.71 REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_library(FFTW3F_THREADS_LIB fftw3f_threads REQUIRED)
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIB svm REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Link only the shared libraries a binary really uses (OpenCV alone brings ~200 otherwise).
add_link_options(-Wl,--as-needed)

# --- platform: loading libbendrt_heavy.so on demand (below editops, materials and renderer) ---
add_library(bendrt_platform STATIC platform/on_demand_library.cpp platform/cpu_features.cpp platform/executable_path.cpp
    platform/build_identity.cpp)
target_include_directories(bendrt_platform PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(bendrt_platform PUBLIC ${CMAKE_DL_LIBS})

# --- core: the ground floor (maths, sampling, errors, parameters, files, images, caches) -----
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(bendrt_core STATIC ${CORE_SOURCES})
target_include_directories(bendrt_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(bendrt_core PUBLIC bendrt_platform ZLIB::ZLIB OpenEXR::OpenEXR PNG::PNG Eigen3::Eigen)
# The modules the binary links directly; the rest of OpenCV (optflow, ximgproc, quality, shape,
# video, videoio, imgcodecs: ~250 libraries) and OpenImageIO load on demand from libbendrt_heavy.so.
set(BENDRT_OPENCV_LIGHT opencv_core opencv_imgproc)

# --- editops: pure functions over texture stacks; links neither renderer nor materials
file(GLOB_RECURSE EDITOPS_SOURCES CONFIGURE_DEPENDS editops/*.cpp)
add_library(bendrt_editops STATIC ${EDITOPS_SOURCES})
target_include_directories(bendrt_editops PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(bendrt_editops PUBLIC bendrt_core Eigen3::Eigen PkgConfig::FFTW3F ${FFTW3F_THREADS_LIB} TBB::tbb
    nlohmann_json::nlohmann_json ${BENDRT_OPENCV_LIGHT} ${LIBSVM_LIB})
target_include_directories(bendrt_editops PUBLIC ${LIBSVM_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

# --- materials: BSDFs, textures, measured-data classes ----------------------
file(GLOB_RECURSE MATERIALS_SOURCES CONFIGURE_DEPENDS materials/*.cpp)
add_library(bendrt_materials STATIC ${MATERIALS_SOURCES})
target_link_libraries(bendrt_materials PUBLIC bendrt_core bendrt_editops TBB::tbb Eigen3::Eigen ${BENDRT_OPENCV_LIGHT})

# --- renderer: scene, geometry, Embree, lights, cameras, film, integrators --
file(GLOB_RECURSE RENDERER_SOURCES CONFIGURE_DEPENDS
     renderer/scene/*.cpp renderer/shapes/*.cpp renderer/accel/*.cpp renderer/lights/*.cpp
     renderer/cameras/*.cpp renderer/film/*.cpp renderer/samplers/*.cpp
     renderer/integrators/*.cpp renderer/media/*.cpp renderer/render/*.cpp renderer/edits/*.cpp renderer/bake/*.cpp)
add_library(bendrt_renderer STATIC ${RENDERER_SOURCES})
target_link_libraries(bendrt_renderer PUBLIC bendrt_core bendrt_materials bendrt_editops
    embree TBB::tbb TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json Boost::headers ${BENDRT_OPENCV_LIGHT} ${LIBSVM_LIB})
target_include_directories(bendrt_renderer PUBLIC ${STB_INCLUDE_DIR} ${LIBSVM_INCLUDE_DIR})
target_compile_definitions(bendrt_renderer PRIVATE BENDRT_VERSION_STRING="${PROJECT_VERSION}")
# --- precompiled headers -----------------------------------------------------------
# Measured per translation unit (the .ninja_log of a cold build, 2 cores): parsing the standard
# library, the project's ground-floor headers and the big third-party headers (Eigen, OpenCV,
# embree, GoogleTest, OpenImageIO) was 30-80 % of most files' compile time, repeated in every
# file. Each library precompiles what most of its files include.
set(BENDRT_PCH_STD <algorithm> <array> <atomic> <cmath> <cstdint> <cstring> <filesystem> <fstream>
    <functional> <map> <memory> <mutex> <optional> <sstream> <string> <string_view> <unordered_map> <vector>)
target_precompile_headers(bendrt_core PRIVATE ${BENDRT_PCH_STD} "core/error.h" "core/vecmath.h")
target_precompile_headers(bendrt_editops PRIVATE ${BENDRT_PCH_STD} <tbb/parallel_for.h> "editops/texture_stack.h")
target_precompile_headers(bendrt_materials PRIVATE ${BENDRT_PCH_STD} <tbb/parallel_for.h> "core/color.h"
    "core/error.h" "core/transform.h" "core/vecmath.h" "materials/editable_data.h" "materials/textures/texture.h")
target_precompile_headers(bendrt_renderer PRIVATE ${BENDRT_PCH_STD} <embree3/rtcore.h> <tbb/parallel_for.h>
    "core/color.h" "core/error.h" "core/paramdict.h" "core/transform.h" "core/vecmath.h" "materials/editable_data.h")

# The RGB-to-spectrum coefficient tables (Jakob and Hanika 2019), fitted at build time by our
# own Gauss-Newton optimiser and embedded in the core library by an .incbin.
add_executable(bendrt_make_rgb_spectrum_tables tools/make_rgb_spectrum_tables.cpp core/rgb_to_spectrum_fit.cpp
    core/cie_data.cpp core/color_space.cpp)
target_include_directories(bendrt_make_rgb_spectrum_tables PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(bendrt_make_rgb_spectrum_tables PRIVATE TBB::tbb Eigen3::Eigen)
set(RGB_SPECTRUM_TABLES ${CMAKE_BINARY_DIR}/generated/rgb_spectrum_tables.bin)
# The sanitizer trees (scripts/common.sh) take the Release tree's tables: the fit is deterministic,
# and under a sanitizer it takes minutes (its own tests run there all the same).
set(BENDRT_FITTED_SPECTRUM_TABLES "" CACHE FILEPATH "Tables fitted by another build tree, copied instead of fitting")
if(BENDRT_FITTED_SPECTRUM_TABLES AND EXISTS ${BENDRT_FITTED_SPECTRUM_TABLES})
  add_custom_command(OUTPUT ${RGB_SPECTRUM_TABLES}
      COMMAND ${CMAKE_COMMAND} -E copy ${BENDRT_FITTED_SPECTRUM_TABLES} ${RGB_SPECTRUM_TABLES}
      DEPENDS ${BENDRT_FITTED_SPECTRUM_TABLES} COMMENT "Copying the RGB-to-spectrum tables")
else()
  add_custom_command(OUTPUT ${RGB_SPECTRUM_TABLES}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
      COMMAND bendrt_make_rgb_spectrum_tables ${RGB_SPECTRUM_TABLES}
      DEPENDS bendrt_make_rgb_spectrum_tables COMMENT "Fitting the RGB-to-spectrum tables (sRGB, DCI-P3, Rec.2020, ACES2065-1)")
endif()
# file(CONFIGURE) rewrites the file only when its text changes, so a re-configure (every
# scripts/build.sh) does not rebuild the core library and re-bake the assets.
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/rgb_spectrum_tables.S CONTENT
"    .section .rodata
    .balign 16
    .global bendrt_rgb_spectrum_tables
bendrt_rgb_spectrum_tables:
    .incbin \"${RGB_SPECTRUM_TABLES}\"
    .global bendrt_rgb_spectrum_tables_end
bendrt_rgb_spectrum_tables_end:
    .section .note.GNU-stack,\"\",@progbits
" @ONLY)
set_source_files_properties(${CMAKE_BINARY_DIR}/generated/rgb_spectrum_tables.S PROPERTIES OBJECT_DEPENDS ${RGB_SPECTRUM_TABLES})
target_sources(bendrt_core PRIVATE ${CMAKE_BINARY_DIR}/generated/rgb_spectrum_tables.S)

# The pmj02bn sampler's point sets and blue-noise textures, generated at build time.
add_executable(bendrt_make_sampler_tables tools/make_sampler_tables.cpp renderer/samplers/pmj02_construction.cpp
    renderer/samplers/blue_noise_construction.cpp)
target_include_directories(bendrt_make_sampler_tables PRIVATE ${CMAKE_SOURCE_DIR})
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/generated/sampler_tables.cpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated
    COMMAND bendrt_make_sampler_tables ${CMAKE_BINARY_DIR}/generated/sampler_tables.cpp
    DEPENDS bendrt_make_sampler_tables COMMENT "Generating the pmj02bn point sets and blue-noise textures")
target_sources(bendrt_renderer PRIVATE ${CMAKE_BINARY_DIR}/generated/sampler_tables.cpp)

# The default demo scene is embedded in the binary so `bendrt render` works anywhere.
file(READ ${CMAKE_SOURCE_DIR}/scenes/demo.pbrt DEMO_SCENE_TEXT)
configure_file(cli/embedded_scene.h.in ${CMAKE_BINARY_DIR}/generated/embedded_scene.h @ONLY)

# --- libbendrt_heavy.so: OpenImageIO and the slow-loading OpenCV modules, opened on demand ------
add_library(bendrt_heavy MODULE plugins/bendrt_heavy.cpp)
target_include_directories(bendrt_heavy PRIVATE ${CMAKE_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bendrt_heavy PRIVATE OpenImageIO::OpenImageIO ${OpenCV_LIBS})
set_target_properties(bendrt_heavy PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- the studio (studio/): `bendrt studio`'s HTTP server (Debian's cpp-httplib) and its page,
# whose files (studio/page) are embedded as string literals.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB STUDIO_PAGE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/studio/page/*)
string(REPLACE ";" "|" STUDIO_PAGE_LIST "${STUDIO_PAGE_FILES}")
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/generated/studio_page.cpp
    COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/generated/studio_page.cpp -DFILES=${STUDIO_PAGE_LIST}
            -P ${CMAKE_SOURCE_DIR}/studio/embed_page.cmake
    DEPENDS ${STUDIO_PAGE_FILES} ${CMAKE_SOURCE_DIR}/studio/embed_page.cmake COMMENT "Embedding the studio's page" VERBATIM)
file(GLOB STUDIO_SOURCES CONFIGURE_DEPENDS studio/*.cpp)
add_library(bendrt_studio STATIC ${STUDIO_SOURCES} ${CMAKE_BINARY_DIR}/generated/studio_page.cpp)
target_link_libraries(bendrt_studio PUBLIC bendrt_renderer PkgConfig::HTTPLIB)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(bendrt ${CLI_SOURCES})
target_include_directories(bendrt PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(bendrt PRIVATE BENDRT_VERSION="${PROJECT_VERSION}")
target_link_libraries(bendrt PRIVATE bendrt_renderer bendrt_studio CLI11::CLI11)
add_dependencies(bendrt bendrt_heavy)
# Every command file includes CLI11, whose header defines its validators in each translation
# unit: ~7 s of compiling per file. Compiled as two unity files instead (measured: the 13 files
# took 150 s of the 870 s a cold Release build compiles).
set_target_properties(bendrt PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)

# --- the Python module (python/): <build>/python/bendrt, `PYTHONPATH=build/python python3` -----
# Built against Debian's python3 (numpy and pytest come from its packages), not whatever python3
# comes first on PATH. Off in the sanitizer builds (a sanitized extension needs a preloaded runtime).
option(BENDRT_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(BENDRT_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  if(Python_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
if(BENDRT_PYTHON AND pybind11_FOUND)
  set(PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/bendrt)
  file(GLOB PY_MODULE_SOURCES CONFIGURE_DEPENDS python/*.cpp)
  pybind11_add_module(bendrt_python MODULE NO_EXTRAS ${PY_MODULE_SOURCES})
  set_target_properties(bendrt_python PROPERTIES OUTPUT_NAME _bendrt LIBRARY_OUTPUT_DIRECTORY ${PY_PACKAGE_DIR})
  target_include_directories(bendrt_python PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(bendrt_python PRIVATE bendrt_renderer)
  target_compile_definitions(bendrt_python PRIVATE BENDRT_VERSION_STRING="${PROJECT_VERSION}")
  # The package's Python half beside the extension, and where the module finds what the CLI finds
  # next to its executable (the heavy library, the scene assets, the executable itself).
  file(GLOB PY_PACKAGE_SOURCES CONFIGURE_DEPENDS python/bendrt/*.py)
  foreach(f ${PY_PACKAGE_SOURCES})
    get_filename_component(n ${f} NAME)
    configure_file(${f} ${PY_PACKAGE_DIR}/${n} COPYONLY)
  endforeach()
  file(GENERATE OUTPUT ${PY_PACKAGE_DIR}/_paths.py CONTENT
"# Generated by CMake: where this build keeps what the module needs.
BENDRT_EXECUTABLE = '$<TARGET_FILE:bendrt>'
BENDRT_HEAVY_LIBRARY = '$<TARGET_FILE:bendrt_heavy>'
BENDRT_SCENES_DIR = '${CMAKE_BINARY_DIR}/scenes'
")
  add_dependencies(bendrt_python bendrt bendrt_heavy)
  set(BENDRT_PYTHON_BUILT ON)
endif()

# --- libFuzzer targets (scripts/fuzz.sh and scripts/sanitize.sh build them with clang) -----
option(BENDRT_FUZZ "Also build the libFuzzer targets in fuzz/ (clang; see scripts/fuzz.sh)" OFF)
if(BENDRT_FUZZ)
  file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/fuzz_*.cpp)
  foreach(src ${FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE bendrt_renderer OpenImageIO::OpenImageIO)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND FUZZ_TARGETS ${name})
  endforeach()
  add_custom_target(fuzz_targets DEPENDS ${FUZZ_TARGETS} bendrt_heavy)
endif()

# --- scene assets: procedural SVBRDFs (bendrt matgen) and an environment map --------
# Written into the build tree (<build>/scenes/assets), never the checkout: bendrt finds them through
# its asset search path (core/file_path.h: <executable's directory>/scenes), so scenes/*.pbrt name
# them as "assets/...", a read-only checkout builds, and each build tree has its own.
option(BENDRT_ASSETS "Generate the scene assets in <build>/scenes/assets" ON)
set(ASSET_DIR ${CMAKE_BINARY_DIR}/scenes/assets)
set(SCENE_ASSETS ${ASSET_DIR}/sky.exr)
# Each asset is remade when the code that makes it changes: the libraries and the command's own
# source, not the bendrt executable, which a change to any other command relinks (COMMAND bendrt
# alone only orders the build).
set(ASSET_CODE bendrt_renderer bendrt_materials bendrt_editops bendrt_core bendrt_platform bendrt_heavy cli/main.cpp)
foreach(pattern mesh knit steel leather tiles)
  add_custom_command(OUTPUT ${ASSET_DIR}/${pattern}.exr
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ASSET_DIR}
    COMMAND bendrt matgen ${pattern} --quiet --size 256 --mm-per-texel 0.1 -o ${ASSET_DIR}/${pattern}.exr
    BYPRODUCTS ${ASSET_DIR}/${pattern}.mask.png ${ASSET_DIR}/${pattern}.strokes.png ${ASSET_DIR}/${pattern}.json
    DEPENDS ${ASSET_CODE} cli/matgen_command.cpp COMMENT "matgen ${pattern}")
  list(APPEND SCENE_ASSETS ${ASSET_DIR}/${pattern}.exr)
endforeach()
# Baked BTFs of two of them (small: the tests load every scene; leather finer, for bending).
foreach(spec "knit;32" "leather;64")
  list(GET spec 0 pattern)
  list(GET spec 1 size)
  add_custom_command(OUTPUT ${ASSET_DIR}/${pattern}.btf
    COMMAND bendrt btf bake ${ASSET_DIR}/${pattern}.exr -o ${ASSET_DIR}/${pattern}.btf --size ${size}
            --components 40,16,16 --quiet
    DEPENDS ${ASSET_CODE} cli/btf_command.cpp ${ASSET_DIR}/${pattern}.exr COMMENT "btf bake ${pattern}")
  list(APPEND SCENE_ASSETS ${ASSET_DIR}/${pattern}.btf)
endforeach()
# A NanoVDB smoke plume for scenes/pbrt-nanovdb.pbrt, converted from its uniformgrid source.
add_custom_command(OUTPUT ${ASSET_DIR}/plume.nvdb
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ASSET_DIR}
  COMMAND bendrt nanovdb convert ${CMAKE_SOURCE_DIR}/scenes/nanovdb/plume-grid.pbrt --medium plume -o ${ASSET_DIR}/plume.nvdb
  DEPENDS ${ASSET_CODE} cli/nanovdb_command.cpp scenes/nanovdb/plume-grid.pbrt COMMENT "nanovdb plume")
list(APPEND SCENE_ASSETS ${ASSET_DIR}/plume.nvdb)
add_custom_command(OUTPUT ${ASSET_DIR}/sky.exr
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ASSET_DIR}
  COMMAND ${CMAKE_COMMAND}
    -DHDR=${BENDRT_DATA_DIR}/blender-data/usr/share/blender/datafiles/studiolights/world/courtyard.exr
    -DOUT=${ASSET_DIR}/sky.exr -DBENDRT=$<TARGET_FILE:bendrt> -P ${CMAKE_SOURCE_DIR}/scripts/sky_asset.cmake
  DEPENDS ${ASSET_CODE} cli/envmap_command.cpp scripts/sky_asset.cmake COMMENT "environment map")
if(BENDRT_ASSETS)
  add_custom_target(scene_assets ALL DEPENDS ${SCENE_ASSETS})
else()
  add_custom_target(scene_assets)
endif()

# --- tests ------------------------------------------------------------------
enable_testing()
if(GTest_FOUND)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
# Two test programs. CTest starts one process per test, and a program that links OpenImageIO
# spends ~0.45 s of each start in the dynamic linker (~260 libraries): the files that use OIIO
# as their independent reference (those that include it) are bendrt_oiio_tests, the rest
# bendrt_tests, which starts in ~0.05 s.
set(TEST_COMMON_SOURCES ${CMAKE_SOURCE_DIR}/tests/test_util.cpp ${CMAKE_SOURCE_DIR}/tests/chi2.cpp)
list(REMOVE_ITEM TEST_SOURCES ${TEST_COMMON_SOURCES})
set(OIIO_TEST_SOURCES)
set(LIGHT_TEST_SOURCES)
# BENDRT_TEST_FILES (a list of test file names without .cpp) builds only those: the
# ThreadSanitizer build (scripts/tsan.sh) compiles the tests of concurrent code alone.
set(BENDRT_TEST_FILES "" CACHE STRING "Only these test files (names without .cpp; empty: all)")
foreach(src ${TEST_SOURCES})
  get_filename_component(test_name ${src} NAME_WE)
  if(BENDRT_TEST_FILES AND NOT test_name IN_LIST BENDRT_TEST_FILES)
    continue()
  endif()
  file(STRINGS ${src} uses_oiio REGEX "#include <OpenImageIO/")
  if(uses_oiio)
    list(APPEND OIIO_TEST_SOURCES ${src})
  else()
    list(APPEND LIGHT_TEST_SOURCES ${src})
  endif()
endforeach()
add_library(bendrt_test_util OBJECT ${TEST_COMMON_SOURCES})
target_link_libraries(bendrt_test_util PUBLIC bendrt_renderer bendrt_studio GTest::gtest)
target_compile_definitions(bendrt_test_util PUBLIC
    BENDRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    BENDRT_BINARY="$<TARGET_FILE:bendrt>"
    BENDRT_TESTDATA_DIR="${BENDRT_DATA_DIR}"
    BENDRT_ASSET_DIR="${ASSET_DIR}")
include(GoogleTest)
# GoogleTest and the helpers' headers (the renderer's scene, film and render loop) precompiled for
# every test file; OpenImageIO too in the reference tests.
set(bendrt_tests_SOURCES ${LIGHT_TEST_SOURCES})
set(bendrt_tests_LIBS)
set(bendrt_tests_PCH)
set(bendrt_oiio_tests_SOURCES ${OIIO_TEST_SOURCES})
set(bendrt_oiio_tests_LIBS OpenImageIO::OpenImageIO)
set(bendrt_oiio_tests_PCH <OpenImageIO/imageio.h>)
add_custom_target(bendrt_all_tests)
foreach(t bendrt_tests bendrt_oiio_tests)
  if(NOT ${t}_SOURCES)
    continue()
  endif()
  add_executable(${t} ${${t}_SOURCES})
  target_link_libraries(${t} PRIVATE bendrt_test_util ${${t}_LIBS} GTest::gtest_main)
  target_precompile_headers(${t} PRIVATE <gtest/gtest.h> ${${t}_PCH} ${BENDRT_PCH_STD} "tests/test_util.h")
  # The test files at -O1: 30-40 % less compile time than -O3 (GoogleTest's macros expand to much
  # code), and their work is in the libraries, which stay at -O3.
  target_compile_options(${t} PRIVATE -O1)
  add_dependencies(${t} bendrt bendrt_heavy scene_assets)
  add_dependencies(bendrt_all_tests ${t})
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
# The studio's tests: its HTTP server through pytest (Debian's python3, standard library only),
# and its page in headless Chromium through Node.js and puppeteer-core (scripts/setup.sh full
# installs it into ${BENDRT_DATA_DIR}/npm-studio; the test is in the full run only).
if(GTest_FOUND AND NOT BENDRT_TEST_FILES)
  set(STUDIO_TEST_ENV "BENDRT_EXECUTABLE=$<TARGET_FILE:bendrt>;BENDRT_SOURCE_DIR=${CMAKE_SOURCE_DIR};BENDRT_NODE_PREFIX=${BENDRT_DATA_DIR}/npm-studio")
  add_test(NAME Studio.test_studio_http COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/studio/test_studio_http.py)
  add_test(NAME Studio.browser COMMAND node ${CMAKE_SOURCE_DIR}/tests/studio/browser_test.mjs)
  set_tests_properties(Studio.test_studio_http Studio.browser PROPERTIES TIMEOUT 600 ENVIRONMENT "${STUDIO_TEST_ENV}")
endif()
# The Python module's tests (pytest from Debian's python3-pytest), one CTest test per file.
if(BENDRT_PYTHON_BUILT AND NOT BENDRT_TEST_FILES)
  add_dependencies(bendrt_all_tests bendrt_python)
  file(GLOB PY_TESTS CONFIGURE_DEPENDS tests/python/test_*.py)
  foreach(f ${PY_TESTS})
    get_filename_component(n ${f} NAME_WE)
    add_test(NAME Python.${n} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f})
    set_tests_properties(Python.${n} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BENDRT_SOURCE_DIR=${CMAKE_SOURCE_DIR};BENDRT_ASSET_DIR=${ASSET_DIR}")
  endforeach()
endif()

endif()

# --- benchmarks ---------------------------------------------------------------
# The pbrt-v4 comparison needs only the project (it runs both renderers as processes).
add_executable(bendrt_pbrt_agreement bench/pbrt_agreement/pbrt_agreement.cpp)
target_link_libraries(bendrt_pbrt_agreement PRIVATE bendrt_core)
add_dependencies(bendrt_pbrt_agreement bendrt)
target_compile_definitions(bendrt_pbrt_agreement PRIVATE BENDRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    BENDRT_BINARY="$<TARGET_FILE:bendrt>")
if(benchmark_FOUND)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
add_executable(bendrt_bench ${BENCH_SOURCES})
target_link_libraries(bendrt_bench PRIVATE bendrt_renderer ${OpenCV_LIBS} benchmark::benchmark)
add_dependencies(bendrt_bench bendrt_heavy)
target_compile_definitions(bendrt_bench PRIVATE BENDRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BENDRT_BINARY="$<TARGET_FILE:bendrt>"
    BENDRT_ASSET_DIR="${ASSET_DIR}")
endif()
