# Tests of nav::crowd (tag [crowd]), in one executable. The solver's internal headers
# (runtime/crowd/src) are on the include path for the half-planes, the linear programs and the
# solver's case.
#   avoidance_solver_test     the avoidance solver call by call: the lone agent, the shared
#                             evasion of a pair, overlaps, degenerate input, [crowd][avoidance]
#   avoidance_scenarios_test  simulations with avoidance_sim.cpp (Euler, 1/30 s ticks): head-on
#                             pair, wall, corridor, the 100-agent circle, 100 agents converging on
#                             a point, determinism, [crowd][avoidance][scenario]
nav_add_test(nav_tests_crowd
  SOURCES
    avoidance_sim.cpp
    avoidance_solver_test.cpp
    avoidance_scenarios_test.cpp
  LIBS nav::crowd)
target_include_directories(nav_tests_crowd PRIVATE ${PROJECT_SOURCE_DIR}/runtime/crowd/src)

nav_check_test_sources()
