brace_add_module(structure
  SOURCES beam_properties.cpp exact_beam.cpp hermite_beam.cpp beam_column.cpp model.cpp assembly.cpp
          static_analysis.cpp eigen_analysis.cpp mode_energy.cpp material.cpp shell.cpp detail/null_direction.cpp
  DEPENDS core
  PUBLIC_LIBS Eigen3::Eigen Spectra::Spectra)
