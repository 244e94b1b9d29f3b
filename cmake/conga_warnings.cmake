# Warnings for conga's own targets only; nothing here reaches a consumer of conga::conga.
function(conga_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CONGA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    # g++ 12 reports -Wrestrict inside libstdc++'s own std::string concatenation at -O2 and above
    # (GCC bug 105329, a false positive fixed in g++ 13); it stays a warning, not an error.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-error=restrict)
    endif()
  endif()
endfunction()
