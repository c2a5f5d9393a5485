QuadGridOptions grid;
grid.width = static_cast<unsigned>(param.width);
grid.height = static_cast<unsigned>(param.height);
const auto size = static_cast<float>(param.cell_size);
grid.cell_size = {size, size, 0.0f};
context.set_gmap(make_quad_grid(grid));
