# The C API example (C99, -Wall -Wextra -pedantic -Werror): links libnavbake_runtime.so alone.
add_executable(navbake_c_example main.c)
set_target_properties(navbake_c_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(navbake_c_example PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(navbake_c_example PRIVATE nav::runtime_shared)
