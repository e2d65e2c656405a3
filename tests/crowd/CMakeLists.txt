# Tests of nav::crowd (tag [crowd]), in one executable. The solver's internal headers
# (runtime/crowd/src) are on the include path for the half-planes, the linear programs and the
# solver's case.
#   avoidance_solver_test     the avoidance solver call by call: the lone agent, the shared
#                             evasion of a pair, overlaps, degenerate input, [crowd][avoidance]
#   avoidance_scenarios_test  simulations with avoidance_sim.cpp (Euler, 1/30 s ticks): head-on
#                             pair, wall, corridor, the 100-agent circle, 100 agents converging on
#                             a point, determinism, [crowd][avoidance][scenario]
#   crowd_agents_test         the Crowd's agents: generational ids, parameter validation, the feet
#                             point on a two-storey mesh, the wall segments near an agent, bad
#                             input, a target on another island, [crowd][agents]
#   crowd_walk_test           Crowds walking grid levels (crowd_fixture.cpp measures every tick):
#                             round a wall, clearTarget, 20 crossing, a corridor (agents of 0.25
#                             and of 0.3 m), a dense pack,
#                             the overlap projection at a wall, a tile swap, a vehicle,
#                             determinism, [crowd][walk]
#   agent_grid_test           the neighbour grid against a brute-force search (sparse, dense with
#                             ties, a far outlier, removed slots), [crowd][grid]
#   crowd_threads_test        the passes on 1-4 threads and paths on QueryServices of 1-4 workers
#                             give bit-identical agents; requests superseded, dropped, the fast
#                             path mode, [crowd][threads] (the determinism cases [concurrency])
#   crowd_doors_test          agents at doors (a hand-made split grid): wait at a closed door and go
#                             on when it opens, a cheaper way round taken, a door closing ahead,
#                             the restricted area of the paper's phase 6, [crowd][doors], [crowd][areas]
#   crowd_routes_test         an agent follows a point graph's nine-node curved path through every
#                             waypoint in order (the paper's phase 3), [crowd][routes]
#   crowd_metrics_test        measureOverlaps against every pair, [crowd][metrics]
#   density_field_test  the density field with known answers: agents per m^2 per polygon, counts
#                             within a radius, the cost overlay, [crowd][density]
#   crowd_density_test  density re-routing: walkers round a standing crowd through a corridor
#                             20 % longer with density on, queued with it off,
#                             [crowd][density][corridor]
#   crowd_docs_test           docs/crowd.md's parameter tables match the defaults, [crowd][docs]
# The grid levels come from tests/runtime (service_fixture.cpp, core_fixtures.h).
# A second executable, because it links nav::bake (nav::crowd itself never does):
#   crowd_plaza_test          the must-hold numbers of navbench crowd's convergence, opposing and
#                             crossing scenarios (100 agents) on the baked plaza sample, with the
#                             bench's own trips (cli/navbench/crowd_scenarios.cpp), [crowd][plaza]
#                             (the crossing's 1.5x arrival check, not met yet, is [!mayfail])
#   crowd_door_rooms_test     an agent at the closed door of the baked door_rooms sample waits
#                             there and arrives after it opens, [crowd][doors][door_rooms]
# Both bake their sample in memory (baked_sample.cpp).
nav_add_test(nav_tests_crowd
  SOURCES
    agent_grid_test.cpp
    avoidance_sim.cpp
    avoidance_solver_test.cpp
    avoidance_scenarios_test.cpp
    crowd_doors_test.cpp
    crowd_fixture.cpp
    crowd_agents_test.cpp
    crowd_walk_test.cpp
    crowd_threads_test.cpp
    crowd_docs_test.cpp
    crowd_metrics_test.cpp
    crowd_routes_test.cpp
    density_field_test.cpp
    crowd_density_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/runtime/service_fixture.cpp
  LIBS nav::crowd)
target_include_directories(nav_tests_crowd PRIVATE ${PROJECT_SOURCE_DIR}/runtime/crowd/src
                                                   ${PROJECT_SOURCE_DIR}/tests/runtime)

nav_add_test(nav_tests_crowd_plaza
  SOURCES
    baked_sample.cpp
    crowd_door_rooms_test.cpp
    crowd_plaza_test.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/crowd_scenarios.cpp
    ${PROJECT_SOURCE_DIR}/tests/sample_bake.cpp
  LIBS nav::crowd nav::bake nav::format)
target_include_directories(nav_tests_crowd_plaza PRIVATE ${PROJECT_SOURCE_DIR}/cli/navbench)

nav_check_test_sources()
