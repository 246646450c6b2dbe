# The only module that links OpenCV: its public headers keep OpenCV out (images cross the
# boundary as plain pixel buffers and PNG bytes).
spinpdr_add_module(render
  SOURCES
    src/canvas.cpp
    src/figure_heading.cpp
    src/figure_map.cpp
    src/figure_plots.cpp
    src/image.cpp
    src/options.cpp
    src/palette.cpp
    src/ticks.cpp
  PUBLIC_DEPS
    spinpdr::io
    spinpdr::config
    mrpt::maps
    Eigen3::Eigen
  PRIVATE_DEPS
    spinpdr::eval
    spinpdr::opencv)
