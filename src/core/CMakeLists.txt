brace_add_module(core
  SOURCES error.cpp status.cpp polynomial.cpp gauss_legendre.cpp rational_integral.cpp log.cpp text.cpp
          special_functions.cpp dense_lu.cpp memory.cpp
  PUBLIC_LIBS Eigen3::Eigen brace_linalg)
