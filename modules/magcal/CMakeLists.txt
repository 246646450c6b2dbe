spinpdr_add_module(magcal
  SOURCES
    src/ellipse_fit.cpp
    src/ellipsoid_fit.cpp
  PUBLIC_DEPS
    Eigen3::Eigen)
