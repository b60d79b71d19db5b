# Fuzz targets for the input readers: the scene parser and the .data, .fstat, .ene, LAMMPS dump, wall-file and
# LAMMPS data-file readers, and the packing-file reader with its starting-packing checks ([packing] file = ...).
# script/fuzz runs them one after the other for a given time each.
#  - Every build (GCC included): each target linked with replay_main.cpp runs once over its seed corpus
#    (tests/fuzz/corpus/<target>/, and scenes/ for the scene parser): ctest label quick, milliseconds.
#  - With clang and -DGRAINPROOF_FUZZ=ON (preset "fuzz": ASan + UBSan + libFuzzer, build/fuzz): real libFuzzer
#    runs of GRAINPROOF_FUZZ_SECONDS each (default 20) from the same seeds, label full; a crash, sanitizer
#    report, leak (LeakSanitizer at exit), an input slower than 30 s, or more than 4 GB fails the test.
#    The libFuzzer runtime is in Debian's libclang-rt-14-dev (script/bootstrap with GRAINPROOF_WITH_FUZZ=1).
option(GRAINPROOF_FUZZ "Build the fuzz targets with libFuzzer (needs clang)" OFF)
set(GRAINPROOF_FUZZ_SECONDS 20 CACHE STRING "seconds of libFuzzer time per target in the full label")
set(GP_FUZZ_TARGETS scene mercury_data mercury_fstat mercury_ene lammps_dump lammps_walls lammps_data packing_file)

if(GRAINPROOF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRAINPROOF_FUZZ needs clang (libFuzzer): configure with the preset \"fuzz\" or -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Only the sources the readers need, so that a fuzz build does not compile the engine, the analysis or CGAL.
  add_library(grainproof_fuzz_io STATIC
    ${PROJECT_SOURCE_DIR}/lib/io/scene.cpp ${PROJECT_SOURCE_DIR}/lib/io/scene_toml.cpp ${PROJECT_SOURCE_DIR}/lib/io/mercury.cpp ${PROJECT_SOURCE_DIR}/lib/io/lammps_dump.cpp
    ${PROJECT_SOURCE_DIR}/lib/io/lammps_walls.cpp ${PROJECT_SOURCE_DIR}/lib/io/lammps_data.cpp
    ${PROJECT_SOURCE_DIR}/lib/io/packing_file.cpp ${PROJECT_SOURCE_DIR}/lib/packing/lattice2d.cpp
    ${PROJECT_SOURCE_DIR}/lib/packing/close_packed.cpp ${PROJECT_SOURCE_DIR}/lib/packing/cubic.cpp
    ${PROJECT_SOURCE_DIR}/lib/packing/hcp.cpp ${PROJECT_SOURCE_DIR}/lib/packing/lattice_frame.cpp)
  target_include_directories(grainproof_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR})
  # lib/math/scalar.hpp uses Boost's float128, whose <quadmath.h> is GCC's: clang does not search GCC's private
  # include folder, and must not take its other headers, so copy just the two quadmath headers.
  file(GLOB GP_QUADMATH_H /usr/lib/gcc/${CMAKE_LIBRARY_ARCHITECTURE}/*/include/quadmath.h)
  if(NOT GP_QUADMATH_H)
    message(FATAL_ERROR "GRAINPROOF_FUZZ: GCC's quadmath.h not found (Debian: libgcc-12-dev)")
  endif()
  list(GET GP_QUADMATH_H -1 GP_QUADMATH_H)
  get_filename_component(GP_QUADMATH_DIR ${GP_QUADMATH_H} DIRECTORY)
  file(COPY ${GP_QUADMATH_DIR}/quadmath.h ${GP_QUADMATH_DIR}/quadmath_weak.h DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/quadmath)
  target_include_directories(grainproof_fuzz_io SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/quadmath)
  # grainproof_theory (linked below, compiled by clang in this build) includes lib/math/scalar.hpp too.
  target_include_directories(grainproof_theory SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/quadmath)
  target_link_libraries(grainproof_fuzz_io PUBLIC grainproof_theory Eigen3::Eigen Boost::boost tomlplusplus::tomlplusplus fmt::fmt quadmath)
endif()

add_custom_target(fuzz_all)
foreach(t ${GP_FUZZ_TARGETS})
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  if(t STREQUAL "scene")
    list(APPEND seeds ${PROJECT_SOURCE_DIR}/scenes)
  endif()
  if(GRAINPROOF_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE grainproof_fuzz_io)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all fuzz_${t})
    # libFuzzer writes new inputs into the first directory (in the build tree); the seeds are only read.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${t})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz.${t}
      COMMAND fuzz_${t} -max_total_time=${GRAINPROOF_FUZZ_SECONDS} -timeout=30 -rss_limit_mb=4096 -max_len=4096
              -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${t}_ ${work} ${seeds})
    math(EXPR limit "${GRAINPROOF_FUZZ_SECONDS} * 3 + 60")
    set_tests_properties(fuzz.${t} PROPERTIES LABELS full TIMEOUT ${limit}
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  else()
    add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(fuzz_${t}_replay PRIVATE grainproof_lib)
    add_dependencies(fuzz_all fuzz_${t}_replay)
    add_test(NAME fuzz_replay.${t} COMMAND fuzz_${t}_replay ${seeds})
    set_tests_properties(fuzz_replay.${t} PROPERTIES LABELS quick TIMEOUT 60)
  endif()
endforeach()
