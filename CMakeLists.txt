cmake_minimum_required(VERSION 3.16)
# The version has one source, Cargo.toml; the header's RIGID_VERSION_* macros,
# the soname, the package version and rigid.pc all follow it.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/Cargo.toml" RIGID_CARGO_VERSION REGEX "^version = \"[0-9]+\\.[0-9]+\\.[0-9]+\"$" LIMIT_COUNT 1)
string(REGEX REPLACE "^version = \"(.*)\"$" "\\1" RIGID_CARGO_VERSION "${RIGID_CARGO_VERSION}")
project(rigid VERSION ${RIGID_CARGO_VERSION} LANGUAGES C CXX)

# rigid is built by cargo; CMake drives it and exposes imported targets:
#   rigid::rigid  (shared, librigid.so with soname librigid.so.0.<minor>)
#   rigid::static (librigid.a)
# The tests are built by default only when rigid is the top-level project,
# not as a subproject (add_subdirectory, FetchContent).
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(RIGID_TOP_LEVEL ON)
else()
  set(RIGID_TOP_LEVEL OFF)
endif()
option(RIGID_BUILD_TESTS "Build the C/C++ tests (the MRPT comparisons need mrpt-poses and Eigen3)" ${RIGID_TOP_LEVEL})
option(RIGID_SANITIZE "Build the C/C++ tests with gcc's AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIGID_VALGRIND "Also run every C/C++ test under valgrind --error-exitcode=1" OFF)

find_program(CARGO cargo REQUIRED)
set(RIGID_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo" CACHE PATH "cargo --target-dir for the library build")
set(RIGID_LIB_DIR "${RIGID_CARGO_TARGET_DIR}/release")
set(RIGID_SONAME "librigid.so.${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
file(GLOB_RECURSE RIGID_RUST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs")

# Build paths are kept out of the binaries (panic messages name source files):
# cargo's home for every crate (the same flags in every build, python/setup.py
# included, so that all of them share the dependencies' artifacts), and this
# source directory for rigid alone (cargo rustc's own flags).
if(DEFINED ENV{CARGO_HOME})
  set(RIGID_CARGO_HOME "$ENV{CARGO_HOME}")
else()
  set(RIGID_CARGO_HOME "$ENV{HOME}/.cargo")
endif()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/cargo-config.toml"
  "build.rustflags = ['--remap-path-prefix=${RIGID_CARGO_HOME}=cargo']\n")
add_custom_command(
  OUTPUT "${RIGID_LIB_DIR}/librigid.a"
  COMMAND "${CARGO}" rustc --release --locked --lib --target-dir "${RIGID_CARGO_TARGET_DIR}" --config "${CMAKE_CURRENT_BINARY_DIR}/cargo-config.toml"
          -- "--remap-path-prefix=${CMAKE_CURRENT_SOURCE_DIR}=rigid"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  DEPENDS ${RIGID_RUST_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
          "${CMAKE_CURRENT_SOURCE_DIR}/build.rs"
  COMMENT "cargo build --release (librigid)"
  USES_TERMINAL)

# The libraries as installed, made from cargo's staticlib by
# cmake/rigid_libs.cmake (exports rigid_* alone, a version script on the .so),
# staged in the build tree with the .so's two links, so that the tests use
# what is installed and all three names are listed in install_manifest.txt.
set(RIGID_STAGE "${CMAKE_CURRENT_BINARY_DIR}/stage")
set(RIGID_REAL "librigid.so.${PROJECT_VERSION}")
configure_file(cmake/rigid.map.in rigid.map @ONLY)
add_custom_command(
  OUTPUT "${RIGID_STAGE}/librigid.a" "${RIGID_STAGE}/${RIGID_REAL}" "${RIGID_STAGE}/${RIGID_SONAME}" "${RIGID_STAGE}/librigid.so"
  COMMAND ${CMAKE_COMMAND} "-DIN=${RIGID_LIB_DIR}/librigid.a" "-DOUT=${RIGID_STAGE}"
          "-DMAP=${CMAKE_CURRENT_BINARY_DIR}/rigid.map" "-DSONAME=${RIGID_SONAME}" "-DREAL=${RIGID_REAL}"
          "-DLD=${CMAKE_LINKER}" "-DOBJCOPY=${CMAKE_OBJCOPY}" "-DNM=${CMAKE_NM}" "-DAR=${CMAKE_AR}" "-DCC=${CMAKE_C_COMPILER}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/rigid_libs.cmake"
  DEPENDS "${RIGID_LIB_DIR}/librigid.a" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/rigid_libs.cmake" "${CMAKE_CURRENT_BINARY_DIR}/rigid.map"
  COMMENT "librigid.a and librigid.so: rigid_* exports only")
add_custom_target(rigid_cargo ALL DEPENDS "${RIGID_STAGE}/librigid.a" "${RIGID_STAGE}/${RIGID_REAL}")

find_package(Threads REQUIRED)
add_library(rigid_static STATIC IMPORTED GLOBAL)
set_target_properties(rigid_static PROPERTIES
  IMPORTED_LOCATION "${RIGID_STAGE}/librigid.a"
  INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include"
  INTERFACE_LINK_LIBRARIES "Threads::Threads;${CMAKE_DL_LIBS};m")
add_dependencies(rigid_static rigid_cargo)
add_library(rigid::static ALIAS rigid_static)

add_library(rigid_shared SHARED IMPORTED GLOBAL)
set_target_properties(rigid_shared PROPERTIES
  IMPORTED_LOCATION "${RIGID_STAGE}/${RIGID_SONAME}"
  IMPORTED_SONAME "${RIGID_SONAME}"
  INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include")
add_dependencies(rigid_shared rigid_cargo)
add_library(rigid::rigid ALIAS rigid_shared)

# The example: a C program using the shared library.
add_executable(rigid_example c_tests/example.c)
set_target_properties(rigid_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(rigid_example PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(rigid_example PRIVATE rigid::rigid m)

# rigid-optimize: the pose-graph optimizer over the C ABI (installed).
add_executable(rigid-optimize tools/rigid-optimize.c)
set_target_properties(rigid-optimize PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(rigid-optimize PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(rigid-optimize PRIVATE rigid::static)

# Installation: libraries, header, pkg-config file and CMake package.
include(GNUInstallDirs)
# rigid-optimize is its own component (the rigid-tools package): librigid0
# holds the shared library alone.
install(PROGRAMS "$<TARGET_FILE:rigid-optimize>" DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT tools)
# Two components, packaged as librigid0 (runtime) and librigid-dev.
install(FILES "${RIGID_STAGE}/${RIGID_REAL}" "${RIGID_STAGE}/${RIGID_SONAME}"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime)
install(FILES "${RIGID_STAGE}/librigid.so" "${RIGID_STAGE}/librigid.a"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
# `cmake --install --strip` (and CPack): the libraries are not install(TARGETS),
# so the strip is run here; the debug info and the symbol table go.
foreach(_rigid_strip IN ITEMS "runtime;${RIGID_REAL};--strip-unneeded" "development;librigid.a;--strip-debug")
  list(GET _rigid_strip 0 _component)
  list(GET _rigid_strip 1 _file)
  list(GET _rigid_strip 2 _how)
  install(CODE "
    if(CMAKE_INSTALL_DO_STRIP)
      execute_process(COMMAND \"${CMAKE_STRIP}\" ${_how}
        \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/${_file}\" COMMAND_ERROR_IS_FATAL ANY)
    endif()" COMPONENT ${_component})
endforeach()
install(FILES include/rigid.h include/rigid.hpp include/rigid_mrpt.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT development)
# The .pc finds the prefix from its own folder, however deep the libdir is
# (lib, lib64, lib/x86_64-linux-gnu): relocatable under any prefix or DESTDIR.
file(RELATIVE_PATH RIGID_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" RIGID_PC_TO_PREFIX "${RIGID_PC_TO_PREFIX}")
configure_file(cmake/rigid.pc.in rigid.pc @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rigid.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig" COMPONENT development)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/rigidConfig.cmake.in rigidConfig.cmake
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rigid")
write_basic_package_version_file(rigidConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rigidConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/rigidConfigVersion.cmake"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rigid" COMPONENT development)

# Debian packages (cpack -G DEB), made only when rigid is the top-level project.
if(RIGID_TOP_LEVEL)
  set(CPACK_PACKAGE_NAME rigid)
  set(CPACK_PACKAGE_VENDOR rigid)
  set(CPACK_PACKAGE_CONTACT "rigid developers <rigid@localhost>")
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SE(3) rigid-body transforms with a C ABI, mirroring MRPT's CPose3D")
  set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
  set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
  set(CPACK_GENERATOR DEB)
  set(CPACK_STRIP_FILES ON)
  set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(CPACK_COMPONENTS_ALL runtime development tools)
  set(CPACK_DEB_COMPONENT_INSTALL ON)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION libs)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME librigid0)
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
  set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
  set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME librigid-dev)
  set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
  set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "librigid0 (= ${PROJECT_VERSION})")
  # rigid.hpp and rigid_mrpt.hpp (the C++ face) are built on Eigen; rigid.h needs nothing.
  set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_RECOMMENDS "libeigen3-dev (>= 3.3)")
  set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME rigid-tools)
  set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_TOOLS_PACKAGE_SHLIBDEPS ON)
  set(CPACK_COMPONENT_TOOLS_DESCRIPTION "rigid's command-line tools.\nThis package holds rigid-optimize, a g2o and TORO 3D pose-graph optimizer (statically linked).")
  set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "rigid mirrors MRPT 2.5.8's CPose3D, CPose3DQuat and CQuaternion.\nThis package holds the shared library librigid.so.${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}.")
  set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "rigid mirrors MRPT 2.5.8's CPose3D, CPose3DQuat and CQuaternion.\nThis package holds rigid.h, librigid.a, the CMake package rigid and rigid.pc.")
  include(CPack)
endif()

if(RIGID_BUILD_TESTS)
  enable_testing()
  set(RIGID_TEST_FLAGS -Wall -Wextra -Werror)
  set(RIGID_TEST_LINK_FLAGS)
  # The benchmarks are built with the tests but are not tests: a sanitized
  # tree leaves them out of its default build.
  set(RIGID_BENCH_ALL)
  if(RIGID_SANITIZE)
    set(RIGID_BENCH_ALL EXCLUDE_FROM_ALL)
    list(APPEND RIGID_TEST_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    list(APPEND RIGID_TEST_LINK_FLAGS -fsanitize=address,undefined)
  endif()

  function(rigid_add_test name)
    add_test(NAME ${name} COMMAND ${name})
    if(RIGID_VALGRIND)
      find_program(VALGRIND valgrind REQUIRED)
      add_test(NAME valgrind_${name}
               COMMAND ${VALGRIND} --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite
                       --quiet $<TARGET_FILE:${name}>)
    endif()
  endfunction()

  # Strict-C99 API tests, against the static and the shared library, and
  # as C11 (where the header's layout static_asserts are compiled).
  foreach(kind static shared c11)
    add_executable(api_test_${kind} c_tests/api_test.c)
    set_target_properties(api_test_${kind} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(api_test_${kind} PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
    target_link_options(api_test_${kind} PRIVATE ${RIGID_TEST_LINK_FLAGS})
    rigid_add_test(api_test_${kind})
  endforeach()
  set_target_properties(api_test_c11 PROPERTIES C_STANDARD 11)
  target_link_libraries(api_test_static PRIVATE rigid::static m)
  target_link_libraries(api_test_shared PRIVATE rigid::rigid m)
  target_link_libraries(api_test_c11 PRIVATE rigid::static m)
  # rigid.h compiles warning-free as C++17 (built, not run).
  add_library(header_cpp17 OBJECT c_tests/header_cpp17.cpp)
  set_target_properties(header_cpp17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(header_cpp17 PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
  target_include_directories(header_cpp17 PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/include")
  rigid_add_test(rigid_example)

  # The least-squares handle (its statuses against their lists, generated
  # with the ABI table below), and rigid-optimize on a generated sphere
  # (2,500 poses) read as g2o and as TORO without vertices.
  add_executable(problem_test c_tests/problem_test.c "${CMAKE_CURRENT_BINARY_DIR}/abi_handles.h")
  target_include_directories(problem_test PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  set_target_properties(problem_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(problem_test PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
  target_link_options(problem_test PRIVATE ${RIGID_TEST_LINK_FLAGS})
  target_link_libraries(problem_test PRIVATE rigid::rigid m)
  rigid_add_test(problem_test)
  # rigid::Problem, the handle's C++ face (rigid.hpp needs Eigen).
  find_package(Eigen3 CONFIG)
  if(Eigen3_FOUND)
    add_executable(problem_cpp c_tests/problem_cpp.cpp)
    set_target_properties(problem_cpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(problem_cpp PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
    target_link_options(problem_cpp PRIVATE ${RIGID_TEST_LINK_FLAGS})
    target_link_libraries(problem_cpp PRIVATE rigid::static Eigen3::Eigen)
    rigid_add_test(problem_cpp)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME rigid_optimize
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_rigid_optimize.sh" $<TARGET_FILE:rigid-optimize>
                   "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_pose_graph.py")

  # The ABI contract of every export and its documented statuses, driven from
  # the table generated out of the header (no valgrind run: ~4e5 calls).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/abi_table.h" "${CMAKE_CURRENT_BINARY_DIR}/abi_handles.h"
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_abi_table.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h" "${CMAKE_CURRENT_BINARY_DIR}/abi_table.h"
            "${CMAKE_CURRENT_BINARY_DIR}/abi_handles.h"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_abi_table.py" "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h")
  add_executable(abi_contract c_tests/abi_contract.c "${CMAKE_CURRENT_BINARY_DIR}/abi_table.h")
  set_target_properties(abi_contract PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_include_directories(abi_contract PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  target_compile_options(abi_contract PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
  target_link_options(abi_contract PRIVATE ${RIGID_TEST_LINK_FLAGS})
  target_link_libraries(abi_contract PRIVATE rigid::static m)
  add_test(NAME abi_contract COMMAND abi_contract)

  find_package(mrpt-poses CONFIG)
  find_package(Eigen3 CONFIG)
  if(mrpt-poses_FOUND AND Eigen3_FOUND)
    foreach(family cpose3d cpose3dquat cquaternion conversions lie pdf text interp average)
      add_executable(mrpt_${family} c_tests/mrpt/mrpt_${family}.cpp)
      set_target_properties(mrpt_${family} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
      target_compile_options(mrpt_${family} PRIVATE ${RIGID_TEST_FLAGS} -Wno-deprecated-declarations)
      target_link_options(mrpt_${family} PRIVATE ${RIGID_TEST_LINK_FLAGS})
      target_link_libraries(mrpt_${family} PRIVATE rigid::static mrpt::poses Eigen3::Eigen quadmath)
      rigid_add_test(mrpt_${family})
      if(RIGID_VALGRIND)
        set_tests_properties(valgrind_mrpt_${family} PROPERTIES ENVIRONMENT RIGID_TEST_CASES=500)
      endif()
    endforeach()
    # The drop-in proof: one program against MRPT and against rigid.hpp, the
    # outputs compared (scripts/compare_dropin.py).
    add_executable(dropin_mrpt c_tests/dropin/dropin.cpp)
    target_compile_definitions(dropin_mrpt PRIVATE RIGID_DROPIN_MRPT)
    target_compile_options(dropin_mrpt PRIVATE -Wno-array-bounds)  # a gcc 12 false positive inside MRPT's CMatrixFixed
    target_link_libraries(dropin_mrpt PRIVATE mrpt::poses)
    add_executable(dropin_rigid c_tests/dropin/dropin.cpp)
    target_link_libraries(dropin_rigid PRIVATE rigid::static Eigen3::Eigen)
    foreach(t dropin_mrpt dropin_rigid)
      set_target_properties(${t} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
      target_compile_options(${t} PRIVATE ${RIGID_TEST_FLAGS} -Wno-deprecated-declarations)
      target_link_options(${t} PRIVATE ${RIGID_TEST_LINK_FLAGS})
    endforeach()
    add_test(NAME dropin COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_dropin.py"
                                 $<TARGET_FILE:dropin_mrpt> $<TARGET_FILE:dropin_rigid>)
    # rigid.hpp's MRPT face where there is no MRPT output to compare: its checks,
    # the random generator's moments, the switch header rigid_mrpt.hpp.
    add_executable(hpp_face c_tests/dropin/hpp_face.cpp)
    set_target_properties(hpp_face PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(hpp_face PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
    target_link_options(hpp_face PRIVATE ${RIGID_TEST_LINK_FLAGS})
    target_link_libraries(hpp_face PRIVATE rigid::static Eigen3::Eigen)
    rigid_add_test(hpp_face)
    # What rigid.hpp adds over the C calls (not a test: scripts/bench.sh runs it).
    add_executable(bench_hpp ${RIGID_BENCH_ALL} c_tests/dropin/bench_hpp.cpp)
    set_target_properties(bench_hpp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(bench_hpp PRIVATE -O2)
    target_link_libraries(bench_hpp PRIVATE rigid::static Eigen3::Eigen)
    # rigid, MRPT and Eigen near each singularity, against mpmath references
    # (its CSV is plotted by scripts/docs.sh).
    # The pose-graph comparison with MRPT's graphslam and Ceres
    # (scripts/solver_bench.sh), when both are installed.
    find_package(mrpt-graphslam CONFIG QUIET)
    find_package(Ceres QUIET)
    if(mrpt-graphslam_FOUND AND Ceres_FOUND)
      add_executable(pose_graph_peers ${RIGID_BENCH_ALL} benches/pose_graph_peers.cpp)
      set_target_properties(pose_graph_peers PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
      target_compile_options(pose_graph_peers PRIVATE -O2 -Wno-deprecated-declarations)
      target_link_libraries(pose_graph_peers PRIVATE rigid::static mrpt::graphslam Ceres::ceres Eigen3::Eigen)
    endif()
    if(Ceres_FOUND)
      # Bundle adjustment beside Ceres (not a test: scripts/ba_bench.sh runs it).
      add_executable(ba_peers ${RIGID_BENCH_ALL} benches/ba_peers.cpp)
      set_target_properties(ba_peers PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
      target_compile_options(ba_peers PRIVATE -O2)
      target_link_libraries(ba_peers PRIVATE rigid::static Ceres::ceres)
    endif()

    add_executable(singularity_sweep c_tests/mrpt/singularity_sweep.cpp)
    set_target_properties(singularity_sweep PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(singularity_sweep PRIVATE ${RIGID_TEST_FLAGS} -Wno-deprecated-declarations)
    target_link_options(singularity_sweep PRIVATE ${RIGID_TEST_LINK_FLAGS})
    target_link_libraries(singularity_sweep PRIVATE rigid::static mrpt::poses Eigen3::Eigen quadmath)
    add_test(NAME singularity_sweep
             COMMAND singularity_sweep "${CMAKE_CURRENT_SOURCE_DIR}/tests/data/singularity_reference.txt")
    # Side-by-side timing against MRPT (not a test: scripts/bench.sh runs it).
    add_executable(bench_vs_mrpt ${RIGID_BENCH_ALL} c_tests/mrpt/bench_vs_mrpt.cpp)
    set_target_properties(bench_vs_mrpt PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(bench_vs_mrpt PRIVATE -O2 -Wno-deprecated-declarations)
    target_link_libraries(bench_vs_mrpt PRIVATE rigid::static mrpt::poses Eigen3::Eigen quadmath)
    # The same rows timing two builds of rigid in one process, through
    # pointers into two shared libraries (scripts/bench_regress.sh builds and
    # runs it; bench_vs_mrpt, the same source, is the build every tree checks).
    add_custom_command(
      OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ab/rigid_ab_rename.h" "${CMAKE_CURRENT_BINARY_DIR}/ab/rigid_ab_table.h"
      COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_bench_ab.py"
              "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h" "${CMAKE_CURRENT_BINARY_DIR}/ab"
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_bench_ab.py" "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h")
    add_executable(bench_ab EXCLUDE_FROM_ALL c_tests/mrpt/bench_vs_mrpt.cpp "${CMAKE_CURRENT_BINARY_DIR}/ab/rigid_ab_table.h")
    set_target_properties(bench_ab PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_definitions(bench_ab PRIVATE RIGID_BENCH_AB)
    target_include_directories(bench_ab PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/include" "${CMAKE_CURRENT_BINARY_DIR}/ab")
    target_compile_options(bench_ab PRIVATE -O2 -Wno-deprecated-declarations -include rigid_ab_rename.h)
    target_link_libraries(bench_ab PRIVATE mrpt::poses Eigen3::Eigen quadmath ${CMAKE_DL_LIBS})
  else()
    message(WARNING "mrpt-poses or Eigen3 not found: the MRPT equivalence tests are not built "
                    "(apt-get install libmrpt-poses-dev libeigen3-dev)")
  endif()
endif()
