# nav_target_warnings(target): the warning set every navbake target compiles with.
function(nav_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                           -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor)
  endif()
endfunction()
