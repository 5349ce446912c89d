cmake_minimum_required(VERSION 3.16)
project(rigid VERSION 0.1.0 LANGUAGES C CXX)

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

add_custom_command(
  OUTPUT "${RIGID_LIB_DIR}/librigid.a" "${RIGID_LIB_DIR}/librigid.so" "${RIGID_LIB_DIR}/${RIGID_SONAME}"
  COMMAND "${CARGO}" build --release --locked --lib --target-dir "${RIGID_CARGO_TARGET_DIR}"
  COMMAND ${CMAKE_COMMAND} -E create_symlink librigid.so "${RIGID_LIB_DIR}/${RIGID_SONAME}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  DEPENDS ${RIGID_RUST_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
          "${CMAKE_CURRENT_SOURCE_DIR}/build.rs"
  COMMENT "cargo build --release (librigid)"
  USES_TERMINAL)
add_custom_target(rigid_cargo ALL DEPENDS "${RIGID_LIB_DIR}/librigid.a" "${RIGID_LIB_DIR}/librigid.so")

find_package(Threads REQUIRED)
add_library(rigid_static STATIC IMPORTED GLOBAL)
set_target_properties(rigid_static PROPERTIES
  IMPORTED_LOCATION "${RIGID_LIB_DIR}/librigid.a"
  INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include"
  INTERFACE_LINK_LIBRARIES "Threads::Threads;${CMAKE_DL_LIBS};m")
add_dependencies(rigid_static rigid_cargo)
add_library(rigid::static ALIAS rigid_static)

add_library(rigid_shared SHARED IMPORTED GLOBAL)
set_target_properties(rigid_shared PROPERTIES
  IMPORTED_LOCATION "${RIGID_LIB_DIR}/${RIGID_SONAME}"
  IMPORTED_SONAME "${RIGID_SONAME}"
  INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_SOURCE_DIR}/include")
add_dependencies(rigid_shared rigid_cargo)
add_library(rigid::rigid ALIAS rigid_shared)

# The example: a C program using the shared library.
add_executable(rigid_example c_tests/example.c)
set_target_properties(rigid_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(rigid_example PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(rigid_example PRIVATE rigid::rigid m)

# Installation: libraries, header, pkg-config file and CMake package.
include(GNUInstallDirs)
# The shared library as installed, the file and its two links, staged in the
# build tree so that all three are installed as files (and listed in
# install_manifest.txt).
set(RIGID_STAGE "${CMAKE_CURRENT_BINARY_DIR}/stage")
set(RIGID_REAL "librigid.so.${PROJECT_VERSION}")
add_custom_command(
  OUTPUT "${RIGID_STAGE}/${RIGID_REAL}" "${RIGID_STAGE}/${RIGID_SONAME}" "${RIGID_STAGE}/librigid.so"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${RIGID_STAGE}"
  COMMAND ${CMAKE_COMMAND} -E copy "${RIGID_LIB_DIR}/librigid.so" "${RIGID_STAGE}/${RIGID_REAL}"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${RIGID_REAL}" "${RIGID_STAGE}/${RIGID_SONAME}"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${RIGID_SONAME}" "${RIGID_STAGE}/librigid.so"
  DEPENDS "${RIGID_LIB_DIR}/librigid.so")
add_custom_target(rigid_stage ALL DEPENDS "${RIGID_STAGE}/${RIGID_REAL}")
install(FILES "${RIGID_STAGE}/${RIGID_REAL}" "${RIGID_STAGE}/${RIGID_SONAME}" "${RIGID_STAGE}/librigid.so"
              "${RIGID_LIB_DIR}/librigid.a"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}")
# `cmake --install --strip`: the libraries come from cargo, not install(TARGETS),
# so the strip is run here (the debug info removed).
install(CODE "
  if(CMAKE_INSTALL_DO_STRIP)
    set(_rigid_libdir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}\")
    execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-unneeded \"\${_rigid_libdir}/${RIGID_REAL}\" COMMAND_ERROR_IS_FATAL ANY)
    execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-debug \"\${_rigid_libdir}/librigid.a\" COMMAND_ERROR_IS_FATAL ANY)
  endif()")
install(FILES include/rigid.h DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
# The .pc finds the prefix from its own folder, however deep the libdir is
# (lib, lib64, lib/x86_64-linux-gnu): relocatable under any prefix or DESTDIR.
file(RELATIVE_PATH RIGID_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" RIGID_PC_TO_PREFIX "${RIGID_PC_TO_PREFIX}")
configure_file(cmake/rigid.pc.in rigid.pc @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rigid.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/rigidConfig.cmake.in rigidConfig.cmake
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rigid")
write_basic_package_version_file(rigidConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rigidConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/rigidConfigVersion.cmake"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rigid")

if(RIGID_BUILD_TESTS)
  enable_testing()
  set(RIGID_TEST_FLAGS -Wall -Wextra -Werror)
  set(RIGID_TEST_LINK_FLAGS)
  if(RIGID_SANITIZE)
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

  # Strict-C99 API tests, against the static and the shared library.
  foreach(kind static shared)
    add_executable(api_test_${kind} c_tests/api_test.c)
    set_target_properties(api_test_${kind} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(api_test_${kind} PRIVATE ${RIGID_TEST_FLAGS} -pedantic)
    target_link_options(api_test_${kind} PRIVATE ${RIGID_TEST_LINK_FLAGS})
    rigid_add_test(api_test_${kind})
  endforeach()
  target_link_libraries(api_test_static PRIVATE rigid::static m)
  target_link_libraries(api_test_shared PRIVATE rigid::rigid m)
  rigid_add_test(rigid_example)

  # The ABI contract of every export and its documented statuses, driven from
  # the table generated out of the header (no valgrind run: ~4e5 calls).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_custom_command(
    OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/abi_table.h"
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_abi_table.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h" "${CMAKE_CURRENT_BINARY_DIR}/abi_table.h"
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
    foreach(family cpose3d cpose3dquat cquaternion conversions lie pdf)
      add_executable(mrpt_${family} c_tests/mrpt/mrpt_${family}.cpp)
      set_target_properties(mrpt_${family} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
      target_compile_options(mrpt_${family} PRIVATE ${RIGID_TEST_FLAGS} -Wno-deprecated-declarations)
      target_link_options(mrpt_${family} PRIVATE ${RIGID_TEST_LINK_FLAGS})
      target_link_libraries(mrpt_${family} PRIVATE rigid::static mrpt::poses Eigen3::Eigen quadmath)
      rigid_add_test(mrpt_${family})
    endforeach()
    # Side-by-side timing against MRPT (not a test: scripts/bench.sh runs it).
    add_executable(bench_vs_mrpt c_tests/mrpt/bench_vs_mrpt.cpp)
    set_target_properties(bench_vs_mrpt PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
    target_compile_options(bench_vs_mrpt PRIVATE -O2 -Wno-deprecated-declarations)
    target_link_libraries(bench_vs_mrpt PRIVATE rigid::static mrpt::poses Eigen3::Eigen quadmath)
    # The same rows timing two builds of rigid in one process, through
    # pointers into two shared libraries (scripts/bench_regress.sh runs it).
    add_custom_command(
      OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ab/rigid_ab_rename.h" "${CMAKE_CURRENT_BINARY_DIR}/ab/rigid_ab_table.h"
      COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_bench_ab.py"
              "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h" "${CMAKE_CURRENT_BINARY_DIR}/ab"
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/scripts/gen_bench_ab.py" "${CMAKE_CURRENT_SOURCE_DIR}/include/rigid.h")
    add_executable(bench_ab c_tests/mrpt/bench_vs_mrpt.cpp "${CMAKE_CURRENT_BINARY_DIR}/ab/rigid_ab_table.h")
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
