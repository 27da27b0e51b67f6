# OMPL as the imported target manipopt::ompl. OMPL's own package config gives only variables,
# and OMPL_LIBRARIES also names the Boost development libraries (links that Debian installs
# only with libboost-*-dev); libompl itself carries its runtime dependencies, so the target
# holds it alone. Used by the build, and by manipoptConfig.cmake for a static libmanipopt.
if(NOT TARGET manipopt::ompl)
  find_package(ompl REQUIRED)
  list(GET OMPL_LIBRARIES 0 _manipopt_ompl_library)
  add_library(manipopt::ompl UNKNOWN IMPORTED)
  set_target_properties(manipopt::ompl PROPERTIES
    IMPORTED_LOCATION "${_manipopt_ompl_library}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIR}")
  unset(_manipopt_ompl_library)
endif()
