# Warning and floating-point flag sets shared by auvplan's own targets.

function(auvplan_strict_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endfunction()

# The trusted kernel must see every rounding the source asks for (docs/design/conventions.md#rigour-contract): no
# contraction into FMA, no excess precision, rounding-mode changes respected. PRIVATE, so that
# users of the library never inherit them.
function(auvplan_strict_floating_point target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # -fexcess-precision=standard is C-only before GCC 13; excess precision is excluded instead by
    # the FLT_EVAL_METHOD == 0 check in include/auvplan/config.hpp (SSE2 arithmetic on x86-64).
    target_compile_options(${target} PRIVATE -frounding-math -ffp-contract=off -fno-fast-math)
    if(CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 13)
      target_compile_options(${target} PRIVATE -fexcess-precision=standard)
    endif()
  elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(${target} PRIVATE -ffp-model=strict -fno-fast-math)
  else()
    message(FATAL_ERROR "auvplan's kernel supports only g++ and clang (got ${CMAKE_CXX_COMPILER_ID})")
  endif()
endfunction()
