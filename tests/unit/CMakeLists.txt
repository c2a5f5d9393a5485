morphomap_add_test(topology_tests
  SOURCES gmap_test.cpp grid_builders_test.cpp
  LINK TBB::tbb)
