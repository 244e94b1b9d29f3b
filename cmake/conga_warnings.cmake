# Warnings for conga's own targets only; nothing here reaches a consumer of conga::conga.
function(conga_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CONGA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
