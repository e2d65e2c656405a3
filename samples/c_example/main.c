/* main.c: navbake's C API example (C99): the first thing an engine binding copies.
 *
 *   navbake_c_example LEVEL.nav [sx sy sz ex ey ez]
 *
 * Loads a baked .nav, finds a path between two points (by default the north-west and south-east
 * corners of samples/levels/plaza.glb, across its pillars) and prints it. It links
 * libnavbake_runtime.so alone and calls only nav/c/navbake.h. Every call returns a nav_status;
 * nav_last_error() says what went wrong.
 */
#include <stdio.h>
#include <stdlib.h>

#include "nav/c/navbake.h"

/* Prints the failed call's status and this thread's message; returns the exit code. */
static int report(const char* what, nav_status status) {
  fprintf(stderr, "%s: %s: %s\n", what, nav_status_name(status), nav_last_error());
  return 2;
}

/* Reads argv[first .. first+2] into point[0..2]. */
static void read_point(char** argv, int first, float point[3]) {
  int i;
  for (i = 0; i < 3; ++i) point[i] = strtof(argv[first + i], NULL);
}

/* Finds the path from start to end and prints it; returns the exit code. */
static int print_path(nav_query* query, const float start[3], const float end[3]) {
  nav_path_options options;
  float* points = NULL;
  size_t count = 0;
  float length_m = 0;
  nav_status status;
  size_t i;

  nav_path_options_defaults(&options);
  options.smooth = NAV_SMOOTH_MEDIUM; /* round the corners the mesh allows rounding */
  /* 1. Ask for the size first (no array), then fetch the points into an array that fits. */
  status = nav_find_path(query, start, end, &options, NULL, 0, &count, &length_m);
  if (status != NAV_BUFFER_TOO_SMALL && status != NAV_OK && status != NAV_PARTIAL)
    return report("nav_find_path", status);
  points = (float*)malloc((count > 0 ? count : 1) * 3 * sizeof(float));
  if (points == NULL) return 2;
  status = nav_find_path(query, start, end, &options, points, count, &count, &length_m);
  if (status != NAV_OK && status != NAV_PARTIAL) {
    free(points);
    return report("nav_find_path", status);
  }
  /* 2. NAV_PARTIAL: the end is unreachable; the path leads as close as it gets. */
  printf("status %s, %lu points, %.2f m\n", nav_status_name(status), (unsigned long)count, (double)length_m);
  for (i = 0; i < count; ++i) {
    printf("  %.3f %.3f %.3f\n", (double)points[3 * i], (double)points[3 * i + 1], (double)points[3 * i + 2]);
  }
  free(points);
  return 0;
}

int main(int argc, char** argv) {
  float start[3] = {-40.0f, 0.0f, -40.0f};
  float end[3] = {40.0f, 0.0f, 40.0f};
  nav_mesh* mesh = NULL;
  nav_query* query = NULL;
  nav_status status;
  int code;

  if (argc != 2 && argc != 8) {
    fprintf(stderr, "usage: %s LEVEL.nav [sx sy sz ex ey ez]\n", argv[0]);
    return 2;
  }
  if (argc == 8) {
    read_point(argv, 2, start);
    read_point(argv, 5, end);
  }
  /* The mesh may be shared by every thread; a query belongs to one thread. */
  status = nav_mesh_load(argv[1], &mesh);
  if (status != NAV_OK) return report("nav_mesh_load", status);
  status = nav_query_create(mesh, &query);
  if (status != NAV_OK) {
    nav_mesh_free(mesh);
    return report("nav_query_create", status);
  }
  code = print_path(query, start, end);
  nav_query_free(query);
  nav_mesh_free(mesh);
  return code;
}
