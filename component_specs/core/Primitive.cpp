// @helpers
#include "morphomap/component/primitive_shape.hpp"

// @process
context.set_gmap(make_primitive_shape(param));
