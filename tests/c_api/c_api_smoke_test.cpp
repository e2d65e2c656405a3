/// @file c_api_smoke_test.cpp
/// Runs c_header_smoke.c (C99): every C API function called once from C, each with the status
/// it should give.

#include <catch2/catch.hpp>

#include "c_api_fixture.h"

extern "C" int nav_c_smoke(const void* bytes, size_t size, const char* missing_path);

TEST_CASE("C API: every function called once from C99", "[c_api][smoke]") {
  const std::vector<uint8_t>& bytes = nav::capi::test::bakedSampleBytes("door_rooms.glb");
  CHECK(nav_c_smoke(bytes.data(), bytes.size(), "/nonexistent/level.nav") == 0);
}
