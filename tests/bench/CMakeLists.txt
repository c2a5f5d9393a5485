# Google Benchmark binaries. They are built with the tests so they cannot rot; they run by hand
# (see README.md here), except a one-iteration smoke run registered with ctest.
find_package(benchmark REQUIRED)
find_package(CGAL QUIET)
