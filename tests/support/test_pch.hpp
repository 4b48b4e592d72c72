#pragma once
// The precompiled header of the torch-free test programs (lwrl_test_pch, tests/CMakeLists.txt):
// gtest and the standard headers most tests include. Parsing them was about half of a test
// file's compile time. Each test still includes what it uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
