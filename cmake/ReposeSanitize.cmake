# REPOSE_SANITIZE=thread or address instruments every Repose target (compile and link) for
# ThreadSanitizer, or AddressSanitizer with UndefinedBehaviorSanitizer; scripts/sanitize.sh
# builds and runs each in a build folder of its own, with clang. The reports need frame pointers
# and line tables, not full debug information, which would double clang's compile time here.
set(REPOSE_SANITIZE "" CACHE STRING "Sanitizer build: thread, address (ASan + UBSan), or empty for none")
set_property(CACHE REPOSE_SANITIZE PROPERTY STRINGS "" thread address)

if(REPOSE_SANITIZE STREQUAL "")
  return()
endif()

set(repose_sanitize_flags -fno-omit-frame-pointer)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  list(APPEND repose_sanitize_flags -gline-tables-only)
else()
  list(APPEND repose_sanitize_flags -g1)
endif()
if(REPOSE_SANITIZE STREQUAL "thread")
  # GCC's libgomp is not instrumented: TSan sees no order at its barriers and its fork and join,
  # and reports every hand-over of data between the threads of a parallel region as a race.
  # LLVM's libomp announces that order to TSan through its OMPT tool, Archer (libarcher.so,
  # loaded through OMP_TOOL_LIBRARIES), so only a build with clang and libomp reports races of
  # Repose's own code and nothing else.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "repose: REPOSE_SANITIZE=thread needs clang++ with LLVM's libomp "
                        "(-DCMAKE_CXX_COMPILER=clang++; Debian packages clang and libomp-dev), "
                        "since TSan cannot see the synchronisation inside GCC's libgomp")
  endif()
  list(APPEND repose_sanitize_flags -fsanitize=thread)
elseif(REPOSE_SANITIZE STREQUAL "address")
  # Any undefined behaviour stops the test that ran into it instead of printing a line and going on.
  list(APPEND repose_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined)
else()
  message(FATAL_ERROR "repose: REPOSE_SANITIZE must be thread, address or empty, not '${REPOSE_SANITIZE}'")
endif()
add_compile_options(${repose_sanitize_flags})
add_link_options(${repose_sanitize_flags})
