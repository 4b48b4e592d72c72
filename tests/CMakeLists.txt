# gtest suites, one executable per unit under test, mirroring the source folders.
add_subdirectory(core)
