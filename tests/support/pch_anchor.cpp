// Compiles the tests' precompiled header once (target lwrl_test_pch, tests/CMakeLists.txt).
#include "tests/support/test_pch.hpp"
