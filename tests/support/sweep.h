#pragma once
// A long randomized sweep among a suite's cases: `TEST_CASE("..." * kSweep)`
// puts it in doctest's test suite "sweep", which CMake labels "FOLDER.sweep"
// (tests/CMakeLists.txt), so that `./test --quick` leaves it out and ctest
// starts it first.
#include <doctest/doctest.h>

namespace {

const auto kSweep = doctest::test_suite("sweep");

}  // namespace
