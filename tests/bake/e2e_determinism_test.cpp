/// @file e2e_determinism_test.cpp
/// The same input and config give a byte-identical .nav on any thread count and on every run.

#include <catch2/catch.hpp>

#include "e2e_support.h"

TEST_CASE("bake: one thread and two threads give byte-identical files", "[bake][e2e][determinism]") {
  const nav::bake::InputMesh& mesh = nav::test::courtyardLevel().mesh;
  nav::bake::BakeOptions one;
  one.threads = 1;
  nav::bake::BakeOptions two;
  two.threads = 2;
  nav::bake::BakeStats statsOne, statsTwo;
  const std::vector<uint8_t> a = nav::test::bakeToNavBytes(mesh, nav::paperPreset(), one, &statsOne);
  const std::vector<uint8_t> b = nav::test::bakeToNavBytes(mesh, nav::paperPreset(), two, &statsTwo);
  CHECK(statsOne.threads == 1);
  CHECK(statsTwo.threads == 2);
  REQUIRE(a.size() == b.size());
  CHECK(a == b);
}

TEST_CASE("bake: two runs with the same settings give byte-identical files", "[bake][e2e][determinism]") {
  const nav::bake::InputMesh& mesh = nav::test::courtyardLevel().mesh;
  nav::BakeConfig config = nav::recastDemoPreset();
  config.tileSizeCells = 32;  // many small tiles: more chances for order-dependent output
  nav::bake::BakeOptions options;
  options.threads = 2;
  const std::vector<uint8_t> first = nav::test::bakeToNavBytes(mesh, config, options);
  const std::vector<uint8_t> second = nav::test::bakeToNavBytes(mesh, config, options);
  CHECK(first == second);
}
